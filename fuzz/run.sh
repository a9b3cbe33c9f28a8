#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang 14, ASan + UBSan) and runs each for SECONDS seconds
# (default 30) on its seed corpus. Usage: fuzz/run.sh [SECONDS] [HARNESS...]
# A crash leaves its input in build/fuzz/artifacts/; add it as a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
harnesses=("$@")
if ((${#harnesses[@]} == 0)); then harnesses=(image points tsplib svg write); fi
cmake --preset fuzz >/dev/null
targets=(fuzz_make_seeds)
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build --preset fuzz --target "${targets[@]}"
work=build/fuzz/corpus
mkdir -p "$work" build/fuzz/artifacts
build/fuzz/fuzz/fuzz_make_seeds build/fuzz/seeds
for h in "${harnesses[@]}"; do
  mkdir -p "$work/$h"
  echo "== fuzz_$h for ${seconds} s"
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    build/fuzz/fuzz/fuzz_"$h" "$work/$h" "build/fuzz/seeds/$h" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix=build/fuzz/artifacts/"$h"- 2>&1 | grep -E "stat::number_of_executed_units|ERROR|SUMMARY|Done" || true
  if ls build/fuzz/artifacts/"$h"-* >/dev/null 2>&1; then
    echo "fuzz_$h: found crashing inputs in build/fuzz/artifacts/" >&2
    exit 1
  fi
done
