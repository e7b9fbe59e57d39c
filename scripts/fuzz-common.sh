# What scripts/fuzz.sh (the gate) and scripts/fuzz-explore.sh share: the build, the target list,
# the regression inputs and the limits every run has. Sourced, not run.
build=${RAYCAST_FUZZ_BUILD:-build-fuzz}
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# An input slower than 10 s or using more than 2 GiB is a finding too. The time is wall-clock
# time: on a machine busy with other work (a fuzzer run under nice), RAYCAST_FUZZ_TIMEOUT=60
# keeps a starved process from being reported as a slow input.
fuzz_flags=(-timeout="${RAYCAST_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1)

build_fuzz_targets() {
  CXX=${CXX_FUZZ:-clang++} cmake -S tests/fuzz -B "$build" -G Ninja >/dev/null
  cmake --build "$build" -j2
  mkdir -p "$build/artifacts"
}

# targets=(the arguments, or every target the fuzz build has)
select_targets() {
  if (($# > 0)); then targets=("$@"); else read -ra targets <"$build/targets.txt"; fi
}

run_regressions() {
  local target=$1 regressions=(tests/fuzz/regressions/"$1"/*)
  [[ -e ${regressions[0]} ]] || return 0
  echo "== $target: ${#regressions[@]} regression inputs"
  "$build/fuzz_$target" "${fuzz_flags[@]}" "${regressions[@]}" >"$build/fuzz_$target.regressions.log" 2>&1 ||
    { tail -n 60 "$build/fuzz_$target.regressions.log"; return 1; }
}
