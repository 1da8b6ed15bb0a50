#include "engine/platform/hidraw_sysfs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::platform {
namespace {

// ROOT/class/hidraw/hidrawN/device/FILE, as sysfs lays it out (there `device` is a link).
void write_sysfs_file(const std::filesystem::path& root, unsigned n, const std::string& name, const std::string& bytes) {
  const std::filesystem::path dir = hidraw_device_dir(root, n);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

TEST(HidrawSysfs, TheNodeNumberComesFromTheHidapiPath) {
  EXPECT_EQ(hidraw_number("/dev/hidraw0"), 0u);
  EXPECT_EQ(hidraw_number("/dev/hidraw12"), 12u);
  EXPECT_FALSE(hidraw_number("/dev/hidraw"));
  EXPECT_FALSE(hidraw_number("/dev/hidraw1a"));
  EXPECT_FALSE(hidraw_number("/dev/hidraw-1"));
  EXPECT_FALSE(hidraw_number("/dev/hidraw+1"));
  EXPECT_FALSE(hidraw_number("/dev/hidraw99999999999"));
  EXPECT_FALSE(hidraw_number("1-2:1.0"));  // hidapi's libusb back end names devices like this
  EXPECT_FALSE(hidraw_number("/dev/usb/hiddev0"));
  EXPECT_EQ(hidraw_device_dir("/sys", 3), std::filesystem::path("/sys/class/hidraw/hidraw3/device"));
}

TEST(HidrawSysfs, TheDescriptorIsReadWhole) {
  test::TempDir root;
  const std::string bytes("\x05\x0d\x09\x02\xa1\x01\x00\xc0", 8);  // a zero byte inside too
  write_sysfs_file(root.path(), 4, "report_descriptor", bytes);
  const std::vector<std::uint8_t> got = read_report_descriptor(root.path(), 4);
  EXPECT_EQ(got, (std::vector<std::uint8_t>{0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x00, 0xc0}));
}

TEST(HidrawSysfs, AMissingOrEmptyDescriptorNamesTheFile) {
  test::TempDir root;
  try {
    read_report_descriptor(root.path(), 7);
    FAIL() << "no file, no descriptor";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hidraw7/device/report_descriptor: cannot read the report descriptor: No such file"),
              std::string::npos)
        << e.what();
  }
  write_sysfs_file(root.path(), 7, "report_descriptor", "");
  EXPECT_THROW(read_report_descriptor(root.path(), 7), std::runtime_error);
}

TEST(HidrawSysfs, TheUeventGivesBusIdsAndName) {
  const auto e = parse_hid_uevent("DRIVER=hid-generic\nHID_ID=0003:0000256C:0000006D\nHID_NAME=HUION Huion Tablet_H640P\n"
                                  "HID_PHYS=usb-0000:00:14.0-1/input0\nMODALIAS=hid:b0003g0001v0000256Cp0000006D\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->bus, 3);
  EXPECT_EQ(e->vendor, 0x256c);
  EXPECT_EQ(e->product, 0x006d);
  EXPECT_EQ(e->name, "HUION Huion Tablet_H640P");
  EXPECT_FALSE(parse_hid_uevent("HID_NAME=x\n"));
  EXPECT_FALSE(parse_hid_uevent("HID_ID=0003:256C\n"));
  EXPECT_FALSE(parse_hid_uevent("HID_ID=0003:0001256C:0000006D\n")) << "over 16 bits";
  EXPECT_FALSE(parse_hid_uevent("HID_ID=0003::0000006D\n"));

  test::TempDir root;
  write_sysfs_file(root.path(), 2, "uevent", "HID_ID=0018:0000056A:00005087\nHID_NAME=Wacom HID 5087\n");
  const auto read = read_hid_uevent(root.path(), 2);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->bus, 0x18);
  EXPECT_EQ(read->product, 0x5087);
  EXPECT_FALSE(read_hid_uevent(root.path(), 5));
}

}  // namespace
}  // namespace sks::platform
