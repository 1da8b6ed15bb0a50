#include "engine/hid/uclogic.hpp"

namespace sks::hid {

std::optional<UclogicV2Params> parse_uclogic_v2_string(std::span<const std::uint8_t> d) {
  if (d.size() < 12 || d[0] < 12 || d[1] != 0x03) return std::nullopt;
  UclogicV2Params p;
  p.x_max = static_cast<std::uint32_t>(d[2] | d[3] << 8 | d[4] << 16);
  p.y_max = static_cast<std::uint32_t>(d[5] | d[6] << 8 | d[7] << 16);
  p.pressure_max = static_cast<std::uint16_t>(d[8] | d[9] << 8);
  p.resolution_lpi = static_cast<std::uint16_t>(d[10] | d[11] << 8);
  if (p.x_max == 0 || p.y_max == 0 || p.pressure_max == 0 || p.resolution_lpi == 0) return std::nullopt;
  return p;
}

namespace {

void append_u32(std::vector<std::uint8_t>& out, std::uint8_t prefix, std::uint32_t value) {
  out.push_back(prefix);
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

}  // namespace

std::vector<std::uint8_t> uclogic_v2_descriptor(const UclogicV2Params& p) {
  std::vector<std::uint8_t> d = {
      0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01,  // Digitizer, Pen application
      0x85, 0x08, 0x09, 0x20, 0xa1, 0x00,  // report 8, Stylus
      0x14, 0x25, 0x01, 0x75, 0x01,        // 1-bit switches
      0x09, 0x42, 0x09, 0x44, 0x09, 0x5a, 0x95, 0x03, 0x81, 0x02,  // tip, barrel, second barrel
      0x95, 0x03, 0x81, 0x03,                                      // padding
      0x09, 0x32, 0x95, 0x01, 0x81, 0x02,                          // in range
      0x95, 0x01, 0x81, 0x03,                                      // padding
      0x05, 0x01, 0x65, 0x13, 0x55, 0x0d, 0x75, 0x18, 0x34,        // X, Y: 24 bits, 1/1000 inch
  };
  // Physical extent in thousandths of an inch: logical maximum over resolution.
  const auto thousandths = [&](std::uint32_t logical) { return static_cast<std::uint32_t>(logical * 1000ull / p.resolution_lpi); };
  d.insert(d.end(), {0x09, 0x30});
  append_u32(d, 0x27, p.x_max);
  append_u32(d, 0x47, thousandths(p.x_max));
  d.insert(d.end(), {0x81, 0x02, 0x09, 0x31});
  append_u32(d, 0x27, p.y_max);
  append_u32(d, 0x47, thousandths(p.y_max));
  d.insert(d.end(), {0x81, 0x02,
                     0x05, 0x0d, 0x65, 0x00, 0x55, 0x00, 0x34, 0x44, 0x75, 0x10, 0x09, 0x30});  // pressure, no unit
  append_u32(d, 0x27, p.pressure_max);
  d.insert(d.end(), {0x81, 0x02,
                     0x65, 0x14, 0x15, 0xc4, 0x25, 0x3c, 0x35, 0xc4, 0x45, 0x3c,  // tilt: degrees, -60..60
                     0x75, 0x08, 0x95, 0x02, 0x09, 0x3d, 0x09, 0x3e, 0x81, 0x02,
                     0xc0, 0xc0});
  return d;
}

bool is_uclogic_v2_layout(const PenLayout& pens) {
  const PenReport* r = pens.find(8);
  return r != nullptr && pens.uses_report_ids && r->byte_length == uclogic_v2_report_bytes && r->x.bit_offset == 16 &&
         r->x.bit_size == 24 && r->y.bit_offset == 40 && r->y.bit_size == 24 && r->pressure.bit_offset == 64 &&
         r->pressure.bit_size == 16 && r->tilt_x.bit_offset == 80 && r->tilt_y.bit_offset == 88;
}

bool rewrite_uclogic_v2_report(std::span<const std::uint8_t> raw, std::span<std::uint8_t, uclogic_v2_report_bytes> out) {
  if (raw.size() < uclogic_v2_report_bytes || raw[0] != 0x08 || raw[1] >= 0xe0) return false;
  out[0] = raw[0];
  out[1] = static_cast<std::uint8_t>(raw[1] | 0x40);
  out[2] = raw[2];
  out[3] = raw[3];
  out[4] = raw[8];
  out[5] = raw[4];
  out[6] = raw[5];
  out[7] = raw[9];
  out[8] = raw[6];
  out[9] = raw[7];
  out[10] = raw[10];
  out[11] = static_cast<std::uint8_t>(-static_cast<std::int8_t>(raw[11]));
  return true;
}

}  // namespace sks::hid
