// Files that are not plain files: devices, FIFOs, links, closed or full standard output,
// endless inputs, stale temporaries, and signals while a stage reports no progress.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli/run.hpp"
#include "support/synthetic.hpp"

namespace {

namespace fs = std::filesystem;
using scribble::test::Result;
using scribble::test::run_scribble;

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = scribble::test::temp_dir(); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  Result run(const std::string& args, const std::string& prefix = "") const {
    return run_scribble(args, dir_, prefix);
  }
  void expect_error(const Result& r, const std::string& needle) const {
    scribble::test::expect_one_line_error(r, needle);
  }
  std::string dir_;
};

constexpr const char* kQuick = "render -q -n 60 --calibrate 0 ";

TEST_F(IoTest, DevicesAreWrittenInPlaceNeverReplaced) {
  const Result r = run(std::string(kQuick) + "--format svg -o /dev/null");
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  expect_error(run(std::string(kQuick) + "--format svg -o /dev/full"), "No space left");
}

TEST_F(IoTest, FifoOutputIsWrittenThroughTheFifo) {
  const std::string fifo = path("out.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = scribble::test::slurp_file(fifo); });
  const Result r = run(std::string(kQuick) + "--format svg -o " + fifo);
  reader.join();
  EXPECT_EQ(r.code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode)) << "the FIFO was replaced by a file";
  EXPECT_NE(received.find("</svg>"), std::string::npos);
}

TEST_F(IoTest, NewFilesFollowTheUmaskAndLinksAreFollowed) {
  ASSERT_EQ(run(std::string(kQuick) + "-o " + path("a.svg"), "umask 027; ").code, 0);
  struct stat st {};
  ASSERT_EQ(stat(path("a.svg").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  ASSERT_EQ(run(std::string(kQuick) + "-o " + path("b.svg"), "umask 0; ").code, 0);
  ASSERT_EQ(stat(path("b.svg").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666u);
  fs::create_symlink("a.svg", path("link.svg"));
  ASSERT_EQ(run("render -q -n 80 --calibrate 0 -o " + path("link.svg")).code, 0);
  EXPECT_TRUE(fs::is_symlink(path("link.svg")));
  EXPECT_NE(scribble::test::slurp_file(path("a.svg")).find("<svg"), std::string::npos);
}

TEST_F(IoTest, LongestValidNameIsNotBrokenByTheTempSuffix) {
  const std::string name = std::string(251, 'n') + ".svg";  // NAME_MAX = 255
  const Result r = run(std::string(kQuick) + "-o " + path(name));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path(name)));
}

// A run killed by SIGKILL leaves its temp file; the next write into the directory removes it
// once its process is gone and it is old, and leaves every other file alone.
TEST_F(IoTest, StaleTempFilesOfDeadRunsAreRemoved) {
  pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string old_dead = path(".scribble-tmp-" + std::to_string(dead) + "-0000dead");
  const std::string fresh_dead = path(".scribble-tmp-" + std::to_string(dead) + "-0000beef");
  const std::string old_alive = path(".scribble-tmp-" + std::to_string(getpid()) + "-00000123");
  const std::string other = path(".scribble-tmp-notapid");
  for (const auto& f : {old_dead, fresh_dead, old_alive, other}) std::ofstream(f) << "x";
  const auto hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const auto& f : {old_dead, old_alive, other}) fs::last_write_time(f, hour_ago);
  ASSERT_EQ(run(std::string(kQuick) + "-o " + path("x.svg")).code, 0);
  EXPECT_FALSE(fs::exists(old_dead));
  EXPECT_TRUE(fs::exists(fresh_dead));
  EXPECT_TRUE(fs::exists(old_alive));
  EXPECT_TRUE(fs::exists(other));
}

TEST_F(IoTest, FailedWritesToStandardOutputAreErrors) {
  expect_error(run(std::string(kQuick) + "-o - >&-"), "closed");
  expect_error(run(std::string(kQuick) + "-o - >/dev/full"), "stdout");
  // A report printed on stdout (not a file) that does not arrive.
  ASSERT_EQ(run(std::string(kQuick) + "-o " + path("r.svg")).code, 0);
  expect_error(run("evaluate " + scribble::test::data_path("camera.png") + " " + path("r.svg") +
                   " >/dev/full"),
               "stdout");
  expect_error(
      run("evaluate " + scribble::test::data_path("camera.png") + " " + path("r.svg") + " >&-"),
      "stdout");
}

// Endless or binary inputs stop at the first bytes that cannot be right, or at the limit.
TEST_F(IoTest, EndlessInputsStopAtALimit) {
  expect_error(run("connect /dev/zero -o " + path("x.svg")), "not a text file");
  expect_error(run("tsp /dev/urandom -o " + path("x.tour")), "not a text file");
  expect_error(run("preprocess /dev/urandom -o " + path("x.png")), "not a PNG, JPEG or PNM");
  expect_error(run("evaluate /dev/zero " + path("x.svg")), "not a PNG, JPEG or PNM");
  // A text line that never ends.
  expect_error(run("connect - -o " + path("x.svg"), "tr '\\0' 1 </dev/zero | "), "longer than");
  EXPECT_FALSE(fs::exists(path("x.svg")));
}

// One SIGTERM stops a command blocked where no progress is reported (opening a FIFO nobody
// writes) within the watchdog's grace, with the one-line message and exit code 2.
TEST_F(IoTest, OneSignalStopsABlockedRead) {
  const std::string fifo = path("in.fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (int sig : {SIGTERM, SIGINT}) {
    const pid_t pid = fork();
    if (pid == 0) {
      const std::string err = path("err.txt");
      if (!freopen(err.c_str(), "w", stderr)) _exit(126);
      const std::string out = path("x.svg");
      execl(SCRIBBLE_BINARY, SCRIBBLE_BINARY, "connect", fifo.c_str(), "-o", out.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    ASSERT_TRUE(scribble::test::wait_until_catching(pid, sig));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // into the blocking open
    const auto sent = std::chrono::steady_clock::now();
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    ASSERT_TRUE(WIFEXITED(status)) << "died of signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_LT(seconds, 3.0);
    EXPECT_NE(scribble::test::slurp_file(path("err.txt")).find("scribble: interrupted"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(path("x.svg")));
  }
}

}  // namespace
