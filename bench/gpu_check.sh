#!/usr/bin/env bash
# The first figures on real hardware, in one command: builds its own build
# directory, then on the egl-device backend (EGL_EXT_platform_device: a GPU
# without a display) runs the quick bench and the stability suite's GPU
# tests, and writes both beside the llvmpipe results:
#
#   bench/results/gpu/<renderer>/summary.md, summary.csv, *.png   the quick bench
#   bench/results/gpu/<renderer>/stability.txt                    GpuStability/* on egl-device
#   bench/results/gpu/<renderer>/device.txt                       renderer, GL version, commit, date
#
# <renderer> is GL_RENDERER made a folder name ("nvidia-h100-pcie-..."). On a
# machine without a GPU the EGL device is Mesa's software one (llvmpipe): the
# script still runs, and says so; those are not GPU figures.
#
#   bench/gpu_check.sh [BUILD_DIR]        (default: build-gpu, beside build/)
set -euo pipefail
cd "$(dirname "$0")/.."

build=${1:-build-gpu}
backend=egl-device

echo "== configuring and building in $build"
mkdir -p "$build"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLC_BUILD_EXAMPLES=OFF > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
nice cmake --build "$build" -j"$(nproc)" --target speed_accuracy stability_tests

# Which device egl-device starts (the first that starts: a GPU where the EGL
# vendor lists one first); the results folder is named by it.
renderer=$("$build/bench/speed_accuracy" --backend "$backend" --print-renderer) || {
  echo "gpu_check: the $backend backend does not start here" >&2
  exit 1
}
slug=$(printf '%s' "$renderer" | tr '[:upper:]' '[:lower:]' | sed -E 's/[^a-z0-9]+/-/g; s/^-+//; s/-+$//' | cut -c1-60)
out=bench/results/gpu/$slug
software=0
case $renderer in llvmpipe* | softpipe* | *[Ss]oftware*) software=1 ;; esac
echo "== device: $renderer ($backend) -> $out"
mkdir -p "$out"

echo "== quick bench"
"$build/bench/speed_accuracy" --quick --backend "$backend" --out "$out"

echo "== stability tests on $backend"
# CI=true: a backend that cannot start fails the test instead of skipping it.
status=0
CI=true LC_TEST_BACKENDS=$backend "$build/tests/stability_tests" --gtest_filter='*GpuStability*' \
  > "$out/stability.txt" 2>&1 || status=$?
tail -n 3 "$out/stability.txt"

{
  echo "renderer: $renderer"
  grep -m1 '^- backend:' "$out/summary.md" | sed 's/^- //'
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (with local changes)')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "command: bench/gpu_check.sh"
  ((software)) && echo "note: a software EGL device, not a GPU: these figures are llvmpipe's, not hardware's"
  echo "stability tests: $([[ $status -eq 0 ]] && echo passed || echo "FAILED (exit $status)")"
} > "$out/device.txt"

echo "== measured on: $renderer ($backend); results in $out"
((software)) && echo "gpu_check: $renderer is a software device; these are not GPU figures" >&2
exit $status
