// Running the scribble binary from the CLI tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace scribble::test {

struct Result {
  int code = -1;  // exit code; -1 when killed by a signal
  std::string out, err;
};

inline std::string slurp_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the scribble binary with `args` (shell syntax; `prefix` runs before it in the same
// shell, e.g. "umask 027;"), capturing stdout and stderr in `dir`/stdout.txt, stderr.txt.
inline Result run_scribble(const std::string& args, const std::string& dir,
                           const std::string& prefix = "") {
  const std::string out = dir + "/stdout.txt", err = dir + "/stderr.txt";
  // Redirections inside `args` (">&-", "</dev/zero") apply after, so they win.
  const std::string cmd =
      prefix + "{ " + std::string(SCRIBBLE_BINARY) + " " + args + " ; } >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp_file(out);
  r.err = slurp_file(err);
  return r;
}

// Waits (up to 20 s) until process `pid` has a handler installed for `sig` (the SigCgt mask in
// /proc/PID/status), so a signal sent next meets the program's handler, not a process still
// starting up (slow under sanitizers and load). False when it never does.
inline bool wait_until_catching(int pid, int sig) {
  for (int i = 0; i < 2000; ++i) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("SigCgt:", 0) != 0) continue;
      const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
      if (mask >> (sig - 1) & 1) return true;
    }
    usleep(10000);
  }
  return false;
}

// The error conventions: exit code 2, one line "scribble: <what>: <why>" naming `needle`.
inline void expect_one_line_error(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("scribble: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace scribble::test
