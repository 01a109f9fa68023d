cmake_minimum_required(VERSION 3.22)
project(localcube VERSION 0.4.0 LANGUAGES C CXX)

# The module is C++17 behind a C99 header; everything here builds with the
# compilers of Debian 12 and of the Android NDK.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LC_BUILD_PLATFORM "Build the offscreen platform library (EGL/OSMesa)" ON)
option(LC_BUILD_TESTS "Build the tests" ON)
option(LC_BUILD_EXAMPLES "Build the examples" ON)
option(LC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Off by default so a newer compiler's new warnings do not break a user's
# build; the test command turns it on for its main build and its clang build.
option(LC_WERROR "Treat warnings as errors in the project's own code" OFF)

if(LC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every target below is the project's own (module, platform, tests, bench,
# examples); third-party code comes in as system headers of installed
# packages (GLM, Embree, GoogleTest, stb: their warnings are not reported)
# or is wrapped in LC_THIRD_PARTY_BEGIN/END, so -Werror here reaches only our code.
if(LC_WERROR)
  add_compile_options(-Werror)
endif()

add_subdirectory(module)
if(LC_BUILD_PLATFORM)
  add_subdirectory(platform)
endif()
if(LC_BUILD_EXAMPLES AND LC_BUILD_PLATFORM)
  add_subdirectory(examples)
endif()
if(LC_BUILD_TESTS AND LC_BUILD_PLATFORM)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)  # its programs share the tests' scenes and matrices
endif()
