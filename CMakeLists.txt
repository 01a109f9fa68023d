cmake_minimum_required(VERSION 3.22)
project(localcube VERSION 0.4.0 LANGUAGES C CXX)

# As a subproject (a host's add_subdirectory) nothing here reaches the
# parent: the build type is ours to set only at top level, the options below
# default to off there, and every flag is on our own directories or targets.
# The libraries ask for C++17 themselves (target_compile_features, not
# exported: the header is C99); these directory defaults are for the tests,
# bench and examples, and a directory's variables never reach its parent.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(LC_BUILD_PLATFORM "Build the offscreen platform library (EGL/OSMesa)" ${PROJECT_IS_TOP_LEVEL})
option(LC_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(LC_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
# Off: only the test suites that need no Embree ground truth, no bench and
# no ground-truth library (the aarch64 cross build: Embree is amd64-only in
# practice). On, the library (tools/reference/) is built with the tests or
# the examples (the glTF scene tool links it), either without the other.
option(LC_TEST_WITH_EMBREE "Build the Embree ground truth and the tests and bench that compare against it" ON)
option(LC_INSTALL "Install the libraries, headers, CMake package and pkg-config files" ${PROJECT_IS_TOP_LEVEL})
option(LC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Off by default so a newer compiler's new warnings do not break a user's
# build; the test command turns it on for its main build and its clang build.
option(LC_WERROR "Treat warnings as errors in the project's own code" OFF)

# Directory-scoped: they reach our targets, never a parent's.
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

# What the C++ compiler links that the C compiler does not (GCC: stdc++ and
# m): a program linking one of our static libraries with the C linker, as a
# C-only host does, needs it. The static targets carry it, and the .pc files
# list it in Libs.private.
set(LC_CXX_RUNTIME_LIBRARIES ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
if(CMAKE_C_IMPLICIT_LINK_LIBRARIES)
  list(REMOVE_ITEM LC_CXX_RUNTIME_LIBRARIES ${CMAKE_C_IMPLICIT_LINK_LIBRARIES})
endif()
list(REMOVE_DUPLICATES LC_CXX_RUNTIME_LIBRARIES)

# stb (Debian's libstb): the platform library writes PNGs with it, the tests
# read them. Visible to our directories only (not GLOBAL).
if(LC_BUILD_PLATFORM)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

add_subdirectory(module)
if(LC_BUILD_PLATFORM)
  add_subdirectory(platform)
endif()
# The ground truth, the measurement core and the glTF scene tool: libraries
# of their own so a program links them without the tests
# (tools/CMakeLists.txt); a host's add_subdirectory, which builds neither
# tests nor examples, configures none of it (nor looks for Embree).
if(LC_BUILD_PLATFORM AND (LC_BUILD_TESTS OR LC_BUILD_EXAMPLES))
  add_subdirectory(tools)
endif()
if(LC_BUILD_EXAMPLES AND LC_BUILD_PLATFORM)
  add_subdirectory(examples)
endif()
if(LC_BUILD_TESTS AND LC_BUILD_PLATFORM)
  enable_testing()
  add_subdirectory(tests)
  if(LC_TEST_WITH_EMBREE)
    add_subdirectory(bench)  # its programs share the tests' scenes and matrices
  endif()
endif()
if(LC_INSTALL)
  include(cmake/install.cmake)
endif()
