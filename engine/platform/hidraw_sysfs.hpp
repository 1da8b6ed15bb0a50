#pragma once
// What Linux's sysfs tells about a hidraw node that hidapi 0.13 does not: the report descriptor
// (ROOT/class/hidraw/hidrawN/device/report_descriptor, the bytes the kernel parsed) and the bus,
// vendor, product and name from the device's uevent (HID_ID, HID_NAME), the values hid-recorder
// writes on its I: and N: lines. The root is a parameter so that tests lay out a fake sysfs.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sks::platform {

inline const std::filesystem::path default_sysfs_root = "/sys";

// "/dev/hidraw12" -> 12; nullopt for anything else (hidapi's libusb back end, a typo).
std::optional<unsigned> hidraw_number(std::string_view device_path);

// ROOT/class/hidraw/hidrawN/device
std::filesystem::path hidraw_device_dir(const std::filesystem::path& sysfs_root, unsigned number);

// Throws std::runtime_error "PATH: why" when the file is missing, unreadable or empty.
std::vector<std::uint8_t> read_report_descriptor(const std::filesystem::path& sysfs_root, unsigned number);

struct HidUevent {
  std::uint16_t bus = 0;  // the kernel's BUS_* number (3 USB, 5 Bluetooth, 0x18 I2C)
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  std::string name;
};

// HID_ID=0003:0000256C:0000006D and HID_NAME=... from the uevent text; nullopt without a valid HID_ID.
std::optional<HidUevent> parse_hid_uevent(std::string_view text);

// The device's uevent file read and parsed; nullopt when it is missing or has no valid HID_ID.
std::optional<HidUevent> read_hid_uevent(const std::filesystem::path& sysfs_root, unsigned number);

}  // namespace sks::platform
