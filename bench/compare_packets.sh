#!/usr/bin/env bash
# Ray packets against single rays on the same scenes, in one run: renders each scene with
# raycast's packets (the default) and with --no-packets, RUNS times alternating, at 1920x1080 on
# 2 threads, and prints the medians of the process's CPU seconds (user + system), of its wall
# seconds and of the render's Mrays/s (--stats: every primary sample and every other ray over the render's wall time, which a loaded
# machine swamps), with the CPU-time ratio single / packets.
# Also checks that the two pictures are the same bytes.
#   bench/compare_packets.sh [BUILD_DIR] [RUNS] [SCENE...]   (default: scenes/notes-style.scene)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
runs=${2:-5}
shift $(( $# < 2 ? $# : 2 ))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("$root/scenes/notes-style.scene")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
# One render: appends "cpu wall mrays" to $out/$2.
run() {
  local mode=$1 tag=$2 scene=$3
  /usr/bin/time -f '%U %S %e' -o "$out/time" "$build/raycast" render "$scene" -o "$out/$tag.png" --width 1920 \
    --height 1080 --threads 2 --stats $mode > "$out/stats"  # --stats prints on standard output
  local mrays
  mrays=$(awk '$1 == "rays" { print $3 }' "$out/stats")
  awk -v m="$mrays" '{ print $1 + $2, $3, m }' "$out/time" >> "$out/$tag"
}

printf '%-20s %8s %8s %8s %8s %8s %8s %8s  %s\n' scene cpu_pk cpu_1 wall_pk wall_1 Mray_pk Mray_1 cpu_1/pk picture
for scene in "${scenes[@]}"; do
  : > "$out/packets"; : > "$out/single"
  for _ in $(seq "$runs"); do
    run "" packets "$scene"
    run --no-packets single "$scene"
  done
  col() { cut -d' ' -f"$1" "$out/$2" | median; }
  same=$(cmp -s "$out/packets.png" "$out/single.png" && echo same || echo DIFFERENT)
  printf '%-20s %8.3f %8.3f %8.3f %8.3f %8.2f %8.2f %7.2fx  %s\n' "$(basename "$scene" .scene)" \
    "$(col 1 packets)" "$(col 1 single)" "$(col 2 packets)" "$(col 2 single)" "$(col 3 packets)" "$(col 3 single)" \
    "$(echo "$(col 1 single) / $(col 1 packets)" | bc -l)" "$same"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
