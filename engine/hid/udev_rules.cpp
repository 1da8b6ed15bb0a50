#include "engine/hid/udev_rules.hpp"

#include <cstdio>
#include <set>
#include <utility>

namespace sks::hid {

namespace {

std::string hex4(std::uint16_t value) {
  char text[8];
  std::snprintf(text, sizeof text, "%04x", value);
  return text;
}

}  // namespace

std::string udev_rules(const DeviceTable& table) {
  std::string text =
      "# Pen tablets for sketchstage: the logged-in user may read their hidraw nodes (uaccess).\n"
      "# Written by `sketchstage hid udev-rules` from its device table; to apply it by hand:\n"
      "#   sudo cp 70-sketchstage-tablets.rules /etc/udev/rules.d/ && sudo udevadm control --reload && sudo udevadm trigger\n";
  std::set<std::uint16_t> whole_vendors;
  for (const DeviceRow& row : table.rows())
    if (row.any_product) whole_vendors.insert(row.vendor);
  std::set<std::pair<std::uint16_t, int>> named;  // (vendor, product or -1 for any)
  for (const DeviceRow& row : table.rows()) {
    const bool whole = whole_vendors.contains(row.vendor);
    if (!named.insert({row.vendor, whole ? -1 : int{row.product}}).second) continue;
    text += "# " + row.name + (whole ? ", and every other product of vendor " + hex4(row.vendor) : std::string()) + "\n";
    text += "SUBSYSTEM==\"hidraw\", ATTRS{idVendor}==\"" + hex4(row.vendor) + "\"";
    if (!whole) text += ", ATTRS{idProduct}==\"" + hex4(row.product) + "\"";
    text += ", TAG+=\"uaccess\"\n";
  }
  return text;
}

}  // namespace sks::hid
