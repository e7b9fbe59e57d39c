#!/usr/bin/env bash
# The fuzzing gate CI runs (.ci/run; docs/reliability.md): builds the libFuzzer targets with clang
# (tests/fuzz/CMakeLists.txt), runs every input kept under tests/fuzz/regressions/TARGET/, then
# fuzzes each target for a fixed number of runs from a fixed seed, starting from the committed
# seed corpus (tests/fuzz/corpus/TARGET/) and nothing else. The same commit therefore gives the
# same inputs on every machine: a red gate fails on the code under test, and the line it prints
# reproduces it. Exits non-zero on any crash, leak, timeout, out-of-memory or sanitizer report.
#
#   scripts/fuzz.sh [TARGET...]               e.g. scripts/fuzz.sh ply obj
#
# Longer, exploratory fuzzing with random seeds and a corpus kept between runs is
# scripts/fuzz-explore.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fuzz-common.sh

# Runs per target: about half a minute each on one core of the 2-core CI machine.
declare -A runs=([scene]=60000 [expr]=150000 [obj]=15000 [ply]=25000 [off]=8000 [xyz]=120000 [pdb]=50000 [mmcif]=50000)
seed=${RAYCAST_FUZZ_SEED:-1}

build_fuzz_targets
select_targets "$@"
for target in "${targets[@]}"; do
  run_regressions "$target"
  n=${runs[$target]:-20000}
  # A fresh output folder first: libFuzzer adds the inputs it finds there, never to the seeds.
  out="$build/gate/$target"
  rm -rf "$out" && mkdir -p "$out"
  echo "== $target: $n runs from seed $seed"
  "$build/fuzz_$target" "$out" "tests/fuzz/corpus/$target" -seed="$seed" -runs="$n" -reload=0 \
    "${fuzz_flags[@]}" -artifact_prefix="$build/artifacts/$target-" >"$build/fuzz_$target.gate.log" 2>&1 || {
    tail -n 80 "$build/fuzz_$target.gate.log"
    echo "fuzz gate failed; reproduce with: scripts/fuzz.sh $target (seed $seed, $n runs)" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build/fuzz_$target.gate.log" || true
done
