#!/usr/bin/env bash
# Times two raycast binaries on the same scenes in one session, runs alternating, whole process at
# 1920x1080 with 2 threads, and prints per scene the median wall and CPU (user + sys) seconds of
# each, the CPU ratio old / new, the quiet-machine estimate (CPU / 2 threads), the load average
# and whether the two pictures are byte-identical (else how many 8-bit values differ, and by
# at most how much). On a machine shared with other work the CPU times are the figures to
# compare: wall times follow the load.
#   bench/compare_builds.sh OLD_RAYCAST NEW_RAYCAST [RUNS] [SCENE...]
# With no SCENE: the 10,000-atom dense cluster of issue 14 (bench/povray/make_cluster.py --dense
# 0.6 1.0 0.6 1: sigma 0.6 to 1.0, T = 0.6), written to a temporary file. Needs python3 and
# ImageMagick's `compare` (for pictures that differ).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=$1 new=$2 runs=${3:-5}
shift $(( $# < 3 ? $# : 3 ))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then
  python3 "$root/bench/povray/make_cluster.py" --dense 0.6 1.0 0.6 1 --out "$out/dense-10000.scene" 10000
  scenes=("$out/dense-10000.scene")
fi

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
# Appends "wall cpu" of one whole-process run to $3.
run() {
  /usr/bin/time -f '%e %U %S' -o "$out/t" "$1" render "$2" --width 1920 --height 1080 --threads 2 --quiet -o "$4" \
    >/dev/null 2>&1
  awk '{ printf "%s %.3f\n", $1, $2 + $3 }' "$out/t" >> "$3"
}

printf '%-22s %9s %9s %9s %9s %9s %9s %6s  %s\n' scene wall_old wall_new cpu_old cpu_new ratio quiet_new load picture
for scene in "${scenes[@]}"; do
  name=$(basename "$scene" .scene)
  : > "$out/old" ; : > "$out/new"
  for _ in $(seq "$runs"); do
    run "$old" "$scene" "$out/old" "$out/old.png"
    run "$new" "$scene" "$out/new" "$out/new.png"
  done
  wo=$(cut -d' ' -f1 "$out/old" | median) wn=$(cut -d' ' -f1 "$out/new" | median)
  co=$(cut -d' ' -f2 "$out/old" | median) cn=$(cut -d' ' -f2 "$out/new" | median)
  load=$(cut -d' ' -f1 /proc/loadavg)
  if cmp -s "$out/old.png" "$out/new.png"; then
    picture=byte-identical
  else
    differing=$(compare -metric AE "$out/old.png" "$out/new.png" null: 2>&1 || true)
    largest=$(compare -metric PAE "$out/old.png" "$out/new.png" null: 2>&1 || true)
    picture="$differing pixels differ, largest difference $largest (of 65535)"
  fi
  printf '%-22s %9.3f %9.3f %9.3f %9.3f %8.2fx %9.3f %6s  %s\n' "$name" "$wo" "$wn" "$co" "$cn" \
    "$(echo "$co / $cn" | bc -l)" "$(echo "$cn / 2" | bc -l)" "$load" "$picture"
done
