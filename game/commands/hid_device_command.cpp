// `hid list` and `hid capture`: the tablets plugged in now, through the HID transport.

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/core/atomic_file.hpp"
#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/recording.hpp"
#include "engine/hid/udev_rules.hpp"
#include "engine/platform/hid_device_watch.hpp"
#include "engine/platform/hid_reader.hpp"
#include "engine/platform/hidapi_enumerator.hpp"
#include "engine/platform/hidraw_sysfs.hpp"
#include "game/commands/commands.hpp"

namespace sks::game {

namespace {

using platform::HidDeviceInfo;

std::vector<HidDeviceInfo> devices_now() {
  platform::HidapiEnumerator enumerator;
  platform::HidDeviceWatch watch(enumerator);
  watch.rescan();
  return watch.devices();
}

std::string display_name(const HidDeviceInfo& d) {
  if (const auto n = platform::hidraw_number(d.path))
    if (const auto uevent = platform::read_hid_uevent(platform::default_sysfs_root, *n); uevent && !uevent->name.empty())
      return uevent->name;
  const std::string name = d.manufacturer.empty() ? d.product_name : d.manufacturer + " " + d.product_name;
  return name.empty() ? "(no name)" : name;
}

// "pen", "no pen", or why the descriptor could not be looked at.
std::string pen_status(const HidDeviceInfo& d) {
  const auto n = platform::hidraw_number(d.path);
  if (!n) return "descriptor unknown (not a hidraw node)";
  try {
    const std::vector<std::uint8_t> descriptor = platform::read_report_descriptor(platform::default_sysfs_root, *n);
    const hid::PenDecoder decoder(hid::parse_descriptor(descriptor), {d.vendor, d.product, {}, descriptor.size()});
    if (!decoder.has_pen()) return "no pen";
    const std::string reading = decoder.reading();
    std::string status = reading.empty() ? "pen" : "pen (" + reading + ")";
    // The row that fixes this device, and why it is needed: a tablet that misbehaves without one says so here.
    if (const hid::DeviceRow* row = decoder.row()) status += "; device table row " + row->match_text() + ": " + row->why;
    else status += "; no device table row (the descriptor is taken as it is)";
    return status;
  } catch (const std::exception& e) {
    return std::string("descriptor unreadable: ") + e.what();
  }
}

volatile std::sig_atomic_t stop_requested = 0;
void request_stop(int) { stop_requested = 1; }

// An index from `hid list` or a /dev/hidrawN path, as the device's path.
std::string resolve_device(const std::string& id) {
  if (platform::hidraw_number(id)) return id;
  const bool digits = !id.empty() && id.size() < 6 && id.find_first_not_of("0123456789") == std::string::npos;
  if (!digits) throw std::runtime_error("--device '" + id + "' is neither an index from `sketchstage hid list` nor a /dev/hidrawN path");
  const std::vector<HidDeviceInfo> devices = devices_now();
  const std::size_t index = std::stoul(id);
  if (index >= devices.size())
    throw std::runtime_error("no HID device " + id + " (`sketchstage hid list` shows " + std::to_string(devices.size()) + ")");
  return devices[index].path;
}

hid::Recording capture_header(const std::string& path) {
  const unsigned n = *platform::hidraw_number(path);
  hid::Recording recording;
  recording.descriptor = platform::read_report_descriptor(platform::default_sysfs_root, n);
  if (const auto uevent = platform::read_hid_uevent(platform::default_sysfs_root, n)) {
    recording.name = uevent->name;
    recording.bus = uevent->bus;
    recording.vendor = uevent->vendor;
    recording.product = uevent->product;
  }
  return recording;
}

}  // namespace

int run_hid_list() {
  const std::vector<HidDeviceInfo> devices = devices_now();
  if (devices.empty()) {
    std::printf("no HID devices found (hidraw lists none: is a tablet plugged in, and is /dev/hidraw* there?)\n");
    return 0;
  }
  std::size_t pens = 0;
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const HidDeviceInfo& d = devices[i];
    const std::string pen = pen_status(d);
    if (pen.rfind("pen", 0) == 0) ++pens;
    std::printf("%zu  %s  %04x:%04x  interface %d  %s  %s\n", i, d.path.c_str(), d.vendor, d.product, d.interface_number,
                display_name(d).c_str(), pen.c_str());
  }
  std::printf("%zu HID devices, %zu with a pen\n", devices.size(), pens);
  return 0;
}

int run_hid_udev_rules() {
  std::fputs(hid::udev_rules(hid::shipped_device_table()).c_str(), stdout);
  return 0;
}

int run_hid_capture(const HidCaptureOptions& options) {
  const std::filesystem::path out = options.out_path;
  const std::filesystem::path folder = out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
  if (!std::filesystem::is_directory(folder)) throw std::runtime_error(options.out_path + ": the folder does not exist");
  const std::string path = resolve_device(options.device);
  // Opened first: a missing or forbidden device is named as such, not as a missing sysfs file.
  const std::uint64_t start = platform::steady_clock_us();
  platform::HidReader reader(path, [start] { return platform::steady_clock_us() - start; });
  hid::Recording recording = capture_header(path);
  std::fprintf(stderr, "capturing %s (%s) for %.1f s; Ctrl+C stops early\n", path.c_str(), recording.name.c_str(), options.seconds);

  stop_requested = 0;
  // Back to the handlers before (remove_temporaries_on_signals) once the loop is over.
  const auto previous_int = std::signal(SIGINT, request_stop);
  const auto previous_term = std::signal(SIGTERM, request_stop);
  const auto limit_us = static_cast<std::uint64_t>(options.seconds * 1e6);
  std::vector<platform::TimedReport> reports;
  bool gone = false;
  while (stop_requested == 0 && platform::steady_clock_us() - start < limit_us) {
    if (!reader.drain(reports)) {
      gone = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a report every 2 ms at most: none is lost
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  if (gone) std::fprintf(stderr, "%s went away (%s); keeping what came before\n", path.c_str(), reader.error().c_str());

  for (platform::TimedReport& r : reports) recording.reports.push_back({r.time_us, std::move(r.bytes), 0});
  const std::string text = "# sketchstage hid capture of " + path + "\n" + hid::format_recording(recording);
  write_file_atomically(out, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));

  std::size_t pen = 0;
  try {
    hid::PenDecoder decoder(hid::parse_descriptor(recording.descriptor), {recording.vendor, recording.product, {}, recording.descriptor.size()});
    hid::PenSample sample;
    for (const hid::RecordedReport& r : recording.reports)
      if (decoder.decode(r.bytes, r.time_us, sample) == hid::ReportStatus::pen) ++pen;
  } catch (const hid::HidError&) {
    // A descriptor this decoder refuses still makes a capture worth keeping.
  }
  std::printf("captured %zu reports (%zu pen reports) from %s to %s\n", recording.reports.size(), pen, path.c_str(),
              options.out_path.c_str());
  return 0;
}

}  // namespace sks::game
