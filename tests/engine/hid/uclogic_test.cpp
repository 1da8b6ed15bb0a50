#include "engine/hid/uclogic.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/hid/descriptor.hpp"
#include "engine/hid/pen_decoder.hpp"

namespace sks::hid {
namespace {

using Bytes = std::vector<std::uint8_t>;

// String descriptor 200 as the HS610 states its parameters: X 50800, Y 31750, pressure 8191, 5080 lpi.
const Bytes hs610_string = {0x13, 0x03, 0x70, 0xc6, 0x00, 0x06, 0x7c, 0x00, 0xff, 0x1f, 0xd8, 0x13, 0x03, 0x0d};

TEST(HidUclogic, ReadsTheParametersFromStringDescriptor200) {
  const std::optional<UclogicV2Params> p = parse_uclogic_v2_string(hs610_string);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->x_max, 50800u);
  EXPECT_EQ(p->y_max, 31750u);
  EXPECT_EQ(p->pressure_max, 8191);
  EXPECT_EQ(p->resolution_lpi, 5080);
  EXPECT_FALSE(parse_uclogic_v2_string(Bytes(hs610_string.begin(), hs610_string.begin() + 10)));
  Bytes not_a_string = hs610_string;
  not_a_string[1] = 0x02;
  EXPECT_FALSE(parse_uclogic_v2_string(not_a_string));
}

TEST(HidUclogic, TheSynthesisedDescriptorIsRecognisedAndDecodes) {
  const ReportLayout layout = parse_descriptor(uclogic_v2_descriptor(*parse_uclogic_v2_string(hs610_string)));
  EXPECT_TRUE(layout.warnings.empty());
  PenDecoder d(layout);
  ASSERT_TRUE(d.uclogic_v2());
  const Report* r = layout.find(ReportKind::input, 8);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->fields[2].physical_max, 10000) << "X: 10 inches in thousandths";
  EXPECT_EQ(r->fields[3].physical_max, 6250) << "Y: 6.25 inches";
  // X 0x012345, Y 0x006789, pressure 0x0fff, tip; tilt +10 and -(-20).
  PenSample s;
  ASSERT_EQ(d.decode(Bytes{0x08, 0x81, 0x45, 0x23, 0x89, 0x67, 0xff, 0x0f, 0x01, 0x00, 0x0a, 0xec}, 0, s), ReportStatus::pen);
  EXPECT_EQ(s.x_raw, 0x012345);
  EXPECT_EQ(s.y_raw, 0x006789);
  EXPECT_EQ(s.pressure_raw, 0x0fff);
  EXPECT_TRUE(s.tip);
  EXPECT_TRUE(s.in_range) << "forced: the protocol has no in-range bit";
  EXPECT_EQ(s.tilt_x, 10.0);
  EXPECT_EQ(s.tilt_y, 20.0);
  EXPECT_EQ(d.decode(Bytes{0x08, 0xe0, 0x01, 0x01, 0, 0, 0, 0, 0, 0, 0, 0}, 0, s), ReportStatus::not_pen) << "pad buttons";
  EXPECT_EQ(d.decode(Bytes{0x08, 0x80, 0x01}, 0, s), ReportStatus::too_short);
}

TEST(HidUclogic, RewriteMovesTheHighBytesBack) {
  std::array<std::uint8_t, uclogic_v2_report_bytes> out{};
  ASSERT_TRUE(rewrite_uclogic_v2_report(Bytes{8, 0x80, 1, 2, 3, 4, 5, 6, 7, 9, 10, 0x80}, out));
  EXPECT_EQ(Bytes(out.begin(), out.end()), (Bytes{8, 0xc0, 1, 2, 7, 3, 4, 9, 5, 6, 10, 0x80}));
  EXPECT_FALSE(rewrite_uclogic_v2_report(Bytes{7, 0x80, 1, 2, 3, 4, 5, 6, 7, 9, 10, 11}, out));
}

// The Kamvas Pro 16 reports quoted in huion-linux-drivers issue 33, with the values that driver
// printed for them: X, Y and pressure match exactly; tilt is a signed byte and Y is negated.
TEST(HidUclogic, KamvasPro16VectorDecodesToItsStatedValues) {
  const auto path = std::filesystem::path(SKETCHSTAGE_SHARED_DATA_DIR) / "hid" / "vectors" / "huion-linux-drivers_issue33_kamvas_pro16_v2.json";
  if (!std::filesystem::is_regular_file(path)) GTEST_SKIP() << "no Kamvas Pro 16 vector at " << path.string();
  std::ifstream in(path);
  const nlohmann::json vector = nlohmann::json::parse(in);
  PenDecoder d(parse_descriptor(uclogic_v2_descriptor(*parse_uclogic_v2_string(hs610_string))));
  std::size_t checked = 0;
  for (const auto& event : vector.at("events")) {
    Bytes bytes;
    std::istringstream hex(event.at("bytes").get<std::string>());
    for (unsigned b = 0; hex >> std::hex >> b;) bytes.push_back(static_cast<std::uint8_t>(b));
    PenSample s;
    ASSERT_EQ(d.decode(bytes, 0, s), ReportStatus::pen);
    EXPECT_EQ(s.x_raw, event.at("stated").at("x_raw").get<std::int64_t>());
    EXPECT_EQ(s.y_raw, event.at("stated").at("y_raw").get<std::int64_t>());
    EXPECT_EQ(s.pressure_raw, event.at("stated").at("pressure_raw").get<std::int64_t>());
    EXPECT_EQ(s.tilt_x, static_cast<double>(static_cast<std::int8_t>(bytes[10])));
    EXPECT_EQ(s.tilt_y, -static_cast<double>(static_cast<std::int8_t>(bytes[11])));
    ++checked;
  }
  EXPECT_EQ(checked, 13u);
}

}  // namespace
}  // namespace sks::hid
