# Fails if LIBRARY needs (DT_NEEDED) a library matching BANNED, a regex:
# the module reaches GL through the host's loader, so it must link no GL,
# EGL, GLES, OSMesa or X11 library of its own (and, built with
# LC_WITH_ASTCENC=OFF, no astcenc either). With ALLOWED, a regex too, it
# also fails on any library that does not match it: the stricter form, for
# builds that must link nothing but the C and C++ runtimes.
find_program(READELF readelf REQUIRED)
execute_process(COMMAND ${READELF} -d ${LIBRARY} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf failed on ${LIBRARY}")
endif()
string(REGEX MATCHALL "Shared library: \\[[^]]+\\]" needed "${dynamic}")
foreach(entry IN LISTS needed)
  string(REGEX REPLACE "Shared library: \\[([^]]+)\\]" "\\1" name "${entry}")
  if(DEFINED BANNED AND name MATCHES "${BANNED}")
    message(FATAL_ERROR "${LIBRARY} links ${name}; the module must reach GL only through the host's loader")
  endif()
  if(DEFINED ALLOWED AND NOT name MATCHES "${ALLOWED}")
    message(FATAL_ERROR "${LIBRARY} links ${name}, which is not one of the runtimes it may link (${ALLOWED})")
  endif()
  list(APPEND names ${name})
endforeach()
message(STATUS "${LIBRARY} needs only: ${names}")
