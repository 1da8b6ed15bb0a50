// Any bytes as a device table: a HidError naming a line, or rows that each have their name,
// source and why, and that find() gives back for their own devices or for a more specific row,
// never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "engine/hid/device_table.hpp"
#include "engine/hid/hid_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sks::hid;
  try {
    const DeviceTable table = DeviceTable::parse(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    for (const DeviceRow& row : table.rows()) {
      if (row.name.empty() || row.source.empty() || row.why.empty()) __builtin_trap();
      if ((row.mode_switch == ModeSwitch::none) != row.mode_bytes.empty()) __builtin_trap();
      const DeviceRow* found = table.find(row.vendor, row.product, row.firmware_prefix);
      if (found == nullptr || !found->matches(row.vendor, row.product, row.firmware_prefix)) __builtin_trap();
      if (found->any_product && !row.any_product) __builtin_trap();
      if (found->any_product == row.any_product && found->firmware_prefix.size() < row.firmware_prefix.size()) __builtin_trap();
    }
  } catch (const HidError&) {
  }
  return 0;
}
