#include "engine/core/atomic_file.hpp"

#include <csignal>
#include <filesystem>

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "tests/support/full_disk.hpp"

namespace sks {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sks-atomic-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t files_in_dir() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesAndReadsBack) {
  const std::vector<std::uint8_t> bytes{1, 2, 3, 250};
  write_file_atomically(dir_ / "a.bin", bytes);
  EXPECT_EQ(read_whole_file(dir_ / "a.bin"), bytes);
  EXPECT_EQ(files_in_dir(), 1u) << "no temporary left behind";
}

TEST_F(AtomicFileTest, MissingFolderIsAnErrorNamingTheFile) {
  const fs::path target = dir_ / "missing" / "a.bin";
  try {
    write_file_atomically(target, std::vector<std::uint8_t>{1});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST_F(AtomicFileTest, AFailedWriteKeepsTheOldFileWhole) {
  const fs::path target = dir_ / "good.bin";
  const std::vector<std::uint8_t> good(1000, 7);
  write_file_atomically(target, good);
  // Simulate a full disk: the process may not write files over 4 KiB.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::vector<std::uint8_t> big(100000, 9);
  EXPECT_THROW(write_file_atomically(target, big), std::runtime_error);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &saved), 0);
  EXPECT_EQ(read_whole_file(target), good);
  EXPECT_EQ(files_in_dir(), 1u) << "the partial temporary is removed";
}

TEST_F(AtomicFileTest, AFailedWriteSaysWhatItLeftOnlyWhereTrue) {
  const fs::path kept = dir_ / "kept.bin";
  write_file_atomically(kept, std::vector<std::uint8_t>(10, 1));
  const std::vector<std::uint8_t> big(100000, 9);
  std::string over_old, over_nothing;
  {
    const test::FullDisk full(4096);
    try {
      write_file_atomically(kept, big);
    } catch (const std::runtime_error& e) {
      over_old = e.what();
    }
    try {
      write_file_atomically(dir_ / "new.bin", big);
    } catch (const std::runtime_error& e) {
      over_nothing = e.what();
    }
  }
  EXPECT_NE(over_old.find("the old file is kept"), std::string::npos) << over_old;
  EXPECT_NE(over_nothing.find("nothing was written"), std::string::npos) << over_nothing;
  EXPECT_EQ(over_nothing.find("old file"), std::string::npos) << over_nothing;
  EXPECT_FALSE(fs::exists(dir_ / "new.bin"));
}

TEST_F(AtomicFileTest, FreeSpaceIsAskedBeforeTheWork) {
  EXPECT_NO_THROW(check_free_space(dir_ / "small.ssrec", 1));
  try {
    check_free_space(dir_ / "huge.ssrec", std::uint64_t{1} << 62);
    FAIL() << "4 EB fit";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir_ / "huge.ssrec").string() + ": needs about 4611686018427 MB and its folder has "), std::string::npos)
        << what;
    EXPECT_NE(what.find(" free; nothing was written"), std::string::npos) << what;
  }
}

TEST_F(AtomicFileTest, ReadingAMissingFileOrAFolderNamesIt) {
  EXPECT_THROW(read_whole_file(dir_ / "nothing"), std::runtime_error);
  try {
    read_whole_file(dir_);
    FAIL() << "a folder is not a file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir_.string()), std::string::npos);
  }
}

}  // namespace
}  // namespace sks
