#!/usr/bin/env bash
# Renders each scene with raycast and with its POV-Ray 3.7 twin (bench/povray/NAME.pov) at the
# same size and threads, both linear (POV-Ray File_Gamma=1.0, raycast --encoding linear), one
# sample per pixel (or the count a twin names in a line `// raycast-spp: N`, for a lens whose
# POV-Ray twin takes N blur samples), and prints the picture difference (PSNR) and the whole-process times
# (median of RUNS alternating runs, image encoding included) with their ratio.
#   bench/compare_povray.sh [BUILD_DIR] [RUNS] [NAME...]   needs: povray, imagemagick (compare)
# NAMEs pick twins (notes-example, gallery, ...); the default is every bench/povray/*.pov (the
# 10,000-atom cluster takes POV-Ray minutes).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
runs=${2:-5}
shift $(( $# < 2 ? $# : 2 ))
twins=()
for name in "$@"; do twins+=("$root/bench/povray/$name.pov"); done
[ ${#twins[@]} -gt 0 ] || twins=("$root"/bench/povray/*.pov)
width=1920 height=1080 threads=2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }

printf '%-16s %10s %12s %12s %8s\n' scene PSNR_dB raycast_s povray_s speedup
for pov in "${twins[@]}"; do
  name=$(basename "$pov" .pov)
  scene="$root/scenes/$name.scene"
  spp=$(sed -n 's|^// raycast-spp: *\([0-9]*\).*|\1|p' "$pov")
  rc=( "$build/raycast" render "$scene" -o "$out/$name-raycast.png" --width $width --height $height
       --spp "${spp:-1}" --threads $threads --encoding linear --quiet )
  pv=( povray "+I$pov" "+L$root/bench/povray" "+O$out/$name-povray.png" +W$width +H$height -D -GA +WT$threads File_Gamma=1.0 -A )
  # Runs alternate, so that a change in the machine's load falls on both renderers alike.
  : > "$out/times"
  for _ in $(seq "$runs"); do echo "$(seconds "${rc[@]}") $(seconds "${pv[@]}")" >> "$out/times"; done
  r=$(cut -d' ' -f1 "$out/times" | median)
  p=$(cut -d' ' -f2 "$out/times" | median)
  db=$(compare -metric PSNR "$out/$name-raycast.png" "$out/$name-povray.png" null: 2>&1 || true)
  printf '%-16s %10s %12.3f %12.3f %7.1fx\n' "$name" "$db" "$r" "$p" "$(echo "$p / $r" | bc -l)"
done
