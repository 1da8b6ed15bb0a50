#pragma once
// USB string descriptors of a hidraw device's USB device, which hidapi's hidraw back end cannot
// read (hid_get_indexed_string is unsupported there) and some tablets need: a Huion names its
// firmware in string 201 and switches to its full-resolution mode when string 200 is read. They
// are read through usbfs (/dev/bus/usb/BBB/DDD) with a GET_DESCRIPTOR control transfer to the
// device, which needs no interface claimed, so the kernel's driver and hidraw keep the device.
// The sysfs and devfs roots are parameters, so that tests lay out fakes.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sks::platform {

// A string descriptor as the device sends it (bLength, 3, then UTF-16LE), or why not.
struct StringDescriptorRead {
  std::vector<std::uint8_t> bytes;
  std::string error;  // empty when `bytes` came
};
using StringDescriptorReader = std::function<StringDescriptorRead(std::uint8_t index)>;

// The usbfs node of the USB device a hidraw node belongs to (the nearest sysfs ancestor with
// busnum and devnum), or nullopt when it is not on USB (Bluetooth, I2C) or sysfs says nothing.
std::optional<std::filesystem::path> usb_device_node(const std::filesystem::path& sysfs_root, unsigned hidraw,
                                                     const std::filesystem::path& dev_root = "/dev");

// Reads through usbfs at `node`, opening it anew for each read (US English, language 0x0409).
StringDescriptorReader usbfs_string_reader(const std::filesystem::path& node);

// A string descriptor's text, UTF-16LE to UTF-8; nullopt when it is no string descriptor (too
// short, a length past the bytes, not type 3, an odd length).
std::optional<std::string> string_descriptor_text(std::span<const std::uint8_t> descriptor);

}  // namespace sks::platform
