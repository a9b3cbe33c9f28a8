// Running the scribble binary from the CLI tests.
#pragma once

#include <sys/wait.h>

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

}  // namespace scribble::test
