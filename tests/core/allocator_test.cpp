// keep_freed_memory(): a big block freed and allocated again is not faulted in again.
#include "scribble/allocator.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace {

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// Seen by the compiler as escaping, so the block below is really allocated and filled.
char* volatile escaped = nullptr;

// Page faults of allocating, filling and freeing `bytes`.
long faults_of_a_block(std::size_t bytes) {
  const long before = minor_faults();
  escaped = static_cast<char*>(std::malloc(bytes));
  if (escaped == nullptr) return -1;
  std::memset(escaped, 1, bytes);
  std::free(escaped);
  return minor_faults() - before;
}

TEST(Allocator, KeepFreedMemoryReusesABigBlockWithoutFaults) {
  if (!scribble::keep_freed_memory()) {
    GTEST_SKIP() << "not glibc's allocator (or a sanitizer's): nothing to keep";
  }
  constexpr std::size_t kBytes = 64u << 20;  // above glibc's largest mmap threshold (32 MiB)
  constexpr long kPages = static_cast<long>(kBytes / 4096);
  ASSERT_GE(faults_of_a_block(kBytes), 0);  // the heap grows once
  // Freed with glibc's defaults it would be unmapped and each of its pages faulted in again.
  EXPECT_LT(faults_of_a_block(kBytes), kPages / 10);
}

}  // namespace
