#pragma once
// The udev rules that give the logged-in user (uaccess) the hidraw nodes of the tablets in a
// device table, so that sketchstage reads them without root: what `sketchstage hid udev-rules`
// prints and an install puts in lib/udev/rules.d/70-sketchstage-tablets.rules (before systemd's
// 73-seat-late.rules, which turns the uaccess tag into an ACL).

#include <string>

#include "engine/hid/device_table.hpp"

namespace sks::hid {

// One rule a vendor and product (a vendor's any-product row: one for the vendor), in table order,
// each named once, with the row's name in a comment above it.
std::string udev_rules(const DeviceTable& table);

}  // namespace sks::hid
