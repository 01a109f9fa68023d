# Fails unless LIBRARY's SONAME is liblocalcube.so.<major>.<minor> of the
# LC_API_VERSION in HEADER: the shared library's SOVERSION follows every 0.x
# minor version (localcube.h, "Versioning and compatibility").
find_program(READELF readelf REQUIRED)
file(STRINGS ${HEADER} line REGEX "^#define LC_API_VERSION LC_MAKE_VERSION\\(")
string(REGEX REPLACE ".*LC_MAKE_VERSION\\(([0-9]+), ([0-9]+), ([0-9]+)\\).*" "\\1.\\2" major_minor "${line}")
execute_process(COMMAND ${READELF} -d ${LIBRARY} OUTPUT_VARIABLE dynamic RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "readelf failed on ${LIBRARY}")
endif()
string(REGEX MATCH "Library soname: \\[[^]]+\\]" soname "${dynamic}")
if(NOT soname STREQUAL "Library soname: [liblocalcube.so.${major_minor}]")
  message(FATAL_ERROR "${LIBRARY}: '${soname}', but the header's LC_API_VERSION is ${major_minor}")
endif()
message(STATUS "${soname} matches LC_API_VERSION ${major_minor}")
