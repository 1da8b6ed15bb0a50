#include "engine/hid/descriptor.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "engine/hid/hid_error.hpp"
#include "engine/hid/recording.hpp"
#include "tests/support/hid_corpus.hpp"

namespace sks::hid {
namespace {

using Bytes = std::vector<std::uint8_t>;

ReportLayout parse(const Bytes& bytes) { return parse_descriptor(bytes); }

std::string error_of(const Bytes& bytes) {
  try {
    parse(bytes);
  } catch (const HidError& e) {
    return e.what();
  }
  return "no error";
}

// A copy: the layouts in these tests are temporaries.
Field only_field(const ReportLayout& layout, ReportKind kind = ReportKind::input, std::uint8_t id = 0) {
  const Report* r = layout.find(kind, id);
  if (r == nullptr || r->fields.empty()) throw std::logic_error("no such field");
  return r->fields.front();
}

// A mouse: report ID 2, three buttons from a usage range, five bits of padding, relative X/Y.
const Bytes mouse = {0x05, 0x01, 0x09, 0x02, 0xa1, 0x01, 0x85, 0x02, 0x09, 0x01, 0xa1, 0x00, 0x05, 0x09, 0x19, 0x01,
                     0x29, 0x03, 0x15, 0x00, 0x25, 0x01, 0x95, 0x03, 0x75, 0x01, 0x81, 0x02, 0x95, 0x01, 0x75, 0x05,
                     0x81, 0x03, 0x05, 0x01, 0x09, 0x30, 0x09, 0x31, 0x15, 0x81, 0x25, 0x7f, 0x75, 0x08, 0x95, 0x02,
                     0x81, 0x06, 0xc0, 0xc0};

TEST(HidDescriptor, AMouseWithReportIdButtonsPaddingAndRelativeAxes) {
  const ReportLayout layout = parse(mouse);
  EXPECT_TRUE(layout.uses_report_ids);
  EXPECT_TRUE(layout.warnings.empty());
  const Report* r = layout.find(ReportKind::input, 2);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->bit_length, 24u);
  EXPECT_EQ(r->byte_length(true), 4u);
  ASSERT_EQ(r->fields.size(), 2u) << "the padding is not kept";
  const Field& buttons = r->fields[0];
  EXPECT_EQ(buttons.bit_offset, 0u);
  EXPECT_EQ(buttons.bit_size, 1u);
  EXPECT_EQ(buttons.count, 3u);
  EXPECT_TRUE(buttons.is_variable());
  EXPECT_EQ(buttons.usages, (std::vector<std::uint32_t>{0x090001, 0x090002, 0x090003}));
  const Field& axes = r->fields[1];
  EXPECT_EQ(axes.bit_offset, 8u) << "three buttons and five bits of padding before";
  EXPECT_TRUE(axes.is_relative());
  EXPECT_EQ(axes.logical_min, -127);
  EXPECT_EQ(axes.logical_max, 127);
  EXPECT_EQ(axes.usage(0), 0x010030u);
  EXPECT_EQ(axes.usage(1), 0x010031u);
  ASSERT_EQ(layout.collections.size(), 2u);
  EXPECT_EQ(layout.collections[1].type, collection_type::physical);
  EXPECT_EQ(layout.collections[1].parent, 0);
  EXPECT_EQ(axes.collection, 1);
  EXPECT_EQ(layout.application_of(axes.collection), 0x010002u);
}

TEST(HidDescriptor, LogicalMaximumIsUnsignedWhenTheMinimumIsNotNegative) {
  EXPECT_EQ(only_field(parse({0x09, 0x30, 0x15, 0x00, 0x25, 0xff, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02})).logical_max, 255);
  EXPECT_EQ(only_field(parse({0x09, 0x30, 0x15, 0x00, 0x26, 0xff, 0xff, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02})).logical_max, 65535);
  EXPECT_EQ(only_field(parse({0x09, 0x30, 0x15, 0x00, 0x27, 0xff, 0xff, 0xff, 0xff, 0x75, 0x20, 0x95, 0x01, 0x81, 0x02})).logical_max,
            4294967295);
  const Field s = only_field(parse({0x09, 0x30, 0x16, 0x00, 0x80, 0x26, 0xff, 0x7f, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(s.logical_min, -32768);
  EXPECT_EQ(s.logical_max, 32767);
  EXPECT_TRUE(s.is_signed());
  // With a negative minimum the maximum is signed too: 0xff is then -1.
  EXPECT_EQ(only_field(parse({0x09, 0x30, 0x15, 0x81, 0x25, 0xff, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02})).logical_max, -1);
  const ReportLayout inverted = parse({0x09, 0x30, 0x15, 0x10, 0x25, 0x05, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02});
  EXPECT_FALSE(only_field(inverted).range_valid());
  EXPECT_EQ(inverted.warnings.size(), 1u) << "the kernel refuses only the field, so the descriptor still parses";
}

TEST(HidDescriptor, PhysicalRangeFollowsTheSameRuleAndDefaultsToTheLogical) {
  const Field p = only_field(parse({0x09, 0x30, 0x15, 0x00, 0x26, 0x00, 0x7d, 0x35, 0x00, 0x46, 0x40, 0x9f, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(p.physical_max, 0x9f40) << "unsigned, since the physical minimum is 0";
  const Field none = only_field(parse({0x09, 0x30, 0x15, 0x00, 0x25, 0x64, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(none.physical_min, 0);
  EXPECT_EQ(none.physical_max, 100);
}

TEST(HidDescriptor, UnitExponentInBothEncodings) {
  const auto exponent = [](std::uint8_t value) {
    return only_field(parse({0x09, 0x30, 0x55, value, 0x65, 0x13, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02})).unit_exponent;
  };
  EXPECT_EQ(exponent(0x0d), -3) << "the spec's signed nibble";
  EXPECT_EQ(exponent(0x07), 7);
  EXPECT_EQ(exponent(0x08), -8);
  EXPECT_EQ(exponent(0xfd), -3) << "a whole signed byte, as many descriptors write it";
  EXPECT_EQ(exponent(0xfe), -2);
  const Field f = only_field(parse({0x09, 0x30, 0x66, 0x11, 0xe1, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(f.unit, 0xe111u);
}

TEST(HidDescriptor, PushAndPopRestoreTheGlobalState) {
  const ReportLayout layout = parse({0x05, 0x01, 0x75, 0x10, 0x95, 0x01, 0xa4, 0x55, 0x0d, 0x65, 0x13, 0x26, 0xff, 0x0f, 0x09,
                                     0x30, 0x81, 0x02, 0xb4, 0x09, 0x31, 0x75, 0x08, 0x81, 0x02});
  const Report* r = layout.find(ReportKind::input, 0);
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->fields.size(), 2u);
  EXPECT_EQ(r->fields[0].unit_exponent, -3);
  EXPECT_EQ(r->fields[0].logical_max, 4095);
  EXPECT_EQ(r->fields[1].unit_exponent, 0);
  EXPECT_EQ(r->fields[1].unit, 0u);
  EXPECT_EQ(r->fields[1].logical_max, 0);
  EXPECT_EQ(r->fields[1].bit_offset, 16u);
  EXPECT_EQ(r->fields[1].usage(0), 0x010031u);
  EXPECT_EQ(error_of({0xb4}), "descriptor byte 0: Pop without a Push");
  EXPECT_NO_THROW(parse({0xa4, 0xa4})) << "a Push without a Pop is common and harmless";
}

TEST(HidDescriptor, ExtendedUsagesKeepTheirOwnPage) {
  const Field f = only_field(parse({0x05, 0x0d, 0x0b, 0x30, 0x00, 0x01, 0x00, 0x09, 0x30, 0x75, 0x08, 0x95, 0x02, 0x81, 0x02}));
  EXPECT_EQ(f.usages, (std::vector<std::uint32_t>{0x010030, 0x0d0030}));
  const Field wacom = only_field(parse({0x06, 0x0d, 0xff, 0x0a, 0x30, 0x01, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(wacom.usage(0), 0xff0d0130u) << "a 16-bit usage on a vendor page";
}

TEST(HidDescriptor, AUsagePageAfterTheUsagesRepagesThemFromTheEnd) {
  // HID 1.11 §6.2.2.8: the page current at the main item applies to usages given without one.
  const Field late = only_field(parse({0x05, 0x0d, 0x09, 0x30, 0x09, 0x31, 0x05, 0x01, 0x75, 0x10, 0x95, 0x02, 0x81, 0x02}));
  EXPECT_EQ(late.usages, (std::vector<std::uint32_t>{0x010030, 0x010031}));
  // Re-paging stops at the first usage (from the end) that is already on that page.
  const Field mixed = only_field(parse({0x05, 0x0d, 0x09, 0x30, 0x05, 0x01, 0x09, 0x31, 0x05, 0x0d, 0x09, 0x32, 0x75, 0x08,
                                         0x95, 0x03, 0x81, 0x02}));
  EXPECT_EQ(mixed.usages, (std::vector<std::uint32_t>{0x0d0030, 0x010031, 0x0d0032}));
}

TEST(HidDescriptor, AReportCountLongerThanTheUsagesRepeatsTheLast) {
  // Huion's pen buttons: six bits, five usages; the sixth bit is a phantom second Eraser.
  const Field f = only_field(parse({0x05, 0x0d, 0x09, 0x42, 0x09, 0x44, 0x09, 0x45, 0x09, 0x3c, 0x09, 0x43, 0x15, 0x00, 0x25,
                                     0x01, 0x75, 0x01, 0x95, 0x06, 0x81, 0x02}));
  EXPECT_EQ(f.count, 6u);
  EXPECT_EQ(f.usage(4), 0x0d0043u);
  EXPECT_EQ(f.usage(5), 0x0d0043u);
}

TEST(HidDescriptor, ArraysKeepTheirUsageList) {
  // A keyboard's six key slots selecting usages 0..101.
  const Field keys = only_field(parse({0x05, 0x07, 0x19, 0x00, 0x29, 0x65, 0x15, 0x00, 0x25, 0x65, 0x75, 0x08, 0x95, 0x06, 0x81, 0x00}));
  EXPECT_FALSE(keys.is_variable());
  EXPECT_EQ(keys.count, 6u);
  ASSERT_EQ(keys.usages.size(), 102u);
  EXPECT_EQ(keys.usages[4], 0x070004u);
}

TEST(HidDescriptor, ReportIdsAndDirectionsKeepSeparateOffsets) {
  const ReportLayout layout = parse({0x85, 0x07, 0x09, 0x30, 0x75, 0x10, 0x95, 0x01, 0x81, 0x02, 0x85, 0x08, 0x09, 0x31, 0x81,
                                     0x02, 0x09, 0x32, 0xb1, 0x02, 0x85, 0x07, 0x09, 0x33, 0x81, 0x02});
  ASSERT_EQ(layout.reports.size(), 3u);
  const Report* seven = layout.find(ReportKind::input, 7);
  ASSERT_NE(seven, nullptr);
  EXPECT_EQ(seven->bit_length, 32u) << "report 7 continues after report 8";
  EXPECT_EQ(seven->fields[1].bit_offset, 16u);
  EXPECT_EQ(layout.find(ReportKind::input, 8)->fields[0].bit_offset, 0u);
  EXPECT_EQ(layout.find(ReportKind::feature, 8)->fields[0].usage(0), 0x32u);
  EXPECT_EQ(layout.find(ReportKind::output, 8), nullptr);
}

TEST(HidDescriptor, NestedCollectionsAndTheApplication) {
  const ReportLayout layout = parse({0x05, 0x0d, 0x09, 0x02, 0xa1, 0x01, 0x09, 0x20, 0xa1, 0x00, 0x09, 0x01, 0xa1, 0x02, 0x09,
                                     0x42, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02, 0xc0, 0xc0, 0xc0});
  const Field tip = only_field(layout);
  ASSERT_EQ(layout.collections.size(), 3u);
  EXPECT_EQ(tip.collection, 2);
  EXPECT_EQ(layout.collections[2].parent, 1);
  EXPECT_EQ(layout.collections[1].usage, 0x0d0020u);
  EXPECT_EQ(layout.application_of(tip.collection), 0x0d0002u);
  EXPECT_EQ(error_of({0xc0}), "descriptor byte 0: End Collection without a Collection");
  EXPECT_EQ(parse({0xa1, 0x01}).warnings.size(), 1u) << "an unclosed collection is tolerated";
}

TEST(HidDescriptor, WideVendorBlobsAndLongItemsParse) {
  // Huion's opaque vendor-mode report: one 88-bit field.
  const Field blob = only_field(parse({0x06, 0x00, 0xff, 0x09, 0x01, 0x15, 0x00, 0x25, 0x00, 0x75, 0x58, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(blob.bit_size, 88u);
  const ReportLayout long_item = parse({0xfe, 0x02, 0x10, 0xaa, 0xbb, 0x09, 0x30, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02});
  EXPECT_EQ(long_item.warnings.size(), 1u);
  EXPECT_EQ(only_field(long_item).usage(0), 0x30u);
}

TEST(HidDescriptor, DelimitersKeepTheFirstUsageOnly) {
  const Field f = only_field(parse({0xa9, 0x01, 0x09, 0x30, 0x09, 0x31, 0xa9, 0x00, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02}));
  EXPECT_EQ(f.usages, (std::vector<std::uint32_t>{0x30}));
}

TEST(HidDescriptor, ErrorsNameTheByte) {
  EXPECT_EQ(error_of({0x05, 0x01, 0x26, 0xff}), "descriptor byte 2: item 0x26 is cut off by the end of the descriptor");
  EXPECT_EQ(error_of({0x85, 0x00}), "descriptor byte 0: Report ID 0 is not 1..255");
  EXPECT_EQ(error_of({0x75, 0x01, 0x76, 0x01, 0x01}), "descriptor byte 2: Report Size 257 is over 256 bits");
  EXPECT_EQ(error_of({0x96, 0x01, 0x40}), "descriptor byte 0: Report Count 16385 is over 12288");
  EXPECT_EQ(error_of({0xfe, 0x05, 0x10}), "descriptor byte 0: long item is cut off by the end of the descriptor");
  EXPECT_EQ(error_of({0x76, 0x00, 0x01, 0x96, 0x00, 0x30, 0x09, 0x30, 0x81, 0x02}),
            "descriptor byte 8: report 0 grows over 16384 bytes");
  EXPECT_NO_THROW(parse({}));
}

// The real corpus: every descriptor parses. Warnings are what the kernel also lets pass.
TEST(HidDescriptor, EveryCorpusDescriptorParses) {
  const auto files = test::hid_corpus_files();
  if (files.empty()) GTEST_SKIP() << "no HID corpus at " << test::hid_corpus_dir().string();
  std::size_t with_warnings = 0;
  for (const auto& file : files) {
    const Recording r = load_recording(file.string());
    try {
      const ReportLayout layout = parse_descriptor(r.descriptor);
      EXPECT_FALSE(layout.reports.empty()) << file;
      if (!layout.warnings.empty()) ++with_warnings;
    } catch (const HidError& e) {
      ADD_FAILURE() << file.string() << ": " << e.what();
    }
  }
  std::printf("hid corpus: %zu descriptors parsed, %zu with warnings\n", files.size(), with_warnings);
}

}  // namespace
}  // namespace sks::hid
