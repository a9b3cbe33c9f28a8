// Data parallelism for the stages: a range split into contiguous chunks, one thread each.
// Results stay deterministic for any thread count when each chunk writes only its own slots
// and whatever is merged across chunks is merged afterwards in chunk (= index) order.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

#include "scribble/limits.hpp"

namespace scribble::detail {

// Threads to use for a request of `threads` (0 = one per core), at most `work` (items worth
// a thread each) and limits::kMaxThreads, at least 1.
inline int thread_count(int threads, std::size_t work = limits::kMaxThreads) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t t = threads > 0 ? static_cast<std::size_t>(threads) : cores;
  return static_cast<int>(
      std::clamp<std::size_t>(std::min(t, work), 1, static_cast<std::size_t>(limits::kMaxThreads)));
}

// Calls body(chunk, begin, end) for `chunks` contiguous pieces of [0, n), chunk 0 on the
// calling thread; rethrows the first chunk's exception (in chunk order) after all have ended.
template <typename Body>
void parallel_chunks(std::size_t n, int chunks, Body&& body) {
  if (chunks <= 1) {
    body(0, std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(chunks));
  auto run = [&](int c) {
    const std::size_t begin = n * static_cast<std::size_t>(c) / chunks;
    const std::size_t end = n * static_cast<std::size_t>(c + 1) / chunks;
    try {
      body(c, begin, end);
    } catch (...) {
      errors[static_cast<std::size_t>(c)] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(chunks) - 1);
  for (int c = 1; c < chunks; ++c) workers.emplace_back(run, c);
  run(0);
  for (auto& w : workers) w.join();
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

// Calls body(task) for tasks 0 .. tasks - 1 spread over `threads` threads as parallel_chunks
// does. A task that throws sets `stop` first, so the others (which poll it) end soon too; the
// exception is rethrown after all have ended.
template <typename Body>
void parallel_tasks(int tasks, int threads, std::atomic<bool>& stop, Body&& body) {
  parallel_chunks(static_cast<std::size_t>(tasks), threads,
                  [&](int, std::size_t begin, std::size_t end) {
                    for (std::size_t t = begin; t < end; ++t) {
                      try {
                        body(static_cast<int>(t));
                      } catch (...) {
                        stop = true;
                        throw;
                      }
                    }
                  });
}

}  // namespace scribble::detail
