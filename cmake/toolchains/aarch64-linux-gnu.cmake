# 64-bit ARM Linux (arm64) with Debian's g++-aarch64-linux-gnu:
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake
# [-DLC_TARGET_ROOT=DIR]: where the target's libraries are, if not installed
# as :arm64 packages (see debian_cross.cmake).
set(LC_CROSS_TRIPLET aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian_cross.cmake)
