#include "engine/hid/device_table.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/hid_error.hpp"
#include "engine/hid/pen_layout.hpp"

namespace sks::hid {
namespace {

std::string error_of(const std::string& text) {
  try {
    DeviceTable::parse(text, "t.txt");
  } catch (const HidError& e) {
    return e.what();
  }
  return "";
}

const std::string g430 = "[28bd:0075]\nname: XP-Pen G430\nsource: a dump\nwhy: pressure past its maximum\npressure max: 2047\n";

TEST(DeviceTable, TheShippedTableParsesAndEveryRowSaysWhereItsFactsCameFrom) {
  const DeviceTable& table = shipped_device_table();
  ASSERT_FALSE(table.rows().empty());
  for (const DeviceRow& row : table.rows()) {
    EXPECT_NE(row.vendor, 0) << row.line;
    EXPECT_FALSE(row.name.empty()) << row.line;
    EXPECT_FALSE(row.source.empty()) << row.line;
    EXPECT_FALSE(row.why.empty()) << row.line;
    EXPECT_EQ(row.mode_switch == ModeSwitch::none, row.mode_bytes.empty()) << row.line;
  }
}

TEST(DeviceTable, RowsMatchOnVendorProductAndFirmware) {
  const DeviceTable& table = shipped_device_table();
  const DeviceRow* g430_row = table.find(0x28bd, 0x0075, "");
  ASSERT_NE(g430_row, nullptr);
  EXPECT_EQ(g430_row->pressure_max, 2047);
  EXPECT_EQ(table.find(0x28bd, 0x0076, ""), nullptr);
  EXPECT_EQ(table.find(0x256c, 0x006d, ""), nullptr) << "the Huion row needs the firmware string";
  // A Huion firmware no source names gets the family's row, whose parameters come from string 200.
  const DeviceRow* huion = table.find(0x256c, 0x006d, "HUION_T999_190307");
  ASSERT_NE(huion, nullptr);
  EXPECT_EQ(huion->mode_switch, ModeSwitch::string_descriptor);
  EXPECT_EQ(huion->mode_bytes, std::vector<std::uint8_t>{200});
  EXPECT_EQ(huion->proximity_timeout_us, 100000u);
  EXPECT_EQ(huion->mode_layout, ModeLayout::uclogic_v2);
  EXPECT_EQ(huion->firmware_string, 201);
  EXPECT_EQ(huion->match_text(), "256c:* firmware HUION_*");
  // The HS610's firmware (OpenTabletDriver's Huion/HS610.json) gets its own row, with its maxima.
  const DeviceRow* hs610 = table.find(0x256c, 0x006d, "HUION_T194_190307");
  ASSERT_NE(hs610, nullptr);
  EXPECT_EQ(hs610->match_text(), "256c:006d firmware HUION_T194_*");
  EXPECT_EQ(hs610->mode_layout, ModeLayout::uclogic_v2);
  EXPECT_EQ(hs610->x_max, 50800);
  EXPECT_EQ(hs610->y_max, 31750);
  EXPECT_EQ(hs610->pressure_max, 8191);
  EXPECT_EQ(hs610->width_mm, 254.0);
  EXPECT_EQ(hs610->height_mm, 158.75);
  const DeviceRow* deco = table.find(0x28bd, 0x0905, "UG901_BPU1002_200924");
  ASSERT_NE(deco, nullptr);
  EXPECT_EQ(deco->mode_switch, ModeSwitch::output_report);
  EXPECT_EQ(deco->mode_bytes, (std::vector<std::uint8_t>{0x02, 0xb0, 0x04}));
  EXPECT_EQ(deco->mode_layout, ModeLayout::vendor);
  EXPECT_EQ(table.layouts()[deco->vendor_layout].name, "xp-pen");
}

// Every row's source names where its facts came from; the imported ones name their file.
TEST(DeviceTable, TheShippedTableHoldsEveryImportedTablet) {
  const DeviceTable& table = shipped_device_table();
  std::size_t imported = 0, switched = 0;
  for (const DeviceRow& row : table.rows()) {
    EXPECT_FALSE(row.source.empty());
    if (!row.source.starts_with("OpenTabletDriver ada667ba Configurations/")) continue;
    ++imported;
    switched += row.mode_layout != ModeLayout::descriptor;
  }
  EXPECT_GE(imported, 400u);
  EXPECT_GE(switched, 200u);
}

TEST(DeviceTable, TheMostSpecificRowWins) {
  const DeviceTable table = DeviceTable::parse(
      "[256c:*]\nname: any Huion\nsource: s\nwhy: w\nproximity timeout ms: 50\n"
      "[256c:*]\nfirmware: HUION_T1*\nfirmware string: 201\nname: T1 family\nsource: s\nwhy: w\nproximity timeout ms: 60\n"
      "[256c:006d]\nname: HS610\nsource: s\nwhy: w\nfixes: flip_tilt_y swap_xy\n"
      "[256c:*]\nfirmware: HUION_*\nfirmware string: 201\nname: v2 firmware\nsource: s\nwhy: w\nmode switch: string 200\nmode layout: uclogic v2\n",
      "t.txt");
  EXPECT_EQ(table.find(0x256c, 0x006d, "HUION_T194")->name, "HS610") << "an exact product before any";
  EXPECT_EQ(table.find(0x256c, 0x006e, "HUION_T194")->name, "T1 family") << "then the longest firmware prefix";
  EXPECT_EQ(table.find(0x256c, 0x006e, "HUION_M1")->name, "v2 firmware");
  EXPECT_EQ(table.find(0x256c, 0x006e, "")->name, "any Huion");
  EXPECT_EQ(table.find(0x256c, 0x006d, "")->fixes, row_fix::flip_tilt_y | row_fix::swap_xy);
  EXPECT_EQ(table.firmware_strings(0x256c, 0x006d), std::vector<std::uint8_t>{201}) << "where to look for the firmware";
  EXPECT_TRUE(table.firmware_strings(0x28bd, 0x0075).empty());
}

TEST(DeviceTable, CommentsBlankLinesAndCarriageReturnsAreAllowed) {
  const DeviceTable table = DeviceTable::parse("# a table\r\n\r\n" + g430 + "  # the end\r\n", "t.txt");
  ASSERT_EQ(table.rows().size(), 1u);
  EXPECT_EQ(table.rows()[0].why, "pressure past its maximum");
  EXPECT_EQ(table.rows()[0].line, 3u);
}

TEST(DeviceTable, ABadRowIsNamedWithItsLine) {
  EXPECT_EQ(error_of("name: x\n"), "t.txt:1: a key before the first [VENDOR:PRODUCT] row");
  EXPECT_EQ(error_of("[28bd:75]\n"), "t.txt:1: the product id '75' is not four hex digits");
  EXPECT_EQ(error_of("[28bd-0075]\n"), "t.txt:1: expected [VENDOR:PRODUCT], not '[28bd-0075]'");
  EXPECT_EQ(error_of("[28bd:0075\n"), "t.txt:1: a row starts with [VENDOR:PRODUCT], such as [28bd:0075] or [256c:*], a layout with [layout NAME]; not '[28bd:0075'");
  EXPECT_EQ(error_of(g430 + "presure max: 3\n"),
            "t.txt:6: unknown key 'presure max' (name, source, why, firmware, firmware string, descriptor length, descriptor, fixes, "
            "x max, y max, pressure max, size mm, mode switch, mode layout, proximity timeout ms, invert bit, eraser bit)");
  EXPECT_EQ(error_of(g430 + "pressure max: 4\n"), "t.txt:6: 'pressure max' is given twice in this row");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nx max: 0\n"),
            "t.txt:5: 'x max' is '0'; it takes a whole number from 1 to 2147483647");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nfixes: flip_z\n"),
            "t.txt:5: unknown fix 'flip_z' (swap_xy, flip_x, flip_y, flip_tilt_y)");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nmode switch: feature 2\n"), "t.txt:5: mode switch: '2' is not a hex byte");
  EXPECT_EQ(error_of("[256c:*]\nname: n\nsource: s\nwhy: w\nmode switch: string 200\n"),
            "t.txt:1: the row 256c:* has a string descriptor mode switch without the mode layout it gives (uclogic v2 or a vendor layout)");
  EXPECT_EQ(error_of("[256c:*]\nname: n\nsource: s\nwhy: w\nmode layout: uclogic v2\n"),
            "t.txt:1: the row 256c:* has mode layout: uclogic v2 without its mode switch: string 200 (the layout's parameters come "
            "from that string)");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nmode switch: string 0\n"),
            "t.txt:5: 'mode switch: string' is '0'; it takes a whole number from 1 to 255");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nmode switch: usb 02\n"),
            "t.txt:5: mode switch is feature, output or string; not 'usb'");
  EXPECT_EQ(error_of("[256c:*]\nname: n\nsource: s\nwhy: w\nfirmware: HUION_\n"),
            "t.txt:5: firmware is a prefix ending in *, such as HUION_*; not 'HUION_'");
  EXPECT_EQ(error_of("[256c:*]\nname: n\nsource: s\nwhy: w\nfirmware: HUION_*\n"),
            "t.txt:1: the row 256c:* firmware HUION_* has firmware and firmware string together or not at all (the prefix, and the "
            "string descriptor that holds it)");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nwhy: w\n"), "t.txt:1: the row 28bd:0075 has no source (where its facts came from)");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\n"), "t.txt:1: the row 28bd:0075 has no why (what goes wrong without it)");
  EXPECT_EQ(error_of(g430 + g430), "t.txt:6: the row 28bd:0075 matches the same devices as the row at line 1");
  EXPECT_EQ(error_of(g430 + "why\n"), "t.txt:6: expected KEY: VALUE, not 'why'");
  EXPECT_EQ(error_of(g430 + "name:\n"), "t.txt:6: 'name' is given twice in this row");
  using namespace std::string_literals;
  EXPECT_EQ(error_of("[28bd:0075]\nname: a\0b\n"s), "t.txt:2: a control byte in 'name: a\\x00b'");
}


