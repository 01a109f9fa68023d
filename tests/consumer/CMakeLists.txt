# A C-only host of localcube (no C++ enabled), built by run.sh three ways:
#   -DLC_CONSUMER=package       find_package(localcube CONFIG) from an installed prefix
#   -DLC_CONSUMER=subdirectory  add_subdirectory of the repository (LC_SOURCE_DIR)
# and -DLC_CONSUMER_STATIC=ON to link localcube::localcube_static instead of
# the shared library. README_SNIPPET, when set, is built too (a C file).
cmake_minimum_required(VERSION 3.22)
project(localcube_consumer LANGUAGES C)

set(LC_CONSUMER package CACHE STRING "package or subdirectory")
option(LC_CONSUMER_STATIC "Link the static library" OFF)
set(README_SNIPPET "" CACHE FILEPATH "The README's C snippet, to compile and link")

if(LC_CONSUMER STREQUAL package)
  find_package(localcube 0.4 CONFIG REQUIRED COMPONENTS platform)
elseif(LC_CONSUMER STREQUAL subdirectory)
  # The platform library is off by default in a parent; this host wants it.
  set(LC_BUILD_PLATFORM ON)
  add_subdirectory(${LC_SOURCE_DIR} localcube)
else()
  message(FATAL_ERROR "LC_CONSUMER must be package or subdirectory")
endif()

if(LC_CONSUMER_STATIC)
  set(lib localcube::localcube_static)
else()
  set(lib localcube::localcube)
endif()
add_executable(consumer consumer.c)
target_compile_options(consumer PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
target_link_libraries(consumer PRIVATE ${lib} localcube::platform)

if(README_SNIPPET)
  add_executable(readme_snippet ${README_SNIPPET})
  target_compile_options(readme_snippet PRIVATE -std=c99 -Wall -Wextra -Werror)
  target_link_libraries(readme_snippet PRIVATE ${lib} localcube::platform m)
endif()
