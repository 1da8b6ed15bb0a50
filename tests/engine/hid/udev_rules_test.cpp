#include "engine/hid/udev_rules.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace sks::hid {
namespace {

const char* const table_text = R"([256c:006d]
name: Huion HS610
source: a test
why: a test

[256c:*]
firmware: HUION_*
firmware string: 201
name: Huion (UC-Logic v2 firmware)
source: a test
why: a test

[28bd:0075]
name: XP-Pen Deco 03
source: a test
why: a test

[28bd:0075]
firmware: 1.2*
firmware string: 4
name: XP-Pen Deco 03, later firmware
source: a test
why: a test
)";

std::vector<std::string> rule_lines(const std::string& rules) {
  std::vector<std::string> lines;
  std::istringstream in(rules);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  return lines;
}

TEST(UdevRules, OneRuleADeviceAndOneAVendorWithAnAnyProductRow) {
  const std::vector<std::string> lines = rule_lines(udev_rules(DeviceTable::parse(table_text, "test")));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], R"(SUBSYSTEM=="hidraw", ATTRS{idVendor}=="256c", TAG+="uaccess")");
  EXPECT_EQ(lines[1], R"(SUBSYSTEM=="hidraw", ATTRS{idVendor}=="28bd", ATTRS{idProduct}=="0075", TAG+="uaccess")");
}

TEST(UdevRules, TheShippedTableGivesEveryVendorOfItsRows) {
  const DeviceTable& table = shipped_device_table();
  const std::string rules = udev_rules(table);
  for (const DeviceRow& row : table.rows()) {
    char vendor[32];
    std::snprintf(vendor, sizeof vendor, "ATTRS{idVendor}==\"%04x\"", row.vendor);
    EXPECT_NE(rules.find(vendor), std::string::npos) << row.match_text();
  }
  for (const std::string& line : rule_lines(rules)) EXPECT_TRUE(line.ends_with(", TAG+=\"uaccess\"")) << line;
}

}  // namespace
}  // namespace sks::hid
