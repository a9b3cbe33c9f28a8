#include "signals.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include "core/output_file.hpp"

namespace scribble::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
constexpr unsigned kGraceSeconds = 1;

// Async-signal-safe: unlink, write and _exit only.
[[noreturn]] void stop_now() {
  scribble::detail::remove_pending_output();
  static const char kLine[] = "scribble: interrupted: stopped by signal\n";
  const ssize_t ignored = ::write(STDERR_FILENO, kLine, sizeof kLine - 1);
  (void)ignored;
  ::_exit(2);
}

extern "C" void on_signal(int) {
  if (g_interrupted) stop_now();
  g_interrupted = 1;
  ::alarm(kGraceSeconds);
}

extern "C" void on_alarm(int) {
  if (g_interrupted) stop_now();
}

void install(int sig, void (*handler)(int)) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking read returns EINTR and is retried or stopped
  sigaction(sig, &sa, nullptr);
}

}  // namespace

void install_signal_handlers() {
  install(SIGINT, on_signal);
  install(SIGTERM, on_signal);
  install(SIGALRM, on_alarm);
  // A closed pipe on stdout is an error to report, not a silent death.
  std::signal(SIGPIPE, SIG_IGN);
}

bool interrupted() { return g_interrupted != 0; }

void stop_watchdog() { ::alarm(0); }

void guard_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const char* device = fd == STDOUT_FILENO ? "/dev/full" : "/dev/null";
    int got = ::open(device, fd == STDIN_FILENO ? O_RDONLY : O_WRONLY);
    if (got < 0) got = ::open("/dev/null", O_RDWR);
    if (got >= 0 && got != fd) {
      ::dup2(got, fd);
      ::close(got);
    }
    if (fd == STDOUT_FILENO) scribble::detail::mark_stdout_closed();
  }
}

}  // namespace scribble::cli
