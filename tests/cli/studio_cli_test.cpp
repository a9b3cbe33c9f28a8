// `scribble studio` as a command: its flags' errors and an address it cannot have, each one
// line "scribble: <what>: <why>" and exit 2 (the server itself: tests/studio/).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include "cli/run.hpp"
#include "support/synthetic.hpp"

namespace {

using scribble::test::Result;

TEST(StudioCommand, RefusesABadUploadLimit) {
  const Result r =
      scribble::test::run_scribble("studio --max-upload lots", scribble::test::temp_dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "scribble: --max-upload: expected a size such as 8G or 512M, got 'lots'\n");
}

TEST(StudioCommand, RefusesAPortOutOfRange) {
  const Result r = scribble::test::run_scribble("studio --port 70000", scribble::test::temp_dir());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scribble: usage: --port"), std::string::npos) << r.err;
}

TEST(StudioCommand, SaysWhenItCannotListen) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(fd, 1), 0);
  socklen_t len = sizeof addr;
  ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const std::string port = std::to_string(ntohs(addr.sin_port));
  const Result r =
      scribble::test::run_scribble("studio --port " + port, scribble::test::temp_dir());
  ::close(fd);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "scribble: studio: cannot listen on 127.0.0.1:" + port +
                       " (in use, or not an address of this machine)\n");
}

}  // namespace
