// Process-wide allocator settings for programs that run large jobs (the CLI, the studio
// server, the benchmarks). The library itself never changes them: call this from main().
#pragma once

namespace scribble {

// Makes the C library keep freed memory for reuse instead of handing it back to the kernel.
// Every stippling iteration builds the power diagram of all points and frees it again; glibc
// returns such blocks to the kernel at once (those above 32 MiB are mmap'ed, and the heap is
// trimmed from 128 KiB up), so each new diagram is faulted in again page by page: at 10^6
// points that was ~40 % of the stippling's wall time (docs/pipeline.md, "Freed memory kept for
// reuse"). The price: the peak resident memory of such a job ~15 % higher, and it stays with
// the process after the job. Returns false (and changes nothing) where the C library is not glibc.
bool keep_freed_memory();

}  // namespace scribble