const std::string pen_layout =
    "[layout pad8]\nsource: s\nreport id: 08\nlength: 8\nnot pen when: byte 1 & 40 = 40\nx: 2:16\ny: 4:16\npressure: 6:16\n";
const std::string pad8_row = "[256c:0099]\nname: n\nsource: s\nwhy: w\nmode layout: pad8\nx max: 100\ny max: 50\npressure max: 1023\n";

// A replacement descriptor, as hid-uclogic gives one: for an interface whose own descriptor has
// the length the row names, and only for it.
TEST(DeviceTable, ARowReplacesADescriptorOfTheLengthItNames) {
  const DeviceTable table = DeviceTable::parse(
      "[5543:0042]\nname: any PF1209\nsource: s\nwhy: w\n"
      "[5543:0042]\ndescriptor length: 234\nname: PF1209\nsource: s\nwhy: w\n"
      "descriptor: 05 0d 09 02 a1 01 85 07 09 20 a1 00 09 42 15 00 25 01 75 01 95 01 81 02 c0 c0\n",
      "t.txt");
  const DeviceRow* own = table.find(0x5543, 0x0042, "", 234);
  ASSERT_NE(own, nullptr);
  EXPECT_EQ(own->name, "PF1209");
  EXPECT_EQ(own->descriptor.size(), 26u);
  EXPECT_EQ(own->match_text(), "5543:0042 descriptor of 234 bytes");
  EXPECT_EQ(table.find(0x5543, 0x0042, "", 233)->name, "any PF1209");
  EXPECT_EQ(table.find(0x5543, 0x0042, "")->name, "any PF1209") << "a descriptor of unknown length is not replaced";
}

