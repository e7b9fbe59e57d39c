#!/usr/bin/env bash
# Exploratory fuzzing (docs/reliability.md): each target for SECONDS (default 600) with a random
# seed, from the seed corpus and the inputs earlier runs kept under build-fuzz/corpus/TARGET/.
# Run it before a stop, at least ten minutes per target in each round of work on a loader or the
# parser. A finding is written to build-fuzz/artifacts/TARGET-*: fix it, then keep the input as
# tests/fuzz/regressions/TARGET/NAME so that the gate (scripts/fuzz.sh) checks it from then on.
#
#   scripts/fuzz-explore.sh [SECONDS] [TARGET...]      e.g. scripts/fuzz-explore.sh 1800 ply obj
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/fuzz-common.sh
seconds=${1:-600}
(($# > 0)) && shift

build_fuzz_targets
select_targets "$@"
for target in "${targets[@]}"; do
  run_regressions "$target"
  echo "== $target: fuzzing for ${seconds}s"
  mkdir -p "$build/corpus/$target"
  "$build/fuzz_$target" "$build/corpus/$target" "tests/fuzz/corpus/$target" -max_total_time="$seconds" \
    "${fuzz_flags[@]}" -artifact_prefix="$build/artifacts/$target-" >"$build/fuzz_$target.log" 2>&1 ||
    { tail -n 80 "$build/fuzz_$target.log"; exit 1; }
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$build/fuzz_$target.log" || true
done
