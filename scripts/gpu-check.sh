#!/usr/bin/env bash
# The GPU renderer on whatever GL device this machine has (docs/gpu.md, "Checking a GPU"): builds,
# reports the EGL devices it finds, runs the GPU tests, then the GPU benchmark, and prints one
# table. What to run when a machine with a real GPU is at hand; bounded to 8 minutes. Needs what
# scripts/install-deps.sh installs (the build's libraries, libepoxy, EGL, and xvfb for the viewer's
# test); a machine without xvfb-run skips the viewer.
#
#   bash scripts/gpu-check.sh [BUILD_DIR]       (default build-gpu-check)
#
# Headless EGL on NVIDIA's driver goes through libglvnd, which needs NVIDIA's EGL vendor library
# (10_nvidia.json): when the driver is there but glvnd's folders lack it, the script looks for it
# where containers put it and says what it used.
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-gpu-check}
deadline=$((SECONDS + 470))  # 8 minutes, less a margin for the report
left() { echo $((deadline - SECONDS > 10 ? deadline - SECONDS : 10)); }
log=$(mktemp -d)

echo "== raycast GPU check: $(uname -m), $(nproc) cores"
if command -v nvidia-smi >/dev/null; then
  nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | sed 's/^/   nvidia-smi: /'
  if ! ls /usr/share/glvnd/egl_vendor.d/*nvidia*.json /etc/glvnd/egl_vendor.d/*nvidia*.json >/dev/null 2>&1; then
    for f in /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json /usr/lib/x86_64-linux-gnu/nvidia/10_nvidia.json; do
      if [[ -f $f ]]; then
        export __EGL_VENDOR_LIBRARY_FILENAMES=$f
        echo "   NVIDIA's EGL vendor library is outside glvnd's folders: using $f"
        break
      fi
    done
    [[ -n ${__EGL_VENDOR_LIBRARY_FILENAMES:-} ]] || echo "   no NVIDIA EGL vendor library (10_nvidia.json) found: EGL will not see the GPU"
  fi
fi

echo "== build ($build)"
if ! { cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$log/configure" 2>&1 &&
       timeout "$(left)" cmake --build "$build" -j"$(nproc)" --target raycast_tests raycast_gpu_bench raycast_cli >"$log/build" 2>&1; }; then
  tail -20 "$log/configure" "$log/build" 2>/dev/null
  echo "build failed"
  exit 1
fi
if [[ ! -x $build/bench/raycast_gpu_bench ]]; then
  echo "the GPU renderer was not built (libepoxy with EGL missing: bash scripts/install-deps.sh)"
  exit 1
fi

echo "== EGL devices (hardware first; RAYCAST_EGL_DEVICE=N picks one)"
"$build/bench/raycast_gpu_bench" --devices 2>&1 | sed 's/^/   /'
software=0
"$build/bench/raycast_gpu_bench" --devices 2>/dev/null | grep -q '^chosen: .*software' && software=1

echo "== GPU tests"
timeout "$(left)" "$build/tests/raycast_tests" --gtest_filter='*Gpu*:Cli.Gpu*:Cli.NoGl*:Cli.Device*:-*ViewCliOn*' --gtest_brief=1 >"$log/tests" 2>&1
tests=$?
grep -E '^\[  (PASSED|FAILED)  \]|FAILED ' "$log/tests" | sed 's/^/   /'
[[ $tests -eq 0 ]] || { echo "   (the log: $log/tests)"; }

# The viewer's window tests on the GPU device need an X server: Xvfb's GLX context is Mesa's, or
# NVIDIA's with __GLX_VENDOR_LIBRARY_NAME=nvidia where the driver's GLX library is installed.
echo "== viewer on the GPU (Xvfb)"
viewer=skipped
if command -v xvfb-run >/dev/null; then
  if command -v nvidia-smi >/dev/null && ls /usr/lib/x86_64-linux-gnu/libGLX_nvidia.so.0 >/dev/null 2>&1; then
    export __GLX_VENDOR_LIBRARY_NAME=nvidia
  fi
  timeout "$(left)" xvfb-run -a -s "-screen 0 1280x1024x24" "$build/tests/raycast_tests" --gtest_filter='*ViewCliOn*/gpu' \
    --gtest_brief=1 >"$log/viewer" 2>&1
  if [[ $? -eq 0 ]]; then viewer=passed; else viewer=FAILED; echo "   (the log: $log/viewer)"; fi
  grep -E '^\[  (PASSED|FAILED)  \]|FAILED ' "$log/viewer" | sed 's/^/   /'
else
  echo "   no xvfb-run: skipped"
fi

echo "== GPU benchmark"
if [[ $software -eq 1 ]]; then
  size=480x270
  echo "   a software device: frames of $size, not the bar's 1920x1080"
else
  size=1920x1080
fi
timeout "$(left)" "$build/bench/raycast_gpu_bench" --size "$size" --gpu-frames 30 --cpu-frames 3 2>&1 | tee "$log/bench"
bench=${PIPESTATUS[0]}
[[ $bench -eq 0 ]] || echo "   the benchmark stopped (status $bench; 124: the 8-minute bound)"

echo "== summary"
printf '%-10s %s\n' device "$("$build/bench/raycast_gpu_bench" --devices 2>/dev/null | sed -n 's/^chosen: //p')" \
  tests "$([[ $tests -eq 0 ]] && echo passed || echo FAILED)" viewer "$viewer" \
  benchmark "$([[ $bench -eq 0 ]] && echo "complete, $size (the table above; 'met' judged at 1920x1080 only)" || echo incomplete)" \
  time "$SECONDS s"
[[ $tests -eq 0 && $bench -eq 0 && $viewer != FAILED ]]
