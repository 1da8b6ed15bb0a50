#include "engine/platform/live_tablets.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <span>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/input/quantize.hpp"
#include "tests/support/hid_descriptors.hpp"

namespace sks::platform {
namespace {

using input::EventKind;

class FakeEnumerator : public HidEnumerator {
 public:
  std::vector<HidDeviceInfo> present;
  std::vector<HidDeviceInfo> enumerate() override { return present; }
};

// Reports that arrive at their times on the test's clock, counted from when the device was
// opened; `gone` makes the next drain fail.
class TimedReports : public ReportSource {
 public:
  TimedReports(const std::uint64_t& now, std::vector<TimedReport> reports) : now_(now), reports_(std::move(reports)) {
    for (TimedReport& r : reports_) r.time_us += now;
  }
  bool drain(std::vector<TimedReport>& out, std::size_t) override {
    if (gone) {
      error_ = "read error: device disconnected";
      return false;
    }
    while (next_ < reports_.size() && reports_[next_].time_us <= now_) out.push_back(reports_[next_++]);
    return true;
  }
  const std::string& error() const override { return error_; }
  bool send(OutgoingReport kind, std::span<const std::uint8_t> report) override {
    sent.push_back({kind, std::vector<std::uint8_t>(report.begin(), report.end())});
    if (refuse_sends) error_ = "/dev/hidraw4: the device refused the feature report: Broken pipe";
    return !refuse_sends;
  }
  bool gone = false;
  bool refuse_sends = false;
  std::vector<std::pair<OutgoingReport, std::vector<std::uint8_t>>> sent;

 private:
  const std::uint64_t& now_;
  std::vector<TimedReport> reports_;
  std::size_t next_ = 0;
  std::string error_;
};

// The pen as an absolute mouse (report 9: buttons, X, Y, pressure 0..1023; no In Range).
TimedReport pen_report(std::uint64_t t, std::uint16_t x, std::uint16_t y, std::uint16_t pressure) {
  return {t, {0x09, static_cast<std::uint8_t>(pressure > 0 ? 1 : 0), static_cast<std::uint8_t>(x & 0xff), static_cast<std::uint8_t>(x >> 8),
              static_cast<std::uint8_t>(y & 0xff), static_cast<std::uint8_t>(y >> 8), static_cast<std::uint8_t>(pressure & 0xff),
              static_cast<std::uint8_t>(pressure >> 8)}};
}

HidDeviceInfo tablet_device() {
  HidDeviceInfo d;
  d.path = "/dev/hidraw4";
  d.vendor = 0x256c;
  d.product = 0x006d;
  d.product_name = "Tablet";
  return d;
}

class LiveTabletsTest : public ::testing::Test {
 protected:
  std::uint64_t now = 5000000;
  FakeEnumerator enumerator;
  TimedReports* reports = nullptr;  // owned by the tablets once opened
  std::vector<std::uint8_t> descriptor = test::mouse_pen;
  std::string refusal;  // when set, opening throws this
  StringDescriptorReader strings;  // the device's string descriptors; empty: not on USB
  std::vector<TimedReport> arriving = {pen_report(100000, 16384, 16384, 0), pen_report(105000, 16384, 16384, 512),
                                       pen_report(110000, 20000, 16384, 600), pen_report(115000, 20000, 16384, 0)};

  std::unique_ptr<LiveTablets> make() {
    return std::make_unique<LiveTablets>(
        enumerator,
        [this](const HidDeviceInfo&, const HostClock&) {
          if (!refusal.empty()) throw std::runtime_error(refusal);
          auto source = std::make_unique<TimedReports>(now, arriving);
          reports = source.get();
          return OpenedDevice{"Huion Kamvas 13", descriptor, std::move(source), strings};
        },
        [this] { return now; });
  }

