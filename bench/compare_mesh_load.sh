#!/usr/bin/env bash
# Loading a mesh scene, whole process: two raycast commands (say the build before a change and
# the one after) alternate on one scene, RUNS times each, and the medians of each are printed with
# their ratio, old over new: the time to the first ray (the --stats lines before `render`: the
# parse, the mesh BVH build and the scene BVH build), the wall clock and CPU time of the whole
# process and its peak memory (/usr/bin/time). The picture is 320x180: only the load is measured.
#   bench/compare_mesh_load.sh OLD_RAYCAST NEW_RAYCAST SCENE [RUNS] [THREADS]
# A large OBJ to load: scripts/make_big_obj.py (docs/speed.md, "Big meshes").
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,8p' "$0"; exit 2; }
old=$1 new=$2 scene=$3 runs=${4:-5} threads=${5:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

# One run: "first-ray-ms wall-s cpu-s peak-MiB". The --stats lines before `render` are, in this
# build, parse / mesh / scene, and before it scene (the load) / build (every BVH).
measure() {
  /usr/bin/time -f 'TIME %e %U %S %M' -o "$out/time" "$1" render "$scene" -o "$out/picture.png" \
    --width 320 --height 180 --threads "$threads" --stats --quiet > "$out/stats"
  local first
  first=$(awk '$1 == "render" { exit } $3 == "ms" { sum += $2 } END { print sum }' "$out/stats")
  awk -v first="$first" '$1 == "TIME" { print first, $2, $3 + $4, $5 / 1024 }' "$out/time"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
: > "$out/old"
: > "$out/new"
for _ in $(seq "$runs"); do  # alternating, so that a change in the load falls on both alike
  measure "$old" >> "$out/old"
  measure "$new" >> "$out/new"
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-22s %12s %12s %8s   (medians of %d runs, %d threads)\n' "" old new old/new "$runs" "$threads"
column=1
for what in "to the first ray, ms" "wall clock, s" "CPU, s" "peak memory, MiB"; do
  o=$(cut -d' ' -f$column "$out/old" | median)
  n=$(cut -d' ' -f$column "$out/new" | median)
  printf '%-22s %12.2f %12.2f %7.2fx   old %s / new %s\n' "$what" "$o" "$n" "$(echo "$o / $n" | bc -l)" \
    "$(cut -d' ' -f$column "$out/old" | sort -g | tr '\n' ' ' | sed 's/ $//')" \
    "$(cut -d' ' -f$column "$out/new" | sort -g | tr '\n' ' ' | sed 's/ $//')"
  column=$((column + 1))
done
