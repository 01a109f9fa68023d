#!/usr/bin/env bash
# localcube as a C-only host takes it, three ways, from a main build that is
# already built (scripts/quickstart.sh test runs it after the main ctest):
#   (a) `cmake --install` into a fresh prefix, then tests/consumer through
#       find_package(localcube CONFIG), shared and static
#   (b) the same prefix through pkg-config and plain cc, shared and static,
#       and the README's "Embedding it" snippet, compiled, linked and run
#   (c) tests/consumer with add_subdirectory of this repository, shared: it
#       must need no GTest, Embree or OSMesa, keep the parent's (empty)
#       build type and build only what it links
# Each way runs the consumer, which prints OK. Any failure stops the script
# with a line naming the way.
#   tests/consumer/run.sh [MAIN_BUILD_DIR]   (default: build)
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
build=${1:-build}
work=$build/consumer-check  # (c) keeps its build here, so a second run is incremental
prefix=$work/prefix
mkdir -p "$work"
way=""
trap 'echo "== consumer FAILED: $way" >&2' ERR

way="(a) cmake --install into a prefix"
echo "== consumer $way"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
# The GLSL library a host's own shaders take, installed beside the header.
for glsl in lc_local_correction.glsl lc_proxy.glsl lc_cubemap_shadow.glsl lc_blend.glsl; do
  cmp "$prefix/include/localcube/glsl/$glsl" "shaders_gles/$glsl"
done

for linkage in shared static; do
  way="(a) find_package, $linkage"
  echo "== consumer $way"
  dir=$work/package-$linkage
  rm -rf "$dir"
  static=OFF
  [[ $linkage == static ]] && static=ON
  cmake -S tests/consumer -B "$dir" -DCMAKE_PREFIX_PATH="$root/$prefix" -DLC_CONSUMER=package \
    -DLC_CONSUMER_STATIC=$static -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$dir.log"
  cmake --build "$dir" >>"$dir.log"
  "$dir/consumer"
done

# pkg-config, as a Makefile host would: -llocalcube picks the shared
# library; a static link takes liblocalcube.a by name and --static's libs.
export PKG_CONFIG_PATH=$root/$prefix/lib/pkgconfig
cflags="-std=c99 -pedantic -Wall -Wextra -Werror"
dir=$work/pkg-config
mkdir -p "$dir"
way="(b) pkg-config, shared"
echo "== consumer $way"
# shellcheck disable=SC2046,SC2086  # pkg-config's words are separate arguments
cc $cflags $(pkg-config --cflags localcube-platform localcube) tests/consumer/consumer.c -o "$dir/consumer" \
  $(pkg-config --libs localcube-platform localcube) -Wl,-rpath,"$root/$prefix/lib"
"$dir/consumer"
way="(b) pkg-config --static, static"
echo "== consumer $way"
# shellcheck disable=SC2046,SC2086
cc $cflags $(pkg-config --cflags localcube-platform localcube) tests/consumer/consumer.c -o "$dir/consumer-static" \
  $(pkg-config --static --libs localcube-platform localcube | sed -E 's/-llocalcube( |$)/-l:liblocalcube.a\1/')
if readelf -d "$dir/consumer-static" | grep -q 'liblocalcube\.so'; then
  echo "consumer-static links liblocalcube.so" >&2
  false
fi
"$dir/consumer-static"

way="(b) the README's Embedding it snippet"
echo "== consumer $way"
# The C block between the two marker comments of README.md.
sed -n '/<!-- embedding-snippet begin -->/,/<!-- embedding-snippet end -->/p' README.md | sed '/^```/d; /^<!--/d' \
  >"$dir/readme_snippet.c"
[[ -s $dir/readme_snippet.c ]]
# shellcheck disable=SC2046,SC2086
cc $cflags $(pkg-config --cflags localcube-platform localcube) "$dir/readme_snippet.c" -o "$dir/readme_snippet" \
  $(pkg-config --libs localcube-platform localcube) -lm -Wl,-rpath,"$root/$prefix/lib"
"$dir/readme_snippet"

way="(c) add_subdirectory"
echo "== consumer $way"
dir=$work/subdirectory
rm -f "$dir/CMakeCache.txt"  # a fresh configure each run; the objects stay
cmake -S tests/consumer -B "$dir" -DLC_CONSUMER=subdirectory -DLC_SOURCE_DIR="$root" >"$dir.log"
for var in GTest_DIR embree_DIR LC_OSMESA_INCLUDE_DIR; do
  if grep -q "^$var:" "$dir/CMakeCache.txt"; then
    echo "the parent's configure looked for $var" >&2
    false
  fi
done
if ! grep -q '^CMAKE_BUILD_TYPE:STRING=$' "$dir/CMakeCache.txt"; then
  echo "the parent's empty build type was overridden: $(grep '^CMAKE_BUILD_TYPE:' "$dir/CMakeCache.txt")" >&2
  false
fi
cmake --build "$dir" -j "$(nproc)" >>"$dir.log"
built=$(sed -n 's/.*Built target \(.*\)$/\1/p' "$dir.log" | sort -u | tr '\n' ' ')
if [[ $built != "consumer localcube localcube_objects localcube_platform " ]]; then
  echo "the parent built more than it links: $built" >&2
  false
fi
"$dir/consumer"
echo "== consumer: all three ways OK"
