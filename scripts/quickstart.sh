#!/usr/bin/env bash
# The README's Quick start, for a fresh Debian 12 machine:
#   scripts/quickstart.sh demo   install what is missing, build, run the main job
#                                (the chess room, offscreen, into out/chess_room/)
#   scripts/quickstart.sh test   install what is missing, check the format,
#                                build with -Werror, run every test, build and
#                                run tests/consumer three ways, then a
#                                clang build of the core, one under ASan + UBSan,
#                                the module alone, the cross check
#                                (scripts/cross_check.sh: aarch64 built and run
#                                under qemu, armhf, clang + libc++), and the
#                                KTX and image fuzzers
# Packages already installed are left alone, so running it again costs only
# the incremental build.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-}
if [[ $mode != demo && $mode != test ]]; then
  echo "usage: $0 demo|test" >&2
  exit 2
fi

packages=(cmake g++ make pkg-config binutils
          libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
          libglm-dev libstb-dev libgtest-dev libembree-dev glslang-tools spirv-tools libastcenc-dev clang libclang-rt-14-dev
          libtinygltf-dev  # tools/gltf_scene (configured with the examples, so the demo's build needs it too)
          clang-format  # scripts/check_format.sh
          python3-matplotlib  # bench/plot_results.py draws the bench plots
          libsdl2-dev xvfb xauth)  # the chess room's viewer, and a display for its test (xvfb-run)
# The glTF scene tool's tests load its glTF 2.0 samples (skipped without them).
if [[ $mode == test ]]; then packages+=(assimp-testmodels); fi
scripts/install_packages.sh "${packages[@]}"

jobs=$(nproc)
build() {  # build DIR "TARGET..." [cmake options...]
  local dir=$1 targets=$2
  shift 2
  echo "== building $targets in $dir"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
  # shellcheck disable=SC2086  # one word per target
  cmake --build "$dir" -j "$jobs" --target $targets
}

if [[ $mode == demo ]]; then
  build build chess_room
  ./build/examples/chess_room --out out/chess_room
else
  # The format check first: it takes seconds. LC_SKIP_FORMAT_CHECK=1 skips
  # it for a local run only; CI never sets it.
  if [[ ${LC_SKIP_FORMAT_CHECK:-0} == 1 ]]; then
    echo "== format check SKIPPED (LC_SKIP_FORMAT_CHECK=1)"
  else
    echo "== checking the format"
    scripts/check_format.sh
  fi
  # The main build treats every warning in the project's own code as an error.
  build build all -DLC_WERROR=ON
  ctest --test-dir build --output-on-failure -j "$jobs"
  # The package as a C-only host takes it: installed + find_package,
  # installed + pkg-config (and the README's snippet), add_subdirectory.
  tests/consumer/run.sh build
  # The core again with clang, warnings as errors: the module, the platform
  # library, the C99 consumer, unit_tests and variant_tests (a minute or two
  # on 2 cores). Debug: the point is clang's diagnostics, not its optimiser.
  build build-clang "localcube localcube_platform c99_consumer unit_tests variant_tests" \
    -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLC_WERROR=ON \
    -DLC_BUILD_EXAMPLES=OFF
  ./build-clang/tests/c99_consumer
  ./build-clang/tests/unit_tests
  # Less the glslangValidator runs (EveryVariant/*): they test the shader
  # text, not the compiler, and the main build's ctest runs them.
  ./build-clang/tests/variant_tests --gtest_filter='-EveryVariant/*'
  # The same suite with AddressSanitizer + UndefinedBehaviorSanitizer, and
  # LeakSanitizer on every test. Leaks inside Mesa's own libraries are not
  # ours to fix; see tests/lsan.supp. LeakSanitizer scans no thread-local
  # storage (use_tls=0): at the exit of many tests its tracer read a garbage
  # entry of the dynamic TLS vector that the dlopen'd GL and Embree
  # libraries leave, and crashed ("Tracer caught signal 11"; with its
  # verbosity on, "DTLS 12 at 0x1013-..."). Scanning less can only report
  # more: the blocks glibc's loader keeps in TLS alone are suppressed by name.
  build build-asan all -DLC_SANITIZE=ON -DLC_BUILD_EXAMPLES=OFF
  export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0:use_tls=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # Less the glslangValidator runs, as for clang: they check the shader
  # text, which the sanitizers do not change, and are most of the tests.
  # Should the tracer still crash at some test's exit (a known,
  # intermittent LeakSanitizer fault, not a leak report), the failed tests
  # run once more: a leak, or any other failure, fails twice.
  leak_checked() {
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 ctest --test-dir build-asan --output-on-failure -j "$jobs" "$@"
  }
  if ! leak_checked -E "EveryVariant/" 2>&1 | tee build-asan/leak-check.log; then
    grep -q 'Tracer caught signal' build-asan/leak-check.log || exit 1
    echo "== LeakSanitizer's tracer crashed (not a leak report): the failed tests once more"
    leak_checked --rerun-failed
  fi
  # The module alone, as an Android build would take it: no platform
  # library, no astcenc (saving as ASTC then says it is unsupported), and
  # nothing linked but the C and C++ runtimes.
  build build-module-only localcube -DLC_BUILD_PLATFORM=OFF -DLC_WITH_ASTCENC=OFF
  cmake -DLIBRARY=build-module-only/module/liblocalcube.so "-DBANNED=^lib(GL|GLX|EGL|GLES|OpenGL|OSMesa|X11|xcb|astcenc)" \
    -P tests/check_needed.cmake
  # What an Android build takes: aarch64 cross-built and its tests run
  # under qemu, the module for armhf and with clang + libc++ (docs/android.md).
  scripts/cross_check.sh
  # libFuzzer (clang, ASan + UBSan) on the KTX parser for 20 s and on the
  # image decoder (stb_image's PNG, JPEG and HDR) for 20 s, each from seed
  # files of every format; a crash, hang (5 s), leak or failed check fails
  # the script.
  echo "== fuzzing the KTX parser and the image decoder"
  CXX=clang++ cmake -S tests/fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build build-fuzz -j "$jobs"
  rm -rf build-fuzz/corpus build-fuzz/image-corpus && mkdir -p build-fuzz/corpus build-fuzz/image-corpus
  ./build-fuzz/ktx_seed_corpus build-fuzz/corpus
  ./build-fuzz/ktx_load_fuzz -max_total_time=20 -print_final_stats=1 -artifact_prefix=build-fuzz/ build-fuzz/corpus
  ./build-fuzz/image_seed_corpus build-fuzz/image-corpus
  ./build-fuzz/image_load_fuzz -max_total_time=20 -timeout=5 -print_final_stats=1 -artifact_prefix=build-fuzz/ \
    build-fuzz/image-corpus
fi
