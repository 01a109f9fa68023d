#!/usr/bin/env bash
# What an Android build takes, checked on a Debian 12 amd64 machine
# (docs/android.md); scripts/quickstart.sh test runs it, and it runs alone:
#   build-aarch64/  the module, the platform library (EGL only) and the test
#                   suites that need no Embree, cross-built with Debian's
#                   g++-aarch64-linux-gnu and run under qemu-aarch64 on arm64
#                   Mesa (llvmpipe, through EGL surfaceless)
#   build-armhf/    the module alone for 32-bit ARM, armeabi-v7a's stand-in
#   build-libcxx/   the module alone with clang and libc++, the NDK's pair
# Each builds with warnings as errors, and each module is checked to link
# nothing but the C and C++ runtimes. Any failure fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install_packages.sh --add-architecture arm64 \
  g++-aarch64-linux-gnu g++-arm-linux-gnueabihf qemu-user clang libc++-14-dev libc++abi-14-dev

jobs=$(nproc)
configure() {  # configure DIR TOOLCHAIN [cmake options...]
  local dir=$1 toolchain=$2
  shift 2
  echo "== configuring $dir ($toolchain)"
  cmake --no-warn-unused-cli -S . -B "$dir" -DCMAKE_TOOLCHAIN_FILE="cmake/toolchains/$toolchain.cmake" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DLC_WERROR=ON -DLC_WITH_ASTCENC=OFF -DLC_INSTALL=OFF "$@" >/dev/null
}
links_only() {  # links_only LIBRARY CXX_RUNTIME: LIBRARY needs only the loader, the C
  # runtime and the C++ runtime's libraries, named by CXX_RUNTIME (a regex, less lib and .so)
  cmake -DLIBRARY="$1" "-DALLOWED=^(ld-linux.*|lib(c|m|dl|pthread|rt|gcc_s|$2)\\.so.*)\$" -P tests/check_needed.cmake
}

# The arm64 libraries the tests link and load (Mesa, EGL, GoogleTest, stb,
# and what they need) are unpacked into a root of their own, not installed:
# arm64 packages are Multi-Arch: same, so installing them would upgrade the
# machine's own libc6, zlib and others to the arm64 ones' version. The
# toolchain finds them there (LC_TARGET_ROOT), and qemu-aarch64 -L takes
# it as the arm64 machine's /. Unpacked again only if the list changes.
root=$PWD/build-aarch64/target-root
closure=$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks --no-replaces \
  --no-enhances libegl1:arm64 libegl-mesa0:arm64 libgl1-mesa-dri:arm64 libgtest-dev:arm64 libstb-dev:arm64 |
  grep -E '^[a-z0-9].*:arm64$' | sort -u)
if [[ ! -f $root.list || $(cat "$root.list") != "$closure" ]]; then
  echo "== unpacking $(wc -l <<<"$closure") arm64 packages into $root"
  rm -rf "$root" "$root.debs" "$root.list"
  mkdir -p "$root" "$root.debs"
  # shellcheck disable=SC2086  # one word per package
  (cd "$root.debs" && apt-get download -qq $closure)
  for deb in "$root.debs"/*.deb; do dpkg-deb -x "$deb" "$root"; done
  rm -rf "$root.debs"
  echo "$closure" >"$root.list"
fi

qemu=(qemu-aarch64 -L "$root")
configure build-aarch64 aarch64-linux-gnu -DLC_TARGET_ROOT="$root" -DLC_PLATFORM_OSMESA=OFF \
  -DLC_TEST_WITH_EMBREE=OFF -DLC_BUILD_EXAMPLES=OFF "-DCMAKE_CROSSCOMPILING_EMULATOR=$(IFS=';' && echo "${qemu[*]}")"
echo "== building build-aarch64"
cmake --build build-aarch64 -j "$jobs"
links_only build-aarch64/module/liblocalcube.so 'stdc\+\+'

# Only EGL surfaceless is built; CI=true makes a backend that cannot start
# fail its tests instead of skipping them.
export LC_TEST_BACKENDS=egl-surfaceless CI=true
renderer=$("${qemu[@]}" build-aarch64/tests/platform_tests --gtest_filter='*StartsTheBackendAskedFor*' |
  grep '^\[ renderer \]')
echo "== aarch64 under qemu: $renderer"
if [[ $renderer != *llvmpipe* ]]; then
  echo "cross_check: the arm64 run is not on llvmpipe" >&2
  exit 1
fi
# Every suite at once, each one process: the longest (gl_core_tests) sets
# the time. Two tests are left out: one sets LC_PLATFORM=osmesa, which this
# build lacks, and one bounds the filter's time on the build machine, which
# under emulation (and beside the other suites) measures qemu.
echo "== running the aarch64 suites under qemu"
mkdir -p build-aarch64/test-output
pids=()
suites=(gl_core_tests stability_tests filter_tests unit_tests platform_tests c99_consumer)
for suite in "${suites[@]}"; do
  args=()
  case $suite in
    platform_tests) args=(--gtest_filter=-PlatformEnv.EnvironmentChoosesTheBackendForAuto) ;;
    filter_tests) args=(--gtest_filter=-FilteredMips.FullChainOf256IsFast) ;;
  esac
  "${qemu[@]}" "build-aarch64/tests/$suite" "${args[@]}" >"build-aarch64/test-output/$suite.log" 2>&1 &
  pids+=($!)
done
failed=0
for i in "${!suites[@]}"; do
  log=build-aarch64/test-output/${suites[$i]}.log
  if wait "${pids[$i]}"; then
    echo "   ${suites[$i]}: $(grep -E '^\[==========\].*ran' "$log" || echo passed)"
  else
    echo "== ${suites[$i]} FAILED under qemu-aarch64 ($log):"
    tail -n 40 "$log"
    failed=1
  fi
done
((failed == 0))

configure build-armhf arm-linux-gnueabihf -DLC_BUILD_PLATFORM=OFF
echo "== building the module for armhf"
cmake --build build-armhf -j "$jobs" --target localcube
links_only build-armhf/module/liblocalcube.so 'stdc\+\+'

configure build-libcxx clang-libcxx -DLC_BUILD_PLATFORM=OFF
echo "== building the module with clang and libc++"
cmake --build build-libcxx -j "$jobs" --target localcube
links_only build-libcxx/module/liblocalcube.so 'c\+\+|c\+\+abi|unwind'