  static std::vector<EventKind> kinds(const std::vector<input::InputEvent>& events) {
    std::vector<EventKind> out;
    for (const input::InputEvent& e : events) out.push_back(e.kind);
    return out;
  }
};

// A string descriptor as a USB device sends it: bLength, type 3, UTF-16LE.
std::vector<std::uint8_t> usb_string(const std::string& text) {
  std::vector<std::uint8_t> out = {static_cast<std::uint8_t>(2 + 2 * text.size()), 3};
  for (const char c : text) out.insert(out.end(), {static_cast<std::uint8_t>(c), 0});
  return out;
}

// The tablet on its first USB interface, where a Huion's pen is.
HidDeviceInfo huion_pen_interface() {
  HidDeviceInfo d = tablet_device();
  d.interface_number = 0;
  return d;
}

// A Huion whose firmware string (201) picks its device table row, and whose string 200 switches
// it to the UC-Logic v2 mode: its descriptor hides the pen in a vendor blob, the switched
// layout has it (the HS610's parameters: X 0..50800, Y 0..31750, pressure 0..8191).
TEST_F(LiveTabletsTest, AHuionIsSwitchedByReadingItsStringDescriptors) {
  descriptor = {0x06, 0x00, 0xff, 0x09, 0x01, 0xa1, 0x01, 0x85, 0x08, 0x75, 0x58, 0x95, 0x01, 0x09, 0x01, 0x81, 0x02, 0xc0};
  std::vector<int> read;
  strings = [&](std::uint8_t index) {
    read.push_back(index);
    if (index == 201) return StringDescriptorRead{usb_string("HUION_T194_190307"), ""};
    if (index == 200) return StringDescriptorRead{{0x13, 0x03, 0x70, 0xc6, 0x00, 0x06, 0x7c, 0x00, 0xff, 0x1f, 0xd8, 0x13, 0x03, 0x0d}, ""};
    return StringDescriptorRead{{}, "no such string"};
  };
  // The tip touching: a v2 report, its X and Y high bytes after the pressure.
  arriving = {{100000, {0x08, 0x81, 0x45, 0x23, 0x89, 0x67, 0xff, 0x0f, 0x00, 0x00, 0x0a, 0xec}}};
  enumerator.present = {huion_pen_interface()};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  EXPECT_EQ(read, (std::vector<int>{201, 200}));
  const std::vector<std::string> messages = tablets->take_messages();
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].rfind("pen tablet Huion Kamvas 13: read string descriptor 200, full mode: X 0..50800, Y 0..31750, pressure 0..8191", 0), 0u)
      << messages[0];
  EXPECT_EQ(messages[1], "pen tablet Huion Kamvas 13 (/dev/hidraw4) is the pen now");
  now += 100000;
  tablets->poll(events);
  ASSERT_FALSE(events.empty()) << "the switched tablet's reports are pen reports";
  EXPECT_EQ(events.back().kind, EventKind::pen_down);
}

TEST_F(LiveTabletsTest, AHuionWhoseStringsCannotBeReadStaysInItsDefaultMode) {
  strings = [](std::uint8_t index) { return StringDescriptorRead{{}, "/dev/bus/usb/001/004: string descriptor " + std::to_string(index) + ": Permission denied"}; };
  enumerator.present = {huion_pen_interface()};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  EXPECT_EQ(tablets->take_messages(),
            (std::vector<std::string>{"pen tablet Huion Kamvas 13: firmware string 201 not read: /dev/bus/usb/001/004: string descriptor 201: Permission denied",
                                      "pen tablet Huion Kamvas 13 (/dev/hidraw4) is the pen now"}))
      << "without its firmware its row is not used, and its default descriptor's pen is read";
}

TEST_F(LiveTabletsTest, ATabletPluggedInBecomesThePenAndItsReportsPenEvents) {
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  EXPECT_EQ(tablets->input_description(), "mouse (no pen tablet found)");
  EXPECT_TRUE(tablets->take_messages().empty());

  enumerator.present = {tablet_device()};
  now += 1000000;  // the next rescan
  tablets->poll(events);
  EXPECT_EQ(tablets->input_description(), "pen tablet Huion Kamvas 13 (/dev/hidraw4)");
  EXPECT_EQ(tablets->take_messages(), std::vector<std::string>{"pen tablet Huion Kamvas 13 (/dev/hidraw4) is the pen now"});
  ASSERT_TRUE(events.empty()) << "nothing has arrived yet";
  now = 6110000;
  tablets->poll(events);
  EXPECT_EQ(kinds(events), (std::vector{EventKind::pen_hover, EventKind::pen_down, EventKind::pen_move}));
  EXPECT_TRUE(tablets->pen_in_range());
  EXPECT_EQ(events[1].time_us, 6105000u) << "stamped when read";
  EXPECT_EQ(events[2].x, input::quantize_position(20000.0 / 32767.0 * 1280.0)) << "the tablet's width across the canvas";
  EXPECT_GT(events[2].pressure, events[1].pressure);
}

