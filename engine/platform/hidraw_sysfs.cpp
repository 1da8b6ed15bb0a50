#include "engine/platform/hidraw_sysfs.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace sks::platform {

namespace {

// Sysfs attributes report a size that is not their length: read to the end instead.
std::optional<std::string> read_text(const std::filesystem::path& path, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (why != nullptr) *why = std::strerror(errno);
    return std::nullopt;
  }
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    if (why != nullptr) *why = "read error";
    return std::nullopt;
  }
  return bytes;
}

bool parse_hex(std::string_view text, std::uint32_t& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

std::optional<unsigned> hidraw_number(std::string_view path) {
  constexpr std::string_view prefix = "/dev/hidraw";
  if (path.substr(0, prefix.size()) != prefix || path.size() == prefix.size() || path.size() > prefix.size() + 6)
    return std::nullopt;
  unsigned n = 0;
  const std::string_view digits = path.substr(prefix.size());
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits[0] == '+') return std::nullopt;
  return n;
}

std::filesystem::path hidraw_device_dir(const std::filesystem::path& sysfs_root, unsigned number) {
  return sysfs_root / "class" / "hidraw" / ("hidraw" + std::to_string(number)) / "device";
}

std::vector<std::uint8_t> read_report_descriptor(const std::filesystem::path& sysfs_root, unsigned number) {
  const std::filesystem::path path = hidraw_device_dir(sysfs_root, number) / "report_descriptor";
  std::string why;
  const std::optional<std::string> bytes = read_text(path, &why);
  if (!bytes) throw std::runtime_error(path.string() + ": cannot read the report descriptor: " + why);
  if (bytes->empty()) throw std::runtime_error(path.string() + ": the report descriptor is empty");
  return {bytes->begin(), bytes->end()};
}

std::optional<HidUevent> parse_hid_uevent(std::string_view text) {
  HidUevent event;
  bool have_id = false;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.substr(0, 9) == "HID_NAME=") event.name = std::string(line.substr(9));
    if (line.substr(0, 7) != "HID_ID=") continue;
    // BUS:VENDOR:PRODUCT, each in hex; vendor and product are written 8 digits wide.
    const std::string_view id = line.substr(7);
    const std::size_t a = id.find(':');
    const std::size_t b = a == std::string_view::npos ? a : id.find(':', a + 1);
    if (b == std::string_view::npos) return std::nullopt;
    std::uint32_t bus = 0, vendor = 0, product = 0;
    if (!parse_hex(id.substr(0, a), bus) || !parse_hex(id.substr(a + 1, b - a - 1), vendor) ||
        !parse_hex(id.substr(b + 1), product) || bus > 0xffff || vendor > 0xffff || product > 0xffff)
      return std::nullopt;
    event.bus = static_cast<std::uint16_t>(bus);
    event.vendor = static_cast<std::uint16_t>(vendor);
    event.product = static_cast<std::uint16_t>(product);
    have_id = true;
  }
  if (!have_id) return std::nullopt;
  return event;
}

std::optional<HidUevent> read_hid_uevent(const std::filesystem::path& sysfs_root, unsigned number) {
  const std::optional<std::string> text = read_text(hidraw_device_dir(sysfs_root, number) / "uevent", nullptr);
  if (!text) return std::nullopt;
  return parse_hid_uevent(*text);
}

}  // namespace sks::platform
