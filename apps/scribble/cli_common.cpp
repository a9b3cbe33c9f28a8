#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "cli.hpp"
#include "scribble/error.hpp"
#include "scribble/pipeline.hpp"
#include "signals.hpp"

namespace scribble::cli {

Image load_input(const std::string& path, const GlobalOptions& global, bool keep_colour) {
  LoadOptions options;
  options.max_pixels = global.max_pixels;
  options.keep_colour = keep_colour;
  return path.empty() ? sample_image(options) : load_image(path, options);
}

double parse_bytes(const std::string& text, const std::string& flag) {
  std::size_t used = 0;
  double v = -1.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  const std::string unit = text.substr(std::min(used, text.size()));
  const double scale = unit.empty() || unit == "B"    ? 1.0
                       : unit == "K" || unit == "KiB" ? 1024.0
                       : unit == "M" || unit == "MiB" ? 1048576.0
                       : unit == "G" || unit == "GiB" ? 1073741824.0
                                                      : -1.0;
  if (!(v > 0) || scale < 0 || !std::isfinite(v)) {
    throw Error(flag, "expected a size such as 8G or 512M, got '" + text + "'");
  }
  return v * scale;
}

void check_memory(const GlobalOptions& global, int width, int height, double points) {
  char job[128];
  std::snprintf(job, sizeof job, "this job (%dx%d pixels, %.0f points)", width, height, points);
  check_bytes(global, estimate_memory(width, height, points), job);
}

void check_bytes(const GlobalOptions& global, double bytes, const std::string& job) {
  const double budget = parse_bytes(global.max_memory, "--max-memory");
  if (bytes > budget) {
    char why[256];
    std::snprintf(why, sizeof why,
                  "%s needs about %.1f GiB, more than the %.1f GiB budget (raise it with "
                  "--max-memory)",
                  job.c_str(), bytes / 1073741824.0, budget / 1073741824.0);
    throw Error("memory", why);
  }
}

void summary(const GlobalOptions& global, const std::string& line) {
  if (!global.quiet) std::cerr << "scribble: " << printable(line) << '\n';
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  auto escape = [&out](unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", c);
    out += buf;
  };
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c < 0x20 || c == 0x7f) {
        escape(c);
      } else {
        out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (no overlongs, surrogates or C1 controls) is kept whole.
    const std::size_t len = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
    bool ok = len > 0 && c <= 0xf4 && i + len <= text.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    }
    if (ok) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xc2 && c1 < 0xa0) && !(c == 0xe0 && c1 < 0xa0) && !(c == 0xed && c1 >= 0xa0) &&
           !(c == 0xf0 && c1 < 0x90) && !(c == 0xf4 && c1 >= 0x90);
    }
    if (!ok) {
      escape(c);
      ++i;
      continue;
    }
    out.append(text.substr(i, len));
    i += len;
  }
  return out;
}

std::string positive_integer(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 19 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoull(text) == 0) return "must be a positive integer, got '" + text + "'";
  return "";
}

void add_seed_option(CLI::App& cmd, std::uint64_t& seed, const std::string& help) {
  cmd.add_option_function<std::string>(
      "--seed",
      [&seed](const std::string& text) {
        errno = 0;
        char* end = nullptr;
        const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
            errno == ERANGE || *end != '\0') {
          throw Error("--seed", "must be an integer 0..18446744073709551615, got '" + text + "'");
        }
        seed = v;
      },
      help);
}

void add_tone_space_option(CLI::App& cmd, std::string& tone_space, const std::string& more) {
  cmd.add_option("--tone-space", tone_space,
                 "How pixel values become darkness: linear (d = 1 - the light the photo shows, "
                 "measured 5-10x closer in lightness) or pixel (the paper's d = 1 - v); default " +
                     std::string(tone_space_name(kDefaultToneSpace)) + more + "; docs/colour.md");
}

std::optional<ToneSpace> tone_space_flag(const std::string& tone_space) {
  if (tone_space.empty()) return std::nullopt;
  return parse_tone_space(tone_space);
}

void add_threads_option(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads,
                 "Threads for stippling and tours (default 0: one per core; the output does not "
                 "depend on it)");
}

std::string kicks_default_help() {
  const TourOptions t = ConnectOptions{}.tour;
  char text[200];
  std::snprintf(text, sizeof text,
                "improvement kicks (default %g per point, at most %lld; the tour then depends "
                "only on the input and seed)",
                t.kicks_per_point, static_cast<long long>(kMaxKicksFromPoints));
  return text;
}

std::string tour_time_default_help() {
  char text[100];
  std::snprintf(text, sizeof text, "cap on the tour's seconds (default %g)",
                ConnectOptions{}.tour.time_limit);
  return text;
}

void finish_stdout() {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0) {
    throw Error("stdout", "cannot write the report (standard output closed or full)");
  }
}

namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

// What the progress line last showed, and since when its figure runs.
struct BarState {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point stage_start = start;
  std::string stage;
  int percent = -1;
  long second = -1;
  int width = 0;
};

}  // namespace

ProgressCallback progress_bar(const GlobalOptions& global) {
  const bool draw = !global.quiet && ::isatty(STDERR_FILENO);
  auto st = std::make_shared<BarState>();
  return [draw, st](const Progress& p) {
    if (interrupted()) return false;
    if (!draw) return true;
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != st->stage) {
      st->stage = std::string(p.stage);
      st->stage_start = now;
    }
    // A render reports its whole job's fraction; other commands their one stage's.
    const bool job = p.job >= 0.0;
    const double f = std::clamp(job ? p.job : p.fraction, 0.0, 1.0);
    const int percent = static_cast<int>(f * 100.0);
    const double elapsed = seconds_since(st->start);
    const long second = static_cast<long>(elapsed);
    if (percent == st->percent && second == st->second && p.fraction < 1.0) return true;
    st->percent = percent;
    st->second = second;
    const double running = seconds_since(job ? st->start : st->stage_start);
    std::string eta;
    if (f >= 0.02 && running >= 2.0 && f < 1.0) {
      eta = ", ETA " + clock_text(running * (1.0 - f) / f);
    }
    char points[32] = "";
    if (p.points > 0) std::snprintf(points, sizeof points, " n %d", p.points);
    const int filled = percent * 20 / 100;
    char line[256];
    const int width = std::snprintf(line, sizeof line, "%.*s%s [%.*s%*s] %3d%% %s%s",
                                    static_cast<int>(p.stage.size()), p.stage.data(), points,
                                    filled, "####################", 20 - filled, "", percent,
                                    clock_text(elapsed).c_str(), eta.c_str());
    const int shown = std::clamp(width, 0, static_cast<int>(sizeof line) - 1);
    std::fprintf(stderr, "\r%s%*s", line, std::max(0, st->width - shown), "");
    st->width = shown;
    if (p.fraction >= 1.0) {  // a stage ends: leave the line clean for what prints next
      std::fprintf(stderr, "\r%*s\r", shown, "");
      st->width = 0;
    }
    std::fflush(stderr);
    return true;
  };
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace scribble::cli