TEST(DeviceTable, ABadReplacementDescriptorIsNamedWithItsLine) {
  const std::string row = "[5543:0042]\nname: n\nsource: s\nwhy: w\ndescriptor length: 234\n";
  EXPECT_EQ(error_of(row + "descriptor: 05 0d 0\n"), "t.txt:6: descriptor: '0' is not a hex byte");
  EXPECT_EQ(error_of(row + "descriptor: c0\n"), "t.txt:6: descriptor: descriptor byte 0: End Collection without a Collection");
  EXPECT_EQ(error_of("[5543:0042]\nname: n\nsource: s\nwhy: w\ndescriptor: 05 0d\n"),
            "t.txt:1: the row 5543:0042 replaces the descriptor without descriptor length (the kernel replaces only a descriptor of the "
            "length it knows)");
  EXPECT_EQ(error_of(row + "descriptor length: 2\n"), "t.txt:6: 'descriptor length' is given twice in this row");
  EXPECT_EQ(error_of("[5543:0042]\nname: n\nsource: s\nwhy: w\ndescriptor length: 5000\n"),
            "t.txt:5: 'descriptor length' is '5000'; it takes a whole number from 1 to 4096");
}

TEST(DeviceTable, ARowNamesAVendorLayoutGivenAnywhereInTheTable) {
  const DeviceTable table = DeviceTable::parse(pad8_row + "size mm: 152.4 x 95.25\n" + pen_layout, "t.txt");
  ASSERT_EQ(table.layouts().size(), 1u);
  const DeviceRow& row = table.rows()[0];
  EXPECT_EQ(row.mode_layout, ModeLayout::vendor);
  EXPECT_EQ(table.layouts()[row.vendor_layout].name, "pad8");
  EXPECT_EQ(row.width_mm, 152.4);
  EXPECT_EQ(row.height_mm, 95.25);
  EXPECT_EQ(table.layouts()[0].line, 10u);
}

