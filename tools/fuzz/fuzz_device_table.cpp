// Any bytes as a device table: a HidError naming a line, or rows that each have their name,
// source and why, and that find() gives back for their own devices or for a more specific row,
// and layouts with their source, X and Y; never a crash or a hang.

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
      if (row.mode_layout == ModeLayout::vendor && row.vendor_layout >= table.layouts().size()) __builtin_trap();
      if (!row.descriptor.empty() && row.descriptor_length == 0) __builtin_trap();
      // The row itself, or one more specific: an exact product, then one for the descriptor's
      // length, then a longer firmware prefix.
      const DeviceRow* found = table.find(row.vendor, row.product, row.firmware_prefix, row.descriptor_length);
      if (found == nullptr || !found->matches(row.vendor, row.product, row.firmware_prefix, row.descriptor_length)) __builtin_trap();
      if (found->any_product && !row.any_product) __builtin_trap();
      if (found->any_product != row.any_product) continue;
      if (found->descriptor_length == 0 && row.descriptor_length != 0) __builtin_trap();
      if ((found->descriptor_length != 0) == (row.descriptor_length != 0) && found->firmware_prefix.size() < row.firmware_prefix.size())
        __builtin_trap();
    }
    for (const VendorLayout& layout : table.layouts())
      if (layout.name.empty() || layout.source.empty() || !layout.pen.x.present() || !layout.pen.y.present()) __builtin_trap();
  } catch (const HidError&) {
  }
  return 0;
}
