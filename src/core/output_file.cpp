#include "core/output_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "scribble/error.hpp"

namespace scribble::detail {
namespace {

// The temp file being written, for remove_pending_output(). One output at a time.
char g_pending[PATH_MAX];
std::atomic<bool> g_has_pending{false};
std::atomic<bool> g_stdout_closed{false};

std::string errno_text(int e = errno) { return std::strerror(e); }

// open(2), retried when a signal interrupts it (opening a FIFO blocks until the other end is
// opened): a front end that wants a signal to stop the wait ends the process itself.
int open_retrying(const char* path, int flags, mode_t mode = 0) {
  for (;;) {
    const int fd = ::open(path, flags, mode);
    if (fd >= 0 || errno != EINTR) return fd;
  }
}

bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t k = ::write(fd, bytes.data(), bytes.size());
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(k));
  }
  return true;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Closes now; false (errno set) when close reports an error (NFS, quota).
  bool close() {
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd) == 0;
  }

 private:
  int fd_;
};

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Temp files of dead runs (SIGKILL, power loss) in `dir`: removed once old enough that no live
// writer in another PID namespace can still own them.
void remove_stale_temps(const std::string& dir) {
  std::unique_ptr<DIR, int (*)(DIR*)> d(::opendir(dir.c_str()), ::closedir);
  if (!d) return;
  const std::time_t now = std::time(nullptr);
  while (const dirent* e = ::readdir(d.get())) {
    const std::string_view name(e->d_name);
    if (name.substr(0, kTempPrefix.size()) != kTempPrefix) continue;
    const std::string rest(name.substr(kTempPrefix.size()));
    char* end = nullptr;
    const long pid = std::strtol(rest.c_str(), &end, 10);
    if (end == rest.c_str() || *end != '-' || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // owner alive
    const std::string path = dir + "/" + std::string(name);
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (std::difftime(now, st.st_mtime) < kStaleTempSeconds) continue;
    ::unlink(path.c_str());
  }
}

// Creates a new temp file in `dir` with mode 0666 & ~umask; returns its fd and sets `tmp`.
int create_temp(const std::string& dir, std::string& tmp) {
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "%ld-%08x", static_cast<long>(::getpid()), rd());
    tmp = dir + "/" + std::string(kTempPrefix) + suffix;
    if (tmp.size() >= sizeof(g_pending)) {
      errno = ENAMETOOLONG;
      return -1;
    }
    const int fd = open_retrying(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

void write_stdout(std::string_view bytes) {
  std::cout.flush();
  if (g_stdout_closed) throw Error("stdout", "standard output is closed");
  if (!write_all(STDOUT_FILENO, bytes)) throw Error("stdout", "cannot write: " + errno_text());
}

// Devices, FIFOs, sockets: written in place (O_TRUNC is ignored by devices and FIFOs).
void write_in_place(const std::string& path, std::string_view bytes) {
  Fd fd(open_retrying(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) throw Error(path, "cannot open: " + errno_text());
  if (!write_all(fd.get(), bytes)) throw Error(path, "cannot write: " + errno_text());
  if (!fd.close()) throw Error(path, "cannot write: " + errno_text());
}

}  // namespace

void write_output(const std::string& path_in, std::string_view bytes) {
  if (path_in.empty()) throw Error("output", "empty file name");
  if (path_in == "-") return write_stdout(bytes);
  std::string path = path_in;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw Error(path_in, "is a directory");
    if (!S_ISREG(st.st_mode)) return write_in_place(path, bytes);
    struct stat link {};
    if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) {
      // Replace the file the link names, not the link.
      std::unique_ptr<char, void (*)(void*)> real(::realpath(path.c_str(), nullptr), std::free);
      if (!real) throw Error(path_in, "cannot resolve link: " + errno_text());
      path = real.get();
    }
  }
  const std::string dir = directory_of(path);
  remove_stale_temps(dir);
  std::string tmp;
  Fd fd(create_temp(dir, tmp));
  if (fd.get() < 0) throw Error(path_in, "cannot create: " + errno_text());
  std::memcpy(g_pending, tmp.c_str(), tmp.size() + 1);
  g_has_pending = true;
  auto fail = [&](int e) {
    ::unlink(tmp.c_str());
    g_has_pending = false;
    throw Error(path_in, "cannot write: " + errno_text(e));
  };
  if (!write_all(fd.get(), bytes)) fail(errno);
  if (!fd.close()) fail(errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail(errno);
  g_has_pending = false;
}

namespace {

constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

bool is_text_byte(unsigned char c) { return c >= 0x20 || (c >= '\t' && c <= '\r'); }

// Calls `on_chunk` with the data of `path` in pieces, enforcing `max_bytes` and `content`.
void read_chunks(const std::string& path, std::size_t max_bytes, Content content,
                 const std::function<void(std::string_view, std::size_t total)>& on_chunk) {
  const bool is_stdin = path == "-";
  const std::string name = is_stdin ? "stdin" : path;
  std::unique_ptr<Fd> owned;
  int fd = STDIN_FILENO;
  if (!is_stdin) {
    owned = std::make_unique<Fd>(open_retrying(path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC));
    fd = owned->get();
    if (fd < 0) throw Error(name, errno == ENOENT ? errno_text() : "cannot open: " + errno_text());
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Error(name, errno_text());
  if (S_ISDIR(st.st_mode)) throw Error(name, "is a directory");
  const std::string too_large = "input is larger than " + std::to_string(max_bytes) + " bytes";
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    throw Error(name, too_large);
  }
  std::vector<char> buffer(std::size_t{1} << 20);
  std::size_t total = 0;
  for (;;) {
    const ssize_t k = ::read(fd, buffer.data(), buffer.size());
    if (k < 0) {
      if (errno == EINTR) continue;
      throw Error(name, "read error: " + errno_text());
    }
    if (k == 0) break;
    const auto got = static_cast<std::size_t>(k);
    if (got > max_bytes - total) throw Error(name, too_large);
    const std::string_view chunk(buffer.data(), got);
    if (content == Content::kText) {
      for (std::size_t i = 0; i < got; ++i) {
        if (!is_text_byte(static_cast<unsigned char>(chunk[i]))) {
          throw Error(name, "not a text file (control byte " +
                                std::to_string(static_cast<unsigned char>(chunk[i])) +
                                " at offset " + std::to_string(total + i) + ")");
        }
      }
    }
    total += got;
    on_chunk(chunk, total);
  }
}

}  // namespace

std::string read_input(const std::string& path, std::size_t max_bytes, Content content,
                       const std::function<void(std::string_view)>& check_start) {
  constexpr std::size_t kStartBytes = 16;
  std::string data;
  bool checked = !check_start;
  read_chunks(path, max_bytes, content, [&](std::string_view chunk, std::size_t) {
    data.append(chunk);
    if (!checked && data.size() >= kStartBytes) {
      checked = true;
      check_start(data);
    }
  });
  if (!checked) check_start(data);
  return data;
}

void read_text_lines(const std::string& path, std::size_t max_bytes,
                     const std::function<void(std::string_view)>& on_line) {
  std::string partial;  // a line split across chunks
  read_chunks(path, max_bytes, Content::kText, [&](std::string_view chunk, std::size_t total) {
    for (std::size_t nl = chunk.find('\n'); nl != std::string_view::npos; nl = chunk.find('\n')) {
      if (partial.empty()) {
        on_line(chunk.substr(0, nl));
      } else {
        partial.append(chunk.substr(0, nl));
        on_line(partial);
        partial.clear();
      }
      chunk.remove_prefix(nl + 1);
    }
    partial.append(chunk);
    if (partial.size() > kMaxLineBytes) {
      throw Error(path == "-" ? "stdin" : path,
                  "a line longer than " + std::to_string(kMaxLineBytes) + " bytes ends at offset " +
                      std::to_string(total));
    }
  });
  if (!partial.empty()) on_line(partial);
}

void remove_pending_output() noexcept {
  if (g_has_pending.exchange(false)) ::unlink(g_pending);
}

void mark_stdout_closed() noexcept { g_stdout_closed = true; }

}  // namespace scribble::detail
