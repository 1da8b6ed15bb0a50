#include "engine/platform/hid_reader.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "engine/platform/hidapi_enumerator.hpp"
#include "tests/engine/journal/journal_test_support.hpp"

namespace sks::platform {
namespace {

// Without hardware only the refusals can be checked; the reads themselves are covered by
// replaying captures (engine/hid/capture_track).
TEST(HidReader, AMissingDeviceIsAClearRefusal) {
  try {
    HidReader reader("/dev/hidraw987", [] { return std::uint64_t{0}; });
    FAIL() << "there is no such device";
  } catch (const HidOpenError& e) {
    EXPECT_STREQ(e.what(), "cannot open /dev/hidraw987: no such device (is it plugged in? `sketchstage hid list` shows what is there)");
  }
}

TEST(HidReader, ANodeThatIsNotADeviceIsRefusedToo) {
  EXPECT_THROW(HidReader("/dev/null/not-a-hidraw", [] { return std::uint64_t{0}; }), HidOpenError);
}

TEST(HidReader, APermissionRefusalSaysWhatToDo) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may open anything";
  test::TempDir dir;
  const std::string node = (dir / "hidraw-locked").string();
  std::ofstream(node) << "";
  ::chmod(node.c_str(), 0);
  try {
    HidReader reader(node, [] { return std::uint64_t{0}; });
    FAIL() << "a node we may not open";
  } catch (const HidOpenError& e) {
    EXPECT_STREQ(e.what(), ("cannot open " + node + ": permission denied (hidraw nodes belong to root: add a udev rule, see docs/hid.md)").c_str());
  }
}

TEST(HidapiEnumerator, ListsWhatIsThereWithoutFailing) {
  HidapiEnumerator enumerator;
  const std::vector<HidDeviceInfo> devices = enumerator.enumerate();  // none in a container
  for (const HidDeviceInfo& d : devices) EXPECT_FALSE(d.path.empty());
}

}  // namespace
}  // namespace sks::platform
