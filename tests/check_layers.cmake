# The include rules of module/src's layers (docs/architecture.md), checked
# on every file: cmake -DSOURCE_DIR=module/src -P tests/check_layers.cmake
#
# Each rule names a file or folder and the module headers it may include
# (besides its own folder's); the most specific rule wins. Also checked: no
# two files call each other (a.cpp includes b.h while b.cpp includes a.h).
cmake_minimum_required(VERSION 3.22)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "usage: cmake -DSOURCE_DIR=<module/src> -P check_layers.cmake")
endif()

# rule: "<file or folder>|<allowed prefixes, comma-separated>", lowest layer first.
set(rules
  "math/|"
  "core/host_memory.h|"
  "core/host_memory.cpp|core/host_memory.h"
  "image/|math/,core/host_memory.h"
  "gl/|"
  "core/log.h|"
  "core/log.cpp|core/log.h"
  "core/handle_pool.h|"
  "resources/|gl/,image/,math/,core/log.h,core/handle_pool.h,core/host_memory.h"
  "shaders/|gl/,core/log.h,core/host_memory.h"
  "core/|gl/,resources/,shaders/,image/,math/"
  "io/|image/,math/,core/log.h,core/host_memory.h"
  "render/|core/,gl/,resources/,shaders/,image/,math/"
  "api/|core/,gl/,resources/,shaders/,image/,math/,io/,render/")

get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)
file(GLOB_RECURSE files RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/*.h ${SOURCE_DIR}/*.cpp)
set(failures 0)
foreach(f ${files})
  # The most specific (longest) rule whose name starts this path.
  set(best "")
  set(best_length 0)
  foreach(rule ${rules})
    string(FIND "${rule}" "|" bar)
    string(SUBSTRING "${rule}" 0 ${bar} name)
    string(LENGTH "${name}" length)
    string(FIND "${f}" "${name}" at)
    if(at EQUAL 0 AND length GREATER best_length)
      set(best "${rule}")
      set(best_length ${length})
    endif()
  endforeach()
  if(best STREQUAL "")
    message(SEND_ERROR "${f}: in no layer; add it to a folder of docs/architecture.md and a rule here")
    math(EXPR failures "${failures} + 1")
    continue()
  endif()
  string(FIND "${best}" "|" bar)
  math(EXPR after "${bar} + 1")
  string(SUBSTRING "${best}" ${after} -1 allowed)
  string(REPLACE "," ";" allowed "${allowed}")
  get_filename_component(folder "${f}" DIRECTORY)
  list(APPEND allowed "${folder}/")

  file(STRINGS ${SOURCE_DIR}/${f} includes REGEX "^#include \"")
  set(own_includes "")
  foreach(line ${includes})
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
    if(header MATCHES "^localcube/")  # the public header: every layer's vocabulary
      continue()
    endif()
    list(APPEND own_includes "${header}")
    set(ok FALSE)
    foreach(prefix ${allowed})
      string(FIND "${header}" "${prefix}" at)
      if(at EQUAL 0)
        set(ok TRUE)
      endif()
    endforeach()
    if(NOT ok)
      message(SEND_ERROR "${f} includes \"${header}\", which its layer may not (rule: ${best})")
      math(EXPR failures "${failures} + 1")
    endif()
  endforeach()
  set(includes_of_${f} "${own_includes}")
endforeach()

# a.cpp including b.h while b.cpp includes a.h: two files calling each other.
foreach(f ${files})
  if(NOT f MATCHES "\\.cpp$")
    continue()
  endif()
  string(REGEX REPLACE "\\.cpp$" ".h" own_header "${f}")
  foreach(header ${includes_of_${f}})
    string(REGEX REPLACE "\\.h$" ".cpp" other "${header}")
    if(NOT other STREQUAL f AND DEFINED includes_of_${other})
      list(FIND includes_of_${other} "${own_header}" back)
      if(NOT back EQUAL -1)
        message(SEND_ERROR "${f} and ${other} include each other's headers: one of them should be below the other")
        math(EXPR failures "${failures} + 1")
      endif()
    endif()
  endforeach()
endforeach()

list(LENGTH files count)
if(failures)
  message(FATAL_ERROR "${failures} layer rule(s) broken in ${count} files")
endif()
message(STATUS "layers: ${count} files keep the include rules")
