#pragma once
// The one exception for malformed HID data (recordings, descriptors, device reports): what() starts
// with the place, "FILE:LINE:" for a recording or "descriptor byte N:" for a descriptor.

#include <stdexcept>

namespace sks::hid {

class HidError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sks::hid
