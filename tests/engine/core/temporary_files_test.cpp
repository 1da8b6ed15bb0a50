#include "engine/core/temporary_files.hpp"

#include <csignal>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sks {
namespace {

namespace fs = std::filesystem;

// In a child process: makes `registered` (held registered) and `released` (registered, then
// released), then takes `signal_number`. Returns the child's wait status.
int status_of_child_signalled(int signal_number, const fs::path& registered, const fs::path& released) {
  const pid_t child = ::fork();
  if (child == 0) {
    remove_temporaries_on_signals();
    std::ofstream(released) << "renamed into place by its writer";
    { const RegisteredTemporary done(released); }
    std::ofstream(registered) << "half a journal";
    const RegisteredTemporary held(registered);
    std::raise(signal_number);
    ::_exit(0);  // not reached: the signal ends the process
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

class TemporaryFiles : public ::testing::TestWithParam<int> {};

TEST_P(TemporaryFiles, ASignalRemovesTheRegisteredOnesAndEndsTheProcessAsItWould) {
  const fs::path folder = fs::temp_directory_path() / ("sks-temporaries-" + std::to_string(::getpid()) + "-" + std::to_string(GetParam()));
  fs::create_directories(folder);
  const fs::path registered = folder / "out.ssrec.tmp-1-0";
  const fs::path released = folder / "done.ssrec";
  const int status = status_of_child_signalled(GetParam(), registered, released);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << "status " << status;
  EXPECT_FALSE(fs::exists(registered)) << "left behind";
  EXPECT_TRUE(fs::exists(released)) << "a file no longer registered is not the handler's to remove";
  fs::remove_all(folder);
}

INSTANTIATE_TEST_SUITE_P(Signals, TemporaryFiles, ::testing::Values(SIGINT, SIGTERM, SIGHUP));

}  // namespace
}  // namespace sks
