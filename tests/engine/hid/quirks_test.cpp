#include "engine/hid/quirks.hpp"

#include <gtest/gtest.h>

namespace sks::hid {
namespace {

TEST(HidQuirks, RowsMatchOnVendorProductAndFirmware) {
  const Quirk* g430 = find_quirk(0x28bd, 0x0075, "");
  ASSERT_NE(g430, nullptr);
  EXPECT_EQ(g430->pressure_max, 2047);
  EXPECT_EQ(find_quirk(0x28bd, 0x0076, ""), nullptr);
  EXPECT_EQ(find_quirk(0x256c, 0x006d, ""), nullptr) << "Huion rows need the firmware string";
  const Quirk* huion = find_quirk(0x256c, 0x006d, "HUION_T194_190307");
  ASSERT_NE(huion, nullptr);
  EXPECT_EQ(huion->mode_switch, ModeSwitch::string_descriptor);
  ASSERT_EQ(huion->mode_bytes.size(), 1u);
  EXPECT_EQ(huion->mode_bytes[0], 200);
  const Quirk* deco = find_quirk(0x28bd, 0x0905, "");
  ASSERT_NE(deco, nullptr);
  EXPECT_EQ(deco->mode_switch, ModeSwitch::output_report);
}

TEST(HidQuirks, EveryRowSaysWhy) {
  for (const Quirk& q : quirk_table()) {
    EXPECT_FALSE(q.why.empty());
    EXPECT_NE(q.vendor, 0);
    EXPECT_EQ(q.mode_switch == ModeSwitch::none, q.mode_bytes.empty());
  }
}

}  // namespace
}  // namespace sks::hid
