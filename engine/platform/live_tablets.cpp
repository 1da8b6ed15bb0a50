#include "engine/platform/live_tablets.hpp"

#include "engine/platform/threaded_report_source.hpp"

#include <algorithm>
#include <exception>
#include <utility>

#include "engine/core/hex.hpp"
#include "engine/hid/descriptor.hpp"
#include "engine/hid/pen_decoder.hpp"
#include "engine/hid/uclogic.hpp"
#include "engine/platform/hid_reader.hpp"
#include "engine/platform/hidraw_sysfs.hpp"

namespace sks::platform {

struct LiveTablets::Tablet {
  HidDeviceInfo device;
  std::string name;
  std::unique_ptr<ReportSource> reports;
  hid::PenDecoder decoder;
  hid::PenEventMapper mapper;
  bool stopped = false;  // its device has gone; removed after its last events
};

OpenedDevice open_hidraw_device(const HidDeviceInfo& device, const HostClock& clock) {
  OpenedDevice opened;
  const std::optional<unsigned> number = hidraw_number(device.path);
  if (!number) throw HidOpenError(device.path + ": not a hidraw node, so its report descriptor cannot be read");
  opened.descriptor = read_report_descriptor(default_sysfs_root, *number);
  const std::optional<HidUevent> uevent = read_hid_uevent(default_sysfs_root, *number);
  opened.name = uevent && !uevent->name.empty() ? uevent->name : device.manufacturer + " " + device.product_name;
  if (const std::optional<std::filesystem::path> node = usb_device_node(default_sysfs_root, *number)) opened.read_string = usbfs_string_reader(*node);
  // Read and stamped by a thread of its own, so that slow frames do not bunch the reports' times.
  opened.reports = std::make_unique<ThreadedReportSource>(std::make_unique<HidReader>(device.path, clock));
  return opened;
}

LiveTablets::LiveTablets(HidEnumerator& enumerator, DeviceOpener opener, HostClock clock, const hid::PenMappingSettings& settings)
    : watch_(enumerator), opener_(std::move(opener)), clock_(std::move(clock)), settings_(settings) {}

LiveTablets::~LiveTablets() = default;

void LiveTablets::poll(std::vector<input::InputEvent>& out) {
  const std::uint64_t now_us = clock_();
  const HidDeviceChanges changes = watch_.poll(now_us);
  for (const HidDeviceInfo& gone : changes.removed) remove(gone.path, "unplugged", now_us, out);
  for (const HidDeviceInfo& added : changes.added) add(added);
  for (std::size_t i = 0; i < tablets_.size();) {
    Tablet& tablet = *tablets_[i];
    read(tablet, now_us, out);
    if (tablet.stopped) remove(tablet.device.path, "stopped", now_us, out);
    else ++i;
  }
}

void LiveTablets::add(const HidDeviceInfo& device) {
  std::string name = device.product_name.empty() ? device.path : device.product_name;
  try {
    // Only a device whose descriptor has a pen is opened: keyboards and pads are left alone.
    OpenedDevice opened = opener_(device, clock_);
    if (!opened.name.empty()) name = opened.name;
    hid::DeviceIdentity identity{device.vendor, device.product, read_firmware(opened, device, name), opened.descriptor.size()};
    const hid::ReportLayout layout = hid::parse_descriptor(opened.descriptor);
    hid::PenDecoder decoder(layout, identity);
    // A tablet switched by reading a string sends what that string's parameters describe (UC-Logic
    // v2) or its row's vendor layout, pen included where its own descriptor hides the pen in a
    // vendor blob, on its first interface (hid-uclogic switches interface 0 only; the others fall silent).
    if (decoder.row() != nullptr && decoder.row()->mode_switch == hid::ModeSwitch::string_descriptor && device.interface_number == 0) {
      if (decoder.row()->mode_layout == hid::ModeLayout::uclogic_v2) {
        if (const std::optional<std::vector<std::uint8_t>> switched = switch_by_string(opened, *decoder.row(), name))
          decoder = hid::PenDecoder(hid::parse_descriptor(*switched), identity);
      } else if (read_switch_string(opened, *decoder.row(), name)) {
        identity.switched = true;
        decoder = hid::PenDecoder(layout, identity);
      }
    }
    if (!decoder.has_pen()) return;
    if (switch_mode(*opened.reports, decoder.row(), name) && decoder.row()->mode_layout == hid::ModeLayout::vendor) {
      identity.switched = true;
      decoder = hid::PenDecoder(layout, identity);
    }
    hid::PenEventMapper mapper(settings_, hid::tablet_shape(decoder.pens()));
    tablets_.push_back(std::make_unique<Tablet>(Tablet{device, name, std::move(opened.reports), std::move(decoder), std::move(mapper)}));
    messages_.push_back("pen tablet " + name + " (" + device.path + ") is the pen now");
  } catch (const std::exception& e) {
    // Not every HID device is ours to read (most hidraw nodes belong to root): said once, skipped.
    messages_.push_back("HID device " + name + " not read: " + e.what());
  }
}

// The firmware string the device's rows look for (a Huion's string 201), or empty: a row that
// needs one matches only when it was read.
std::string LiveTablets::read_firmware(const OpenedDevice& opened, const HidDeviceInfo& device, const std::string& name) {
  const hid::DeviceTable& table = hid::shipped_device_table();
  for (const std::uint8_t index : table.firmware_strings(device.vendor, device.product)) {
    if (!opened.read_string) return "";  // not on USB: no string to read, no row that needs one
    const StringDescriptorRead read = opened.read_string(index);
    const std::optional<std::string> text = read.error.empty() ? string_descriptor_text(read.bytes) : std::nullopt;
    if (!text) {
      messages_.push_back("pen tablet " + name + ": firmware string " + std::to_string(index) + " not read: " +
                          (read.error.empty() ? "the device sent no string descriptor" : read.error));
      // A refused read (no permission, no device node) refuses the others as well: said once.
      if (!read.error.empty()) return "";
      continue;
    }
    const hid::DeviceRow* row = table.find(device.vendor, device.product, *text);
    if (row != nullptr && row->firmware_string == index) return *text;
  }
  return "";
}

// Reading the row's string descriptor switches the tablet; its bytes are the parameters of the
// layout it now sends, made into the descriptor the decoder reads (as Linux's hid-uclogic does).
std::optional<std::vector<std::uint8_t>> LiveTablets::switch_by_string(const OpenedDevice& opened, const hid::DeviceRow& row,
                                                                      const std::string& name) {
  const std::string index = std::to_string(row.mode_bytes.at(0));
  const std::string fallback = "; it is read in its default mode";
  if (!opened.read_string) {
    messages_.push_back("pen tablet " + name + ": its full mode needs string descriptor " + index + ", which cannot be read off USB" + fallback);
    return std::nullopt;
  }
  const StringDescriptorRead read = opened.read_string(row.mode_bytes[0]);
  if (!read.error.empty()) {
    messages_.push_back("pen tablet " + name + ": string descriptor " + index + " not read: " + read.error + fallback);
    return std::nullopt;
  }
  const std::optional<hid::UclogicV2Params> params = hid::parse_uclogic_v2_string(read.bytes);
  if (!params) {
    messages_.push_back("pen tablet " + name + ": string descriptor " + index + " holds no UC-Logic v2 parameters" + fallback);
    return std::nullopt;
  }
  messages_.push_back("pen tablet " + name + ": read string descriptor " + index + ", full mode: X 0.." + std::to_string(params->x_max) +
                      ", Y 0.." + std::to_string(params->y_max) + ", pressure 0.." + std::to_string(params->pressure_max) + " (" + row.why + ")");
  return hid::uclogic_v2_descriptor(*params);
}

// Reading the row's string descriptor switches a tablet whose vendor layout the row gives; what
// the string holds is not needed.
bool LiveTablets::read_switch_string(const OpenedDevice& opened, const hid::DeviceRow& row, const std::string& name) {
  const std::string index = std::to_string(row.mode_bytes.at(0));
  const StringDescriptorRead read = opened.read_string ? opened.read_string(row.mode_bytes[0]) : StringDescriptorRead{{}, "not on USB"};
  if (!read.error.empty()) {
    messages_.push_back("pen tablet " + name + ": string descriptor " + index + " not read: " + read.error + "; it is read in its default mode");
    return false;
  }
  messages_.push_back("pen tablet " + name + ": read string descriptor " + index + " (" + row.why + ")");
  return true;
}

// The device table's report mode switch, sent as the tablet opens: the report that unlocks its
// full mode. True when the device took it.
bool LiveTablets::switch_mode(ReportSource& reports, const hid::DeviceRow* row, const std::string& name) {
  if (row == nullptr || row->mode_switch == hid::ModeSwitch::none || row->mode_switch == hid::ModeSwitch::string_descriptor) return false;
  const bool feature = row->mode_switch == hid::ModeSwitch::feature_report;
  const std::string what = std::string(feature ? "feature" : "output") + " report " + hex_bytes(row->mode_bytes);
  if (!reports.send(feature ? ReportSource::OutgoingReport::feature : ReportSource::OutgoingReport::output, row->mode_bytes)) {
    messages_.push_back("pen tablet " + name + ": " + what + " not taken: " + reports.error());
    return false;
  }
  messages_.push_back("pen tablet " + name + ": sent " + what + " (" + std::string(row->why) + ")");
  return true;
}

void LiveTablets::remove(const std::string& path, const std::string& why, std::uint64_t now_us, std::vector<input::InputEvent>& out) {
  const auto gone = std::find_if(tablets_.begin(), tablets_.end(), [&](const auto& t) { return t->device.path == path; });
  if (gone == tablets_.end()) return;
  if ((*gone)->mapper.in_range()) {
    // A leave for the pen that was in range, so that no stroke is left hanging.
    hid::PenSample leave;
    leave.time_us = now_us;
    leave.synthetic = true;
    (*gone)->mapper.map(leave, out);
  }
  const std::string& error = (*gone)->reports->error();
  messages_.push_back("pen tablet " + (*gone)->name + " (" + path + ") " + why + (error.empty() ? "" : ": " + error));
  tablets_.erase(gone);
  if (tablets_.empty()) messages_.push_back("the mouse is the pen now");
}

void LiveTablets::read(Tablet& tablet, std::uint64_t now_us, std::vector<input::InputEvent>& out) {
  reports_.clear();
  const bool open = tablet.reports->drain(reports_, 4096);
  hid::PenSample sample;
  for (const TimedReport& report : reports_)
    if (tablet.decoder.decode(report.bytes, report.time_us, sample) == hid::ReportStatus::pen) tablet.mapper.map(sample, out);
  if (const std::optional<hid::PenSample> leave = tablet.decoder.expire(now_us)) tablet.mapper.map(*leave, out);
  if (!open) tablet.stopped = true;
}

bool LiveTablets::pen_in_range() const {
  return std::any_of(tablets_.begin(), tablets_.end(), [](const auto& t) { return t->mapper.in_range(); });
}

std::string LiveTablets::input_description() const {
  if (tablets_.empty()) return "mouse (no pen tablet found)";
  return "pen tablet " + tablets_.front()->name + " (" + tablets_.front()->device.path + ")" +
         (tablets_.size() > 1 ? " and " + std::to_string(tablets_.size() - 1) + " more" : "");
}

std::vector<std::string> LiveTablets::take_messages() { return std::exchange(messages_, {}); }

}  // namespace sks::platform