TEST_F(LiveTabletsTest, APenThatFallsSilentLeavesAfterTheProximityTimeout) {
  enumerator.present = {tablet_device()};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  now = 5116000;
  tablets->poll(events);
  EXPECT_TRUE(tablets->pen_in_range());
  events.clear();
  now = 5300000;
  tablets->poll(events);
  EXPECT_EQ(kinds(events), std::vector{EventKind::pen_leave});
  EXPECT_FALSE(tablets->pen_in_range()) << "the mouse is the pen again";
}

TEST_F(LiveTabletsTest, UnpluggedInRangeThePenLeavesAndTheMouseIsThePenAgain) {
  enumerator.present = {tablet_device()};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  now = 5106000;
  tablets->poll(events);
  ASSERT_TRUE(tablets->pen_in_range());
  tablets->take_messages();
  events.clear();
  reports->gone = true;
  tablets->poll(events);
  EXPECT_EQ(kinds(events), (std::vector{EventKind::pen_up, EventKind::pen_leave})) << "no stroke is left hanging";
  EXPECT_EQ(tablets->tablet_count(), 0u);
  EXPECT_EQ(tablets->take_messages(), (std::vector<std::string>{
                                          "pen tablet Huion Kamvas 13 (/dev/hidraw4) stopped: read error: device disconnected",
                                          "the mouse is the pen now"}));
  EXPECT_EQ(tablets->input_description(), "mouse (no pen tablet found)");
}

TEST_F(LiveTabletsTest, ATabletWithAModeSwitchInTheQuirkTableIsSentItAsItOpens) {
  HidDeviceInfo wacom = tablet_device();
  wacom.vendor = 0x056a;
  wacom.product = 0x037a;  // CTL-472: feature report 02 02 selects the tablet mode
  enumerator.present = {wacom};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  ASSERT_NE(reports, nullptr);
  ASSERT_EQ(reports->sent.size(), 1u);
  EXPECT_EQ(reports->sent[0].first, ReportSource::OutgoingReport::feature);
  EXPECT_EQ(reports->sent[0].second, (std::vector<std::uint8_t>{0x02, 0x02}));
  const std::vector<std::string> messages = tablets->take_messages();
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].rfind("pen tablet Huion Kamvas 13: sent feature report 02 02 (", 0), 0u) << messages[0];
}

// Huion's row matches on the firmware string, which hidraw cannot read (nor the string descriptor
// its switch needs): a live Huion is read in its default mode, and nothing is sent to it.
TEST_F(LiveTabletsTest, AHuionIsReadInItsDefaultMode) {
  HidDeviceInfo huion = tablet_device();
  huion.vendor = 0x256c;
  enumerator.present = {huion};
  const std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  EXPECT_EQ(tablets->tablet_count(), 1u);
  EXPECT_TRUE(reports->sent.empty());
  EXPECT_EQ(tablets->take_messages(), std::vector<std::string>{"pen tablet Huion Kamvas 13 (/dev/hidraw4) is the pen now"});
}

TEST_F(LiveTabletsTest, ADeviceWithoutAPenIsLeftAloneAndARefusalIsSaidOnce) {
  descriptor = {0x05, 0x01, 0x09, 0x06, 0xa1, 0x01, 0x05, 0x07, 0x19, 0xe0, 0x29, 0xe7, 0x15, 0x00,
                0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02, 0xc0};  // a keyboard's modifier byte
  enumerator.present = {tablet_device()};
  std::unique_ptr<LiveTablets> tablets = make();
  std::vector<input::InputEvent> events;
  tablets->poll(events);
  EXPECT_EQ(tablets->tablet_count(), 0u);
  EXPECT_TRUE(tablets->take_messages().empty()) << "a keyboard is not worth a word";

  refusal = "cannot open /dev/hidraw4: permission denied (hidraw nodes belong to root: add a udev rule, see docs/hid.md)";
  tablets = make();
  tablets->poll(events);
  EXPECT_EQ(tablets->take_messages(), std::vector<std::string>{"HID device Tablet not read: " + refusal});
  now += 3000000;
  tablets->poll(events);
  EXPECT_TRUE(tablets->take_messages().empty()) << "said once, not at every rescan";
  EXPECT_EQ(tablets->input_description(), "mouse (no pen tablet found)");
}

}  // namespace
}  // namespace sks::platform
