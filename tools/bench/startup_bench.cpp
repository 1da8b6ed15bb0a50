// How long the program takes to start and end with nothing to do (`sketchstage --version`), and
// to verify a 60-tick journal, the process timed as a whole: replay-test users run thousands of
// commands, and each pays this first.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

extern char** environ;

namespace sks::bench {
namespace {

// Runs the program with `args` to its end, its output thrown away; false if it failed.
bool run_program(std::vector<std::string> args) {
  const char* program = SKETCHSTAGE_PROGRAM_PATH;
  std::vector<char*> argv = {const_cast<char*>(program)};
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const bool started = posix_spawn(&child, program, &quiet, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&quiet);
  int status = 0;
  if (started) ::waitpid(child, &status, 0);
  return started && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void BM_ProgramStart(benchmark::State& state) {
  for (auto _ : state) {
    if (!run_program({"--version"})) {
      state.SkipWithError("sketchstage --version failed");
      break;
    }
  }
}
BENCHMARK(BM_ProgramStart)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VerifyShortJournal(benchmark::State& state) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / ("sketchstage_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "short.txt") << "at 0 pen down 100 100\nat 30 pen move 200 150\nat 59 pen up 200 150\n";
  const std::string journal = (folder / "short.ssrec").string();
  if (!run_program({"record", "--script", (folder / "short.txt").string(), "--out", journal})) state.SkipWithError("record failed");
  for (auto _ : state) {
    if (!run_program({"verify", journal})) {
      state.SkipWithError("sketchstage verify failed");
      break;
    }
  }
  std::filesystem::remove_all(folder);
}
BENCHMARK(BM_VerifyShortJournal)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sks::bench
