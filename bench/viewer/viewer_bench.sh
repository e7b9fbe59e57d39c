#!/usr/bin/env bash
# The viewer's bar (issue 5): the notes' example at 640x360 refreshes at 30 fps or more while
# orbiting, and the full-quality still arrives within a second of releasing the mouse. Both are
# the viewer's own statistics, printed by its replay (bench/viewer/orbit.replay) under Xvfb.
#
#   bench/viewer/viewer_bench.sh [BUILD_DIR] [extra raycast view options]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
shift || true
timeout 120 xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/raycast" view "$root/scenes/notes-example.scene" --width 640 --height 360 \
  --replay "$here/orbit.replay" --stats "$@"
