#pragma once
// Raw input reports to PenSamples for one device: its pen layout, its device table row, the UC-Logic v2
// rewrite when the descriptor is that mode's, and a proximity timeout for devices that never say
// they left. A row's replacement descriptor is read instead of the device's own; the row's mode
// layout (a vendor layout, or UC-Logic v2 with the row's maxima) replaces the descriptor's pens
// once the device was switched, or where the descriptor declares that mode's report but no pen in
// it (a capture of a tablet in its vendor mode). Switches follow the kernel's reading: the tip is
// Tip Switch or Eraser (the eraser end touching, with pressure), the eraser tool is Eraser or
// Invert, In Range holds while touching; the device's row may make Invert or Eraser its second
// barrel button.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "engine/hid/pen_layout.hpp"
#include "engine/hid/pen_sample.hpp"
#include "engine/hid/device_table.hpp"
#include "engine/hid/report_layout.hpp"

namespace sks::hid {

struct DeviceIdentity {
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::string firmware;  // empty when unknown (a capture file)
  // Bytes of the device's own report descriptor (0: unknown): rows that replace a descriptor of
  // that length match on it.
  std::size_t descriptor_length = 0;
  // The host sent the row's mode switch and the device took it: the row's mode layout holds even
  // where the descriptor describes a pen of its own.
  bool switched = false;
};

enum class ReportStatus : std::uint8_t {
  pen,         // decoded into the sample
  not_pen,     // a report of the device that carries no pen (pad, keyboard, vendor, frame)
  unknown_id,  // a report ID the descriptor does not describe
  too_short,   // shorter than the descriptor says; trailing extra bytes are accepted
};

const char* to_string(ReportStatus status);

// libinput forces proximity out after 50 ms of silence, hid-uclogic and the Wacom driver after
// 100 ms; the longer one never cuts a slow (125 Hz) tablet's stroke.
inline constexpr std::uint32_t default_proximity_timeout_us = 100000;

// Pen values outside the range the decoder reads them in (clamped to it): the sign of a descriptor
// or device table row whose maximum is smaller than what the tablet sends.
struct RangeFaults {
  std::uint64_t x = 0;
  std::uint64_t y = 0;
  std::uint64_t pressure = 0;

  std::uint64_t total() const { return x + y + pressure; }
};

class PenDecoder {
 public:
  explicit PenDecoder(const ReportLayout& layout, const DeviceIdentity& device = {},
                      const DeviceTable& table = shipped_device_table());

  const PenLayout& pens() const { return pens_; }
  const DeviceRow* row() const { return row_; }  // null: the descriptor is taken as it is
  bool uclogic_v2() const { return uclogic_v2_; }
  // The row's vendor layout when the reports are read by it, else null.
  const VendorLayout* vendor_layout() const { return vendor_layout_; }
  // How the reports are read when not by the descriptor as it is: "UC-Logic v2 mode" or
  // "vendor layout NAME"; empty otherwise.
  std::string reading() const;
  bool has_pen() const { return !pens_.reports.empty(); }
  std::uint32_t proximity_timeout_us() const { return timeout_us_; }
  const RangeFaults& range_faults() const { return range_faults_; }

  // Fills `sample` only when it returns ReportStatus::pen.
  ReportStatus decode(std::span<const std::uint8_t> report, std::uint64_t time_us, PenSample& sample);

  // A leave sample (in_range false, synthetic) when the pen was in range and no pen report came
  // for the proximity timeout before `now_us`; each stay in range gives at most one.
  std::optional<PenSample> expire(std::uint64_t now_us);

 private:
  void use_mode_layout(const ReportLayout& layout, const DeviceTable& table, bool switched);

  PenLayout pens_;
  const DeviceRow* row_ = nullptr;
  const VendorLayout* vendor_layout_ = nullptr;
  bool uclogic_v2_ = false;
  std::uint32_t timeout_us_ = default_proximity_timeout_us;
  bool in_range_ = false;
  PenSample last_;
  RangeFaults range_faults_;
};

}  // namespace sks::hid
