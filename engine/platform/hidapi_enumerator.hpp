#pragma once
// HID devices as hidapi's hidraw back end lists them (libhidapi-hidraw, through udev). Listing
// needs no permission on the device nodes; opening one does (hid_reader.hpp).

#include "engine/platform/hid_enumerator.hpp"

namespace sks::platform {

class HidapiEnumerator : public HidEnumerator {
 public:
  // Throws std::runtime_error when hidapi cannot start.
  HidapiEnumerator();
  // An empty list when there are none (or udev is unavailable, as in a container).
  std::vector<HidDeviceInfo> enumerate() override;
};

}  // namespace sks::platform
