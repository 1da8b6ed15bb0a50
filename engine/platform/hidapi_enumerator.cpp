#include "engine/platform/hidapi_enumerator.hpp"

#include <hidapi/hidapi.h>

#include <stdexcept>

#include "engine/platform/wide_text.hpp"

namespace sks::platform {

HidapiEnumerator::HidapiEnumerator() {
  if (hid_init() != 0) throw std::runtime_error("hidapi: cannot start: " + utf8_from_wide(hid_error(nullptr)));
}

std::vector<HidDeviceInfo> HidapiEnumerator::enumerate() {
  std::vector<HidDeviceInfo> devices;
  hid_device_info* list = hid_enumerate(0, 0);
  for (const hid_device_info* d = list; d != nullptr; d = d->next) {
    HidDeviceInfo info;
    info.path = d->path != nullptr ? d->path : "";
    info.vendor = d->vendor_id;
    info.product = d->product_id;
    info.interface_number = d->interface_number;
    info.manufacturer = utf8_from_wide(d->manufacturer_string);
    info.product_name = utf8_from_wide(d->product_string);
    info.usage_page = d->usage_page;
    info.usage = d->usage;
    devices.push_back(std::move(info));
  }
  hid_free_enumeration(list);
  return devices;
}

}  // namespace sks::platform