TEST(DeviceTable, ABadLayoutOrLayoutNameIsNamedWithItsLine) {
  EXPECT_EQ(error_of(pad8_row), "t.txt:1: the row 256c:0099 has the mode layout 'pad8', which the table does not lay out (descriptor, uclogic v2)");
  EXPECT_EQ(error_of("[256c:0099]\nname: n\nsource: s\nwhy: w\nmode layout: pad8\n" + pen_layout),
            "t.txt:1: the row 256c:0099 has the vendor layout 'pad8' without x max, y max and pressure max (no descriptor gives them)");
  EXPECT_EQ(error_of(pen_layout + pen_layout), "t.txt:9: a second layout 'pad8' (the first at line 1)");
  EXPECT_EQ(error_of("[layout ]\n"), "t.txt:1: a layout needs a name: [layout NAME]");
  EXPECT_EQ(error_of("[layout l]\nsource: s\nlength: 8\nx: 2:16\n"), "t.txt:1: the layout 'l' has no x or no y");
  EXPECT_EQ(error_of("[layout l]\nsource: s\nlength: 4\nx: 2:16\ny: 4:16\n"), "t.txt:1: the layout 'l' reads past its length of 4 bytes");
  EXPECT_EQ(error_of("[layout l]\nlength: 8\nx: 2:16\ny: 4:16\n"), "t.txt:1: the layout 'l' has no source (where its facts came from)");
  EXPECT_EQ(error_of("[layout l]\nx: 2\n"),
            "t.txt:2: 'x' is BYTE:BITS, a second BYTE:BITS for its high bits, then signed or negated if so, such as 2:16 10:8; not '2'");
  EXPECT_EQ(error_of("[layout l]\nx: 2:16 8:8 signed\n"), "t.txt:2: 'x' cannot be signed and split: '2:16 8:8 signed'");
  EXPECT_EQ(error_of("[layout l]\nx: 2:32 8:8\n"), "t.txt:2: 'x' takes at most 32 bits in all; not '2:32 8:8'");
  EXPECT_EQ(error_of("[layout l]\ntip: 1.8\n"), "t.txt:2: 'tip' is BYTE.BIT, such as 1.0; not '1.8'");
  EXPECT_EQ(error_of("[layout l]\nreport id: 8\n"), "t.txt:2: 'report id' is a hex byte such as 08, or none; not '8'");
  EXPECT_EQ(error_of("[layout l]\nlength: 65\n"), "t.txt:2: 'length' is the report's bytes, its ID included, from 2 to 64; not '65'");
  EXPECT_EQ(error_of("[layout l]\npen when: byte 1 is 40\n"),
            "t.txt:2: 'pen when' takes tests such as 'byte 1 = c0' or 'byte 1 & 40 = 40', apart by commas; not 'byte 1 is 40'");
  EXPECT_EQ(error_of("[layout l]\npen when: byte 1 & 40 = 41\n"), "t.txt:2: 'pen when' tests 'byte 1 & 40 = 41', which no byte passes");
  EXPECT_EQ(error_of("[layout l]\nsource: s\nlength: 8\nx: 2:16\ny: 4:16\nnot pen when: byte 9 = 00\n"),
            "t.txt:1: the layout 'l' tests byte 9, past its length of 8 bytes");
  EXPECT_EQ(error_of("[layout l]\nname: n\n"), "t.txt:2: 'name' is not a layout key (" + std::string(vendor_layout_keys) + ")");
  EXPECT_EQ(error_of(g430 + "size mm: 10 by 20\n"),
            "t.txt:6: size mm is WIDTH x HEIGHT in mm, each above 0 and under 10000, such as 152.4 x 95.25; not '10 by 20'");
}

}  // namespace
}  // namespace sks::hid

