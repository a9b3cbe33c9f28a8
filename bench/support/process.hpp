// Benchmark rows in fresh processes: peak RSS (getrusage's ru_maxrss) only grows, so a row
// measured in the process that ran the previous rows would report their peak, not its own.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace scribble::bench {

// User + system CPU seconds of `ru`.
inline double cpu_seconds(const rusage& ru) {
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// This process's resource usage so far (peak RSS in MB: ru_maxrss / 1024).
inline rusage usage() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru;
}

inline double peak_rss_mb(const rusage& ru) { return static_cast<double>(ru.ru_maxrss) / 1024.0; }

// Runs `row()` in a forked child and waits; false (and a table row saying so) when the child
// did not exit cleanly. The child's output is flushed before it exits.
template <class Run>
bool run_isolated(const char* name, Run row) {
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    row();
    std::fflush(stdout);
    std::_Exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  std::printf("| %s failed |\n", name);
  return false;
}

}  // namespace scribble::bench
