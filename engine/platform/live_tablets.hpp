#pragma once
// Pen tablets read live in a session window: every HID device with a pen (rescanned about once a
// second, so a tablet can come and go), its firmware string read where its device table rows need
// one, sent its row's mode switch when it opens (a report, or a string descriptor read whose
// parameters give the layout it then sends), read without blocking, its reports decoded (device
// table fixes included) and mapped onto the canvas as the same pen events a capture or a script
// gives. The mouse stays the pen whenever no tablet pen is in range.
//
// The kernel's own driver still moves the system pointer from the tablet, so while a tablet pen
// is in range the window's mouse events are the same strokes again: pen_in_range() tells the
// window to drop them.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/hid/device_table.hpp"
#include "engine/hid/pen_events.hpp"
#include "engine/input/event.hpp"
#include "engine/platform/hid_device_watch.hpp"
#include "engine/platform/hid_enumerator.hpp"
#include "engine/platform/host_clock.hpp"
#include "engine/platform/report_source.hpp"
#include "engine/platform/usb_strings.hpp"

namespace sks::platform {

// An opened device: its report descriptor and its reports. Throws (HidOpenError, a sysfs read
// error) when the device cannot be opened; the message is shown once and the device skipped.
struct OpenedDevice {
  std::string name;
  std::vector<std::uint8_t> descriptor;
  std::unique_ptr<ReportSource> reports;
  StringDescriptorReader read_string;  // empty where the device's strings cannot be read (not on USB)
};
using DeviceOpener = std::function<OpenedDevice(const HidDeviceInfo& device, const HostClock& clock)>;

// The real one: the descriptor and name from sysfs, the reports through hidapi.
OpenedDevice open_hidraw_device(const HidDeviceInfo& device, const HostClock& clock);

class LiveTablets {
 public:
  // `enumerator` must outlive this. `clock` stamps the reports and times the proximity timeout and
  // the rescans: the window's clock, so that pen and mouse events share one time base.
  LiveTablets(HidEnumerator& enumerator, DeviceOpener opener, HostClock clock, const hid::PenMappingSettings& settings = {});
  ~LiveTablets();
  LiveTablets(const LiveTablets&) = delete;
  LiveTablets& operator=(const LiveTablets&) = delete;

  // Rescans when due, takes every report waiting, and appends the pen events they make (tick 0,
  // for the gate to stamp).
  void poll(std::vector<input::InputEvent>& out);

  bool pen_in_range() const;
  std::size_t tablet_count() const { return tablets_.size(); }
  // "pen tablet NAME (PATH)", or "mouse (no pen tablet found)".
  std::string input_description() const;
  // What happened since the last call, to tell the user once each: a tablet found, gone, or
  // unusable (a permission refusal says what to do).
  std::vector<std::string> take_messages();

 private:
  struct Tablet;
  void add(const HidDeviceInfo& device);
  std::string read_firmware(const OpenedDevice& opened, const HidDeviceInfo& device, const std::string& name);
  std::optional<std::vector<std::uint8_t>> switch_by_string(const OpenedDevice& opened, const hid::DeviceRow& row, const std::string& name);
  bool read_switch_string(const OpenedDevice& opened, const hid::DeviceRow& row, const std::string& name);
  bool switch_mode(ReportSource& reports, const hid::DeviceRow* row, const std::string& name);
  void remove(const std::string& path, const std::string& why, std::uint64_t now_us, std::vector<input::InputEvent>& out);
  void read(Tablet& tablet, std::uint64_t now_us, std::vector<input::InputEvent>& out);

  HidDeviceWatch watch_;
  DeviceOpener opener_;
  HostClock clock_;
  hid::PenMappingSettings settings_;
  std::vector<std::unique_ptr<Tablet>> tablets_;
  std::vector<std::string> messages_;
  std::vector<TimedReport> reports_;  // kept to reuse its memory
};

}  // namespace sks::platform
