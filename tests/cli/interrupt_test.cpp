// SIGINT / SIGTERM during a long render: the command stops cleanly and promptly (one-line
// message, exit 2), and neither the output nor a temporary file is left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "cli/run.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;

int run_and_signal(const std::string& dir, int sig, double after_seconds) {
  const std::string out = dir + "/out.svg";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string err = dir + "/../" + fs::path(dir).filename().string() + ".err";
    freopen(err.c_str(), "w", stderr);
    execl(SCRIBBLE_BINARY, SCRIBBLE_BINARY, "render", "-n", "400000", "--style", "delaunay", "-o",
          out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  EXPECT_TRUE(scribble::test::wait_until_catching(pid, sig));
  std::this_thread::sleep_for(std::chrono::duration<double>(after_seconds));
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  // Whatever the stage was doing, one signal stops it within the watchdog's grace.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count(), 3.0);
  return status;
}

TEST(InterruptTest, SigintAndSigtermLeaveNothingBehind) {
  for (int sig : {SIGINT, SIGTERM}) {
    const std::string dir = scribble::test::temp_dir();
    const int status = run_and_signal(dir, sig, 1.5);
    ASSERT_TRUE(WIFEXITED(status)) << "died of signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_TRUE(fs::is_empty(dir)) << "files left in " << dir;
    fs::remove_all(dir);
    fs::remove(dir + ".err");
  }
}

}  // namespace
