#include "engine/platform/hid_device_watch.hpp"

#include <algorithm>
#include <limits>

#include "engine/platform/hidraw_sysfs.hpp"

namespace sks::platform {

namespace {

bool same_device(const HidDeviceInfo& a, const HidDeviceInfo& b) {
  return a.path == b.path && a.vendor == b.vendor && a.product == b.product;
}

bool contains(const std::vector<HidDeviceInfo>& list, const HidDeviceInfo& d) {
  return std::any_of(list.begin(), list.end(), [&](const HidDeviceInfo& x) { return same_device(x, d); });
}

}  // namespace

std::vector<HidDeviceInfo> distinct_devices(std::vector<HidDeviceInfo> devices) {
  std::vector<HidDeviceInfo> out;
  for (HidDeviceInfo& d : devices)
    if (std::none_of(out.begin(), out.end(), [&](const HidDeviceInfo& x) { return x.path == d.path; }))
      out.push_back(std::move(d));
  const auto number = [](const HidDeviceInfo& d) { return hidraw_number(d.path).value_or(std::numeric_limits<unsigned>::max()); };
  std::stable_sort(out.begin(), out.end(), [&](const HidDeviceInfo& a, const HidDeviceInfo& b) {
    const unsigned na = number(a), nb = number(b);
    return na != nb ? na < nb : a.path < b.path;
  });
  return out;
}

HidDeviceChanges HidDeviceWatch::poll(std::uint64_t now_us) {
  if (scanned_ && now_us >= last_scan_us_ && now_us - last_scan_us_ < interval_us_) return {};
  last_scan_us_ = now_us;
  return rescan();
}

HidDeviceChanges HidDeviceWatch::rescan() {
  std::vector<HidDeviceInfo> now = distinct_devices(enumerator_.enumerate());
  HidDeviceChanges changes;
  for (const HidDeviceInfo& d : devices_)
    if (!contains(now, d)) changes.removed.push_back(d);
  for (const HidDeviceInfo& d : now)
    if (!contains(devices_, d)) changes.added.push_back(d);
  devices_ = std::move(now);
  scanned_ = true;
  return changes;
}

}  // namespace sks::platform
