#include "engine/platform/hid_device_watch.hpp"

#include <gtest/gtest.h>

namespace sks::platform {
namespace {

class FakeEnumerator : public HidEnumerator {
 public:
  std::vector<HidDeviceInfo> present;
  int calls = 0;
  std::vector<HidDeviceInfo> enumerate() override {
    ++calls;
    return present;
  }
};

HidDeviceInfo device(const std::string& path, std::uint16_t vendor, std::uint16_t product, std::uint16_t usage_page = 0x0d) {
  HidDeviceInfo d;
  d.path = path;
  d.vendor = vendor;
  d.product = product;
  d.usage_page = usage_page;
  return d;
}

TEST(HidDeviceWatch, OneEntryPerPathInNodeOrder) {
  const std::vector<HidDeviceInfo> listed = {device("/dev/hidraw10", 1, 1), device("/dev/hidraw2", 2, 2, 0x0d),
                                             device("/dev/hidraw2", 2, 2, 0x01), device("/dev/hidraw9", 3, 3)};
  const std::vector<HidDeviceInfo> d = distinct_devices(listed);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].path, "/dev/hidraw2");
  EXPECT_EQ(d[0].usage_page, 0x0d) << "the first top-level collection is kept";
  EXPECT_EQ(d[1].path, "/dev/hidraw9");
  EXPECT_EQ(d[2].path, "/dev/hidraw10") << "by number, not by text";
}

TEST(HidDeviceWatch, RescansAboutOnceASecond) {
  FakeEnumerator fake;
  HidDeviceWatch watch(fake);
  watch.poll(5000000);
  EXPECT_EQ(fake.calls, 1) << "the first poll scans";
  watch.poll(5500000);
  watch.poll(5999999);
  EXPECT_EQ(fake.calls, 1);
  watch.poll(6000000);
  EXPECT_EQ(fake.calls, 2);
  watch.poll(1000) ;
  EXPECT_EQ(fake.calls, 3) << "a clock that went back rescans rather than waiting";
}

TEST(HidDeviceWatch, DevicesComeAndGo) {
  FakeEnumerator fake;
  HidDeviceWatch watch(fake);
  EXPECT_TRUE(watch.poll(0).empty()) << "no devices, nothing to say";
  EXPECT_TRUE(watch.devices().empty());

  fake.present = {device("/dev/hidraw3", 0x256c, 0x006d), device("/dev/hidraw3", 0x256c, 0x006d, 0x01)};
  HidDeviceChanges c = watch.poll(1000000);
  ASSERT_EQ(c.added.size(), 1u);
  EXPECT_EQ(c.added[0].path, "/dev/hidraw3");
  EXPECT_TRUE(c.removed.empty());

  fake.present.push_back(device("/dev/hidraw4", 0x28bd, 0x0905));
  c = watch.poll(2000000);
  ASSERT_EQ(c.added.size(), 1u);
  EXPECT_EQ(c.added[0].vendor, 0x28bd);
  EXPECT_EQ(watch.devices().size(), 2u);

  EXPECT_TRUE(watch.poll(3000000).empty()) << "the same devices again";

  // The Huion is unplugged and another tablet takes its node before the next scan.
  fake.present = {device("/dev/hidraw3", 0x056a, 0x037a), device("/dev/hidraw4", 0x28bd, 0x0905)};
  c = watch.poll(4000000);
  ASSERT_EQ(c.removed.size(), 1u);
  EXPECT_EQ(c.removed[0].vendor, 0x256c);
  ASSERT_EQ(c.added.size(), 1u);
  EXPECT_EQ(c.added[0].vendor, 0x056a);

  fake.present.clear();
  c = watch.rescan();
  EXPECT_EQ(c.removed.size(), 2u);
  EXPECT_TRUE(watch.devices().empty());
}

}  // namespace
}  // namespace sks::platform
