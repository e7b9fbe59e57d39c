#!/usr/bin/env bash
# Parse, build and trace figures for 10^3 to 10^7 spheres (issue 20): one
# `Sphere { Center = x, y, z; Radius = r; }` a line (about 70 bytes), the centres uniform in a unit
# cube seen face on, the radius 0.6 / sqrt(n), so that the spheres' projected area (and so the
# share of rays that hit) stays the same at every n and the cost per ray shows the BVH's growth.
# Each scene is rendered RUNS times by `raycast render --stats` (1920 x 1080, 1 spp, 2 threads),
# and the medians are printed: parse MB/s and the scene BVH's build (wall), Mrays/s over the
# render's wall time (--stats' rays line: every primary sample, cast or skipped, and every shadow
# ray), the rays cast, the process's CPU time (user + sys), the render's CPU time
# (the process's less that of the same scene at 16 x 16, which parses and builds the same) and
# the rays per second of it (what a loaded machine's wall time does not blur), and the peak memory.
#   bench/sphere_scaling.sh [BUILD_DIR] [RUNS] [N...]    (default N: 1000 10000 100000 1000000 10000000)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
runs=${2:-3}
shift $(( $# < 2 ? $# : 2 ))
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(1000 10000 100000 1000000 10000000)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }

printf '%10s %9s %10s %8s %10s %9s %10s %8s %12s %14s %8s\n' spheres MB parse_ms MB/s build_ms Mrays/s rays cpu_s render_cpu_s Mrays/render_s peak_MB
for n in "${counts[@]}"; do
  scene="$out/spheres-$n.scene"
  awk -v n="$n" 'BEGIN {
    srand(20); r = 0.6 / sqrt(n)
    print "Image  { Width = 1920; Height = 1080; Background = 0.05, 0.07, 0.15; }"
    print "Camera { Position = 0.5, 0.5, -2.2; LookAt = 0.5, 0.5, 0.5; FieldOfView = 30; }"
    print "Light  { Position = -2, 4, -3; Intensity = 1, 1, 1; }"
    print "Material { Id = 0; Diffuse = 0.8, 0.6, 0.3; }"
    for (i = 0; i < n; ++i)
      printf "Sphere { Center = %.6f, %.6f, %.6f; Radius = %.6f; Material.Id = 0; }\n", rand(), rand(), rand(), r
  }' > "$scene"
  mb=$(echo "$(stat -c %s "$scene") / 1000000" | bc -l)
  : > "$out/figures"
  for _ in $(seq "$runs"); do
    /usr/bin/time -f '%U %S %M' -o "$out/time" "$build/raycast" render "$scene" -o "$out/p.png" --threads 2 -q --stats > "$out/stats"
    parse=$(awk '$1 == "parse" { print $2 }' "$out/stats")
    build_ms=$(awk '$1 == "scene" { print $2 }' "$out/stats")
    mrays=$(awk '$1 == "rays" { print $3 }' "$out/stats")
    rays=$(awk '$1 == "cast" { print $2 }' "$out/stats")
    read -r user sys peak < "$out/time"
    /usr/bin/time -f '%U %S' -o "$out/time16" "$build/raycast" render "$scene" -o "$out/p16.png" --threads 2 -q -W 16 -H 16
    read -r user16 sys16 < "$out/time16"
    echo "$parse $build_ms $mrays $(echo "$user + $sys" | bc -l) $((peak / 1024)) $rays $(echo "$user + $sys - $user16 - $sys16" | bc -l)" >> "$out/figures"
  done
  col() { cut -d' ' -f"$1" "$out/figures" | median; }
  p=$(col 1)
  render=$(col 7)
  printf '%10d %9.1f %10.1f %8.1f %10.1f %9.2f %10d %8.2f %12.2f %14.2f %8d\n' "$n" "$mb" "$p" "$(echo "$mb * 1000 / $p" | bc -l)" \
    "$(col 2)" "$(col 3)" "$(col 6)" "$(col 4)" "$render" "$(echo "$(col 6) / $render / 1000000" | bc -l)" "$(col 5)"
  rm -f "$scene"
done
