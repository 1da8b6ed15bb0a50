#include "engine/hid/device_table.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/hid/hid_error.hpp"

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
  const DeviceRow* huion = table.find(0x256c, 0x006d, "HUION_T194_190307");
  ASSERT_NE(huion, nullptr);
  EXPECT_EQ(huion->mode_switch, ModeSwitch::string_descriptor);
  EXPECT_EQ(huion->mode_bytes, std::vector<std::uint8_t>{200});
  EXPECT_EQ(huion->proximity_timeout_us, 100000u);
  EXPECT_EQ(huion->mode_layout, ModeLayout::uclogic_v2);
  EXPECT_EQ(huion->firmware_string, 201);
  EXPECT_EQ(huion->match_text(), "256c:* firmware HUION_*");
  const DeviceRow* deco = table.find(0x28bd, 0x0905, "");
  ASSERT_NE(deco, nullptr);
  EXPECT_EQ(deco->mode_switch, ModeSwitch::output_report);
  EXPECT_EQ(deco->mode_bytes, (std::vector<std::uint8_t>{0x02, 0xb0, 0x04}));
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
  EXPECT_EQ(error_of("[28bd:0075\n"), "t.txt:1: a row starts with [VENDOR:PRODUCT], such as [28bd:0075] or [256c:*]; not '[28bd:0075'");
  EXPECT_EQ(error_of(g430 + "presure max: 3\n"),
            "t.txt:6: unknown key 'presure max' (name, source, why, firmware, firmware string, fixes, x max, y max, pressure max, "
            "mode switch, mode layout, proximity timeout ms, invert bit, eraser bit)");
  EXPECT_EQ(error_of(g430 + "pressure max: 4\n"), "t.txt:6: 'pressure max' is given twice in this row");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nx max: 0\n"),
            "t.txt:5: 'x max' is '0'; it takes a whole number from 1 to 2147483647");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nfixes: flip_z\n"),
            "t.txt:5: unknown fix 'flip_z' (swap_xy, flip_x, flip_y, flip_tilt_y)");
  EXPECT_EQ(error_of("[28bd:0075]\nname: n\nsource: s\nwhy: w\nmode switch: feature 2\n"), "t.txt:5: mode switch: '2' is not a hex byte");
  EXPECT_EQ(error_of("[256c:*]\nname: n\nsource: s\nwhy: w\nmode switch: string 200\n"),
            "t.txt:1: the row 256c:* has a string descriptor mode switch without mode layout: uclogic v2, or that layout without the "
            "switch (its parameters come from that string)");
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

}  // namespace
}  // namespace sks::hid