namespace sks::hid {
namespace {

// The Waltop rows hold hid-waltop's replacement descriptors as the kernel wrote them: each pen's
// ranges and size are those its comments state (in thousandths of an inch).
TEST(DeviceTable, TheWaltopRowsGiveTheKernelsRanges) {
  struct Stated {
    std::uint16_t product;
    std::size_t own_length;
    std::int64_t x_max, y_max;
    double x_thousandths, y_thousandths;
  };
  for (const Stated& w : {Stated{0x0032, 222, 10000, 6000, 5000, 3000}, Stated{0x0034, 269, 20000, 12500, 10000, 6250},
                          Stated{0x0037, 241, 12288, 9216, 6000, 4500}, Stated{0x0038, 241, 17920, 10752, 8750, 5250},
                          Stated{0x0501, 300, 18000, 11000, 9000, 5500}, Stated{0x0500, 309, 16383, 16383, 12000, 7250},
                          Stated{0x0502, 335, 20000, 12000, 10000, 6000}}) {
    SCOPED_TRACE(w.product);
    const DeviceRow* row = shipped_device_table().find(0x172f, w.product, "", w.own_length);
    ASSERT_NE(row, nullptr);
    ASSERT_FALSE(row->descriptor.empty());
    const PenLayout pens = find_pens(parse_descriptor(row->descriptor));
    ASSERT_FALSE(pens.reports.empty());
    const PenReport& pen = pens.reports[0];
    EXPECT_EQ(pen.report_id, 16);
    EXPECT_EQ(pen.x.logical_max, w.x_max);
    EXPECT_EQ(pen.y.logical_max, w.y_max);
    EXPECT_NEAR(pen.x.length_mm, w.x_thousandths * 0.0254, 1e-9);
    EXPECT_NEAR(pen.y.length_mm, w.y_thousandths * 0.0254, 1e-9);
    EXPECT_EQ(pen.pressure.logical_max, 1023);
  }
}

}  // namespace
}  // namespace sks::hid
