// How long the program takes to start and end with nothing to do (`sketchstage --version`):
// replay-test users run thousands of commands, and each pays this first.
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>

#include <fcntl.h>
#include <unistd.h>

extern char** environ;

namespace sks::bench {
namespace {

void BM_ProgramStart(benchmark::State& state) {
  const char* program = SKETCHSTAGE_PROGRAM_PATH;
  char version[] = "--version";
  char* argv[] = {const_cast<char*>(program), version, nullptr};
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  for (auto _ : state) {
    pid_t child = 0;
    if (posix_spawn(&child, program, &quiet, nullptr, argv, environ) != 0) {
      state.SkipWithError("cannot start the program");
      break;
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("sketchstage --version failed");
      break;
    }
  }
  posix_spawn_file_actions_destroy(&quiet);
}
BENCHMARK(BM_ProgramStart)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sks::bench
