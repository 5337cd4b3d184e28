// Runs a command as a fresh process (posix_spawn + wait4), its output sent to
// /dev/null: the whole-process timing the start-up and scene-build benchmarks
// take, with the child's peak RSS. A command that cannot start or exits
// non-zero ends the benchmark (exit 2), naming the command.
// The peak RSS is never below the caller's own peak at the spawn: the child
// starts on the caller's memory (vfork), and Linux keeps that mark across
// exec. Spawn from a process that is still small (bench_cmft decodes its
// maps only after the timed runs).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace glint::bench {

struct ProcessRun {
  double seconds = 0.0;  // wall time from spawn to exit
  long max_rss_kb = 0;   // the child's peak resident set (see above)
};

inline ProcessRun run_process(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::string command;
  for (const auto& a : argv) command += (command.empty() ? "" : " ") + a;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  timespec t0{}, t1{};
  clock_gettime(CLOCK_MONOTONIC, &t0);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) {
    fmt::print(stderr, "cannot run {}\n", command);
    std::exit(2);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  posix_spawn_file_actions_destroy(&actions);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fmt::print(stderr, "failed (status {}): {}\n", status, command);
    std::exit(2);
  }
  return {double(t1.tv_sec - t0.tv_sec) + 1e-9 * double(t1.tv_nsec - t0.tv_nsec), usage.ru_maxrss};
}

}  // namespace glint::bench
