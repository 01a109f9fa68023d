# libFuzzer on the KTX parser (module/src/image/ktx_format.cpp) and on the
# image decoder of lc_cubemap_load (module/src/io/image_files.cpp, stb_image),
# which need no GL and no GLM: a project of its own, so it builds with clang
# alone and none of the GL, platform or test dependencies (stb's headers
# only). scripts/quickstart.sh test runs both:
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
#   build-fuzz/ktx_seed_corpus build-fuzz/corpus
#   build-fuzz/ktx_load_fuzz -max_total_time=20 build-fuzz/corpus
#   build-fuzz/image_seed_corpus build-fuzz/image-corpus
#   build-fuzz/image_load_fuzz -max_total_time=20 -timeout=5 build-fuzz/image-corpus
cmake_minimum_required(VERSION 3.22)
project(localcube_fuzz CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with CXX=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

set(LC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

set(LC_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The image and io layers see no GL, and the KTX parser no GLM either
# (docs/architecture.md). This build proves it for the fuzzed code: a
# stand-in folder, searched before the system's, turns any include of a GL,
# EGL or GLM header into an error naming it.
set(LC_FORBIDDEN ${CMAKE_CURRENT_BINARY_DIR}/forbidden)
foreach(header GLES3/gl3.h GLES2/gl2.h EGL/egl.h GL/gl.h glm/glm.hpp glm/gtc/type_ptr.hpp)
  file(WRITE ${LC_FORBIDDEN}/${header} "#error \"the fuzzed code must not include ${header}\"\n")
endforeach()

# The parser, instrumented for coverage so libFuzzer can steer by it.
add_library(lc_ktx_parser STATIC ${LC_ROOT}/module/src/image/ktx_format.cpp
            ${LC_ROOT}/module/src/image/pixel_format.cpp ${LC_ROOT}/module/src/core/host_memory.cpp)
target_include_directories(lc_ktx_parser BEFORE PUBLIC ${LC_FORBIDDEN} ${LC_ROOT}/module/include
                           ${LC_ROOT}/module/src)
target_compile_options(lc_ktx_parser PUBLIC ${LC_SANITIZERS} -fno-exceptions -fno-rtti -Wall -Wextra -Wshadow
                       PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(lc_ktx_parser PUBLIC ${LC_SANITIZERS})

add_executable(ktx_load_fuzz ktx_load_fuzz.cpp)
target_compile_options(ktx_load_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(ktx_load_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(ktx_load_fuzz PRIVATE lc_ktx_parser)

# Writes small valid files of every format, the fuzzer's starting corpus.
add_executable(ktx_seed_corpus ktx_seed_corpus.cpp)
target_link_libraries(ktx_seed_corpus PRIVATE lc_ktx_parser)

# The image decoder, with the module's logger it shares a file with (what
# the io layer may include: core/log.h, core/host_memory.h, image/, math/).
find_path(LC_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
add_library(lc_image_decoder STATIC ${LC_ROOT}/module/src/io/image_files.cpp ${LC_ROOT}/module/src/io/stb_allocator.cpp
            ${LC_ROOT}/module/src/core/log.cpp ${LC_ROOT}/module/src/core/host_memory.cpp)
target_include_directories(lc_image_decoder BEFORE PUBLIC ${LC_FORBIDDEN} ${LC_ROOT}/module/include
                           ${LC_ROOT}/module/src PRIVATE ${LC_STB_INCLUDE_DIR})
# Less three UBSan checks, for stb_image 2.27's (Debian 12's) own arithmetic,
# fixed upstream and not ours to fix: it copies zero bytes to a NULL buffer
# for an empty PNG chunk (memcpy's nonnull attribute), its JPEG bit reader
# shifts by 33 on corrupt data (shift-exponent), and its JPEG dequantization
# multiplies a corrupt coefficient past int (signed-integer-overflow: found
# by this fuzzer in a fresh-clone run; the pixel is garbage, nothing is
# written out of bounds). ASan still watches
# every access; its faults that write out of bounds or hang are refused
# before it runs (module/src/io/image_files.cpp).
target_compile_options(lc_image_decoder PUBLIC ${LC_SANITIZERS} -fno-exceptions -fno-rtti -Wall -Wextra -Wshadow
                       PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize=nonnull-attribute,shift-exponent,signed-integer-overflow)
target_link_options(lc_image_decoder PUBLIC ${LC_SANITIZERS})

add_executable(image_load_fuzz image_load_fuzz.cpp)
target_compile_options(image_load_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(image_load_fuzz PRIVATE -fsanitize=fuzzer)
target_link_libraries(image_load_fuzz PRIVATE lc_image_decoder)

# Tiny PNG, JPEG and HDR files written by stb_image_write, its starting corpus.
add_executable(image_seed_corpus image_seed_corpus.cpp)
target_include_directories(image_seed_corpus PRIVATE ${LC_STB_INCLUDE_DIR})
