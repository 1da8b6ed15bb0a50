#include "engine/platform/usb_strings.hpp"

#include <fcntl.h>
#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "engine/platform/wide_text.hpp"

namespace sks::platform {

namespace {

constexpr std::uint8_t usb_dir_in = 0x80;
constexpr std::uint8_t get_descriptor = 6;
constexpr std::uint16_t string_type = 3;
constexpr std::uint16_t us_english = 0x0409;
constexpr unsigned timeout_ms = 500;

std::optional<unsigned> read_number(const std::filesystem::path& path) {
  std::ifstream in(path);
  unsigned n = 0;
  if (!(in >> n) || n == 0 || n > 999) return std::nullopt;
  return n;
}

}  // namespace

std::optional<std::filesystem::path> usb_device_node(const std::filesystem::path& sysfs_root, unsigned hidraw,
                                                     const std::filesystem::path& dev_root) {
  std::error_code ec;
  const std::filesystem::path start =
      std::filesystem::canonical(sysfs_root / "class" / "hidraw" / ("hidraw" + std::to_string(hidraw)) / "device", ec);
  if (ec) return std::nullopt;
  // hidrawN/device is the HID device; above it its USB interface, then the USB device.
  for (std::filesystem::path dir = start; dir.has_relative_path() && dir != dir.root_path(); dir = dir.parent_path()) {
    const std::optional<unsigned> bus = read_number(dir / "busnum");
    const std::optional<unsigned> device = read_number(dir / "devnum");
    if (!bus || !device) continue;
    char name[16];
    std::snprintf(name, sizeof name, "%03u/%03u", *bus, *device);
    return dev_root / "bus" / "usb" / name;
  }
  return std::nullopt;
}

StringDescriptorReader usbfs_string_reader(const std::filesystem::path& node) {
  return [node](std::uint8_t index) {
    StringDescriptorRead read;
    const int fd = ::open(node.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
      read.error = node.string() + ": " + std::strerror(errno);
      return read;
    }
    std::uint8_t buffer[255] = {};
    usbdevfs_ctrltransfer transfer{};
    transfer.bRequestType = usb_dir_in;  // standard request to the device
    transfer.bRequest = get_descriptor;
    transfer.wValue = static_cast<std::uint16_t>((string_type << 8) | index);
    transfer.wIndex = us_english;
    transfer.wLength = sizeof buffer;
    transfer.timeout = timeout_ms;
    transfer.data = buffer;
    const int got = ::ioctl(fd, USBDEVFS_CONTROL, &transfer);
    if (got < 0) read.error = node.string() + ": string descriptor " + std::to_string(index) + ": " + std::strerror(errno);
    else read.bytes.assign(buffer, buffer + got);
    ::close(fd);
    return read;
  };
}

std::optional<std::string> string_descriptor_text(std::span<const std::uint8_t> d) {
  if (d.size() < 2 || d[1] != string_type || d[0] < 2 || d[0] > d.size() || d[0] % 2 != 0) return std::nullopt;
  std::string out;
  for (std::size_t i = 2; i + 1 < d[0]; i += 2) {
    std::uint32_t c = d[i] | (std::uint32_t{d[i + 1]} << 8);
    if (c >= 0xd800 && c < 0xdc00 && i + 3 < d[0]) {
      const std::uint32_t low = d[i + 2] | (std::uint32_t{d[i + 3]} << 8);
      if (low >= 0xdc00 && low < 0xe000) {
        c = 0x10000 + ((c - 0xd800) << 10) + (low - 0xdc00);
        i += 2;
      }
    }
    append_utf8(out, c >= 0xd800 && c < 0xe000 ? 0xfffd : c);
  }
  return out;
}

}  // namespace sks::platform
