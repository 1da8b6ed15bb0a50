#include "engine/platform/usb_strings.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::platform {
namespace {

// A hidraw node under a USB interface under a USB device, linked as sysfs links them.
void lay_out_usb_tablet(const std::filesystem::path& root) {
  const std::filesystem::path usb_device = root / "devices/pci0000:00/0000:00:14.0/usb1/1-2";
  const std::filesystem::path hid = usb_device / "1-2:1.0/0003:256C:006D.0001";
  std::filesystem::create_directories(hid);
  std::ofstream(usb_device / "busnum") << "1\n";
  std::ofstream(usb_device / "devnum") << "4\n";
  std::filesystem::create_directories(root / "class/hidraw/hidraw4");
  std::filesystem::create_directory_symlink(hid, root / "class/hidraw/hidraw4/device");
}

TEST(UsbStrings, TheUsbfsNodeIsTheNearestAncestorWithABusAndDeviceNumber) {
  test::TempDir root;
  lay_out_usb_tablet(root.path());
  EXPECT_EQ(usb_device_node(root.path(), 4, "/dev"), std::filesystem::path("/dev/bus/usb/001/004"));
  EXPECT_FALSE(usb_device_node(root.path(), 5, "/dev")) << "no such hidraw node";
}

TEST(UsbStrings, ABluetoothTabletHasNone) {
  test::TempDir root;
  const std::filesystem::path hid = root.path() / "devices/virtual/misc/uhid/0005:256C:006D.0002";
  std::filesystem::create_directories(hid);
  std::filesystem::create_directories(root.path() / "class/hidraw/hidraw2");
  std::filesystem::create_directory_symlink(hid, root.path() / "class/hidraw/hidraw2/device");
  EXPECT_FALSE(usb_device_node(root.path(), 2, "/dev"));
}

TEST(UsbStrings, AReadThatCannotOpenTheNodeSaysWhy) {
  const StringDescriptorRead read = usbfs_string_reader("/nonexistent/bus/usb/001/004")(201);
  EXPECT_TRUE(read.bytes.empty());
  EXPECT_EQ(read.error, "/nonexistent/bus/usb/001/004: No such file or directory");
}

TEST(UsbStrings, TheTextIsUtf16LittleEndian) {
  const std::vector<std::uint8_t> huion = {0x10, 0x03, 'H', 0, 'U', 0, 'I', 0, 'O', 0, 'N', 0, '_', 0, 'T', 0};
  EXPECT_EQ(string_descriptor_text(huion), "HUION_T");
  // U+00E9 (two bytes of UTF-8) and U+1F58A (a surrogate pair, four).
  const std::vector<std::uint8_t> wide = {0x08, 0x03, 0xe9, 0x00, 0x3d, 0xd8, 0x8a, 0xdd};
  EXPECT_EQ(string_descriptor_text(wide), "\xc3\xa9\xf0\x9f\x96\x8a");
  EXPECT_EQ(string_descriptor_text(std::vector<std::uint8_t>{0x04, 0x03, 0x00, 0xd8}), "\xef\xbf\xbd") << "a lone surrogate";
  EXPECT_EQ(string_descriptor_text(std::vector<std::uint8_t>{0x02, 0x03}), "");
  EXPECT_FALSE(string_descriptor_text(std::vector<std::uint8_t>{0x04, 0x02, 'a', 0})) << "not a string descriptor";
  EXPECT_FALSE(string_descriptor_text(std::vector<std::uint8_t>{0x08, 0x03, 'a', 0})) << "a length past the bytes";
  EXPECT_FALSE(string_descriptor_text(std::vector<std::uint8_t>{0x03, 0x03, 'a'})) << "an odd length";
  EXPECT_FALSE(string_descriptor_text(std::vector<std::uint8_t>{0x03}));
}

}  // namespace
}  // namespace sks::platform
