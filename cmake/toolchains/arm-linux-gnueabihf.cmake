# 32-bit ARM Linux, hard float (armhf: ARMv7-A with VFPv3-D16, Thumb-2),
# the stand-in for Android's armeabi-v7a, with Debian's g++-arm-linux-gnueabihf:
#   cmake -S . -B build-armhf -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(LC_CROSS_TRIPLET arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian_cross.cmake)
# GCC notes that passing some structs by value changed in GCC 7.1 on ARM:
# it matters only against code built by an older GCC, and buries real output.
set(CMAKE_CXX_FLAGS_INIT -Wno-psabi)
