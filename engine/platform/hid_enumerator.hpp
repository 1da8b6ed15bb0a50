#pragma once
// The HID devices present, as an interface: hidapi lists them live (hidapi_enumerator.hpp), a
// fake lists what a test says, and the hot-plug bookkeeping (hid_device_watch.hpp) cannot tell
// the two apart.

#include <cstdint>
#include <string>
#include <vector>

namespace sks::platform {

struct HidDeviceInfo {
  std::string path;  // what hid_open_path takes: /dev/hidrawN on Linux
  std::uint16_t vendor = 0;
  std::uint16_t product = 0;
  int interface_number = -1;  // USB interface, -1 when not USB
  std::string manufacturer;
  std::string product_name;
  std::uint16_t usage_page = 0;  // of the first top-level collection
  std::uint16_t usage = 0;

  friend bool operator==(const HidDeviceInfo&, const HidDeviceInfo&) = default;
};

class HidEnumerator {
 public:
  virtual ~HidEnumerator() = default;
  // Every HID interface present, in any order, possibly one entry per top-level collection.
  virtual std::vector<HidDeviceInfo> enumerate() = 0;
};

}  // namespace sks::platform
