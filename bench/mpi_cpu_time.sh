#!/usr/bin/env bash
# CPU and wall time of one render in one process (1 and 2 threads) and under `mpirun -np 2`
# (1 thread a rank), alternating, with every picture compared byte for byte (docs/cluster.md).
#   bash bench/mpi_cpu_time.sh build/raycast scenes/gallery.scene 5 -W 960 -H 540 -s 16
# Prints per run: the render line of --stats, then wall:user:system seconds of each process.
set -euo pipefail
raycast=$1 scene=$2 runs=$3
shift 3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none)
timed=(/usr/bin/time -f %e:%U:%S)
measure() {  # label, then the command
  local label=$1
  shift
  echo -n "$label "
  "$@" 2>&1 | grep -E "^render |^[0-9.]+:[0-9.]+:[0-9.]+$" | tr '\n' ' '
  echo
}
for run in $(seq "$runs"); do
  echo "run $run, load $(cut -d' ' -f1 /proc/loadavg)"
  measure "1 thread " "${timed[@]}" "$raycast" render "$scene" "$@" -t 1 -q --stats -o "$out/t1.png"
  measure "2 threads" "${timed[@]}" "$raycast" render "$scene" "$@" -t 2 -q --stats -o "$out/t2.png"
  measure "2 ranks  " "${mpi[@]}" -np 2 "${timed[@]}" "$raycast" render "$scene" "$@" -t 1 -q --stats -o "$out/np2.png"
  cmp "$out/t1.png" "$out/t2.png" && cmp "$out/t1.png" "$out/np2.png" || echo "the pictures differ"
done
