#pragma once
// Hot-plug by rescanning: hidraw sends no event hidapi exposes, so the device list is enumerated
// again about once a second (OpenTabletDriver debounces its hot-plug events over a similar
// span) and compared with the last one. A device is its path with its vendor and product, so a
// different tablet that gets a freed /dev/hidrawN is a removal and an addition.

#include <cstdint>
#include <vector>

#include "engine/platform/hid_enumerator.hpp"

namespace sks::platform {

struct HidDeviceChanges {
  std::vector<HidDeviceInfo> added;
  std::vector<HidDeviceInfo> removed;
  bool empty() const { return added.empty() && removed.empty(); }
};

// One entry per path (hidapi lists a device once per top-level collection; the first is kept),
// sorted by hidraw number and then path, so `hid list` numbers devices the same way each time.
std::vector<HidDeviceInfo> distinct_devices(std::vector<HidDeviceInfo> devices);

inline constexpr std::uint64_t default_rescan_interval_us = 1000000;

class HidDeviceWatch {
 public:
  // `enumerator` must outlive the watch.
  explicit HidDeviceWatch(HidEnumerator& enumerator, std::uint64_t interval_us = default_rescan_interval_us)
      : enumerator_(enumerator), interval_us_(interval_us) {}

  // Rescans when one is due (the first call, then once `interval_us` has passed since the last
  // scan) and says what changed since the previous scan; nothing otherwise.
  HidDeviceChanges poll(std::uint64_t now_us);

  // Rescans now.
  HidDeviceChanges rescan();

  const std::vector<HidDeviceInfo>& devices() const { return devices_; }

 private:
  HidEnumerator& enumerator_;
  std::uint64_t interval_us_;
  bool scanned_ = false;
  std::uint64_t last_scan_us_ = 0;
  std::vector<HidDeviceInfo> devices_;
};

}  // namespace sks::platform
