#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (tests/fuzz/CMakeLists.txt) and runs each for
# SECONDS (default 60), one at a time. Every input under tests/fuzz/regressions/TARGET/ runs
# first; then the target fuzzes from its seed corpus (tests/fuzz/corpus/TARGET/), saving new
# inputs under build-fuzz/corpus/TARGET/ and any crash under build-fuzz/artifacts/. Exits
# non-zero on any crash, leak, timeout, out-of-memory or sanitizer report.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz.sh 600 scene expr
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
(($# > 0)) && shift
build=${RAYCAST_FUZZ_BUILD:-build-fuzz}

CXX=${CXX_FUZZ:-clang++} cmake -S tests/fuzz -B "$build" -G Ninja >/dev/null
cmake --build "$build" -j2
if (($# > 0)); then targets=("$@"); else read -ra targets <"$build/targets.txt"; fi

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p "$build/artifacts"
for target in "${targets[@]}"; do
  fuzzer="$build/fuzz_$target"
  regressions=(tests/fuzz/regressions/"$target"/*)
  if [[ -e ${regressions[0]} ]]; then
    echo "== $target: ${#regressions[@]} regression inputs"
    "$fuzzer" -timeout=10 -rss_limit_mb=2048 "${regressions[@]}" >"$build/fuzz_$target.regressions.log" 2>&1 ||
      { tail -n 60 "$build/fuzz_$target.regressions.log"; exit 1; }
  fi
  echo "== $target: fuzzing for ${seconds}s"
  mkdir -p "$build/corpus/$target"
  "$fuzzer" "$build/corpus/$target" "tests/fuzz/corpus/$target" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    >"$build/fuzz_$target.log" 2>&1 || { tail -n 80 "$build/fuzz_$target.log"; exit 1; }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$build/fuzz_$target.log" || true
done
