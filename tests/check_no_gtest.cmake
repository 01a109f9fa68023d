# Fails if any of FILES (';'-separated: executables or static archives)
# holds a GoogleTest symbol or needs a gtest shared library: the bench and
# the test kit are programs of their own, not tests. GoogleTest is linked
# statically here, so its code shows up as symbols (testing::...), not as a
# DT_NEEDED entry; both are checked.
find_program(NM nm REQUIRED)
find_program(READELF readelf REQUIRED)
foreach(file IN LISTS FILES)
  execute_process(COMMAND ${NM} -C ${file} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${file}")
  endif()
  string(REGEX MATCH "[^\n]*testing::[^\n]*" hit "${symbols}")
  if(hit)
    message(FATAL_ERROR "${file} holds GoogleTest code, e.g.: ${hit}")
  endif()
  execute_process(COMMAND ${READELF} -d ${file} OUTPUT_VARIABLE dynamic ERROR_QUIET)
  if(dynamic MATCHES "Shared library: \\[libgtest")
    message(FATAL_ERROR "${file} needs a gtest shared library")
  endif()
endforeach()
message(STATUS "no GoogleTest in: ${FILES}")
