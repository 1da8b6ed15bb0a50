#include "engine/hid/field_value.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sks::hid {
namespace {

TEST(HidFieldValue, ReadsLittleEndianBitsAcrossBytes) {
  const std::vector<std::uint8_t> bytes = {0xb4, 0x5a, 0xff, 0x01};
  EXPECT_EQ(read_bits(bytes, 0, 8), 0xb4u);
  EXPECT_EQ(read_bits(bytes, 2, 3), 0x5u) << "bits 2..4 of 0xb4";
  EXPECT_EQ(read_bits(bytes, 4, 12), 0x5abu);
  EXPECT_EQ(read_bits(bytes, 8, 24), 0x01ff5au);
  EXPECT_EQ(read_bits(bytes, 0, 32), 0x01ff5ab4u);
  EXPECT_EQ(read_bits(bytes, 7, 1), 1u);
  EXPECT_EQ(read_bits(bytes, 25, 8), std::nullopt) << "runs past the end";
  EXPECT_EQ(read_bits(bytes, 0, 0), 0u);
}

TEST(HidFieldValue, SignExtendsWhenTheMinimumIsNegativeAndSkipsTheReportId) {
  Field tilt;
  tilt.bit_offset = 0;
  tilt.bit_size = 7;
  tilt.count = 2;
  tilt.logical_min = -64;
  tilt.logical_max = 63;
  const std::vector<std::uint8_t> report = {0x05, 0x7f, 0x01};  // ID 5, then -1 and 2 in seven bits each
  EXPECT_EQ(field_value(tilt, report, true, 0), -1);
  EXPECT_EQ(field_value(tilt, report, true, 1), 2);
  EXPECT_EQ(field_value(tilt, report, true, 2), std::nullopt) << "only two elements";
  tilt.logical_min = 0;
  EXPECT_EQ(field_value(tilt, report, true, 0), 127);
  EXPECT_EQ(field_value(tilt, report, false, 0), 5);
}

TEST(HidFieldValue, WideFieldsReadTheirLow32Bits) {
  Field blob;
  blob.bit_size = 88;
  blob.count = 1;
  const std::vector<std::uint8_t> report(11, 0xff);
  EXPECT_EQ(field_value(blob, report, false), 0xffffffff);
  EXPECT_EQ(field_value(blob, std::vector<std::uint8_t>(3, 0), false), std::nullopt);
}

}  // namespace
}  // namespace sks::hid
