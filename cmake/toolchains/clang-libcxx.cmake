# clang with LLVM's C++ library (libc++) instead of GCC's, as the Android
# NDK builds; Debian 12: clang, libc++-14-dev and libc++abi-14-dev.
#   cmake -S . -B build-libcxx -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/clang-libcxx.cmake
set(CMAKE_C_COMPILER clang)
set(CMAKE_CXX_COMPILER clang++)
set(CMAKE_CXX_FLAGS_INIT -stdlib=libc++)
foreach(kind EXE SHARED MODULE)
  set(CMAKE_${kind}_LINKER_FLAGS_INIT -stdlib=libc++)
endforeach()
