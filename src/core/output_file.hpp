// File I/O every reader and writer goes through, so the limits and guarantees hold in one place:
// - Outputs to a regular file (or a new name) go to a temporary file in the target's directory
//   and are renamed into place only when complete: a failure never leaves a partial file. The
//   file's mode follows the umask. Devices, FIFOs and sockets are written directly, never
//   replaced; a symbolic link is followed to the file it names.
// - Inputs are read with the size limit enforced while reading, also from pipes and devices.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace scribble::detail {

// Writes `bytes` to `path` ("-" = stdout). Throws Error(path, reason) on failure.
void write_output(const std::string& path, std::string_view bytes);

// What an input must hold: any bytes, or text (no NUL or other control byte but tab, LF, VT,
// FF, CR), which lets /dev/zero or a binary file fail at its first bytes.
enum class Content { kBinary, kText };

// Reads a whole file ("-" = stdin), refusing more than `max_bytes` bytes: the limit and the
// content check hold while reading, so a pipe or a device stops there. Throws Error(path, ...).
// `check_start`, when set, sees the first bytes (at least 16, or the whole input if shorter)
// before the rest is read, and throws to stop there (an image's signature, say).
std::string read_input(const std::string& path, std::size_t max_bytes,
                       Content content = Content::kBinary,
                       const std::function<void(std::string_view)>& check_start = {});

// The same for text read line by line: calls `on_line` for each line (without its '\n') as
// the data arrives, so the caller's own limits (a point count) also hold while reading.
void read_text_lines(const std::string& path, std::size_t max_bytes,
                     const std::function<void(std::string_view)>& on_line);

// Removes any temporary file write_output has open (for signal handlers: async-signal-safe).
void remove_pending_output() noexcept;

// For a front end whose standard output was closed at start (it reopened the descriptor on a
// device that refuses writes): writes to "-" then fail with "standard output is closed".
void mark_stdout_closed() noexcept;

// Prefix of the temporary files write_output creates; files of this prefix whose process is
// gone and which are older than kStaleTempSeconds are removed by the next write into the same
// directory (a run killed by SIGKILL cannot remove its own).
inline constexpr std::string_view kTempPrefix = ".scribble-tmp-";
inline constexpr double kStaleTempSeconds = 600.0;

}  // namespace scribble::detail
