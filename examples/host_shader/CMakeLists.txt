# The host example: a renderer of the host's own (host_renderer.c, its GLSL
# in this folder, read at run time as an engine reads its shader assets)
# that calls the module's GLSL library, and a program drawing with it. The
# tests link the renderer too (tests/gl/host_example_test.cpp), so it is
# made whenever the examples or the tests are built.
add_library(host_renderer STATIC host_renderer.c)
target_include_directories(host_renderer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(host_renderer PUBLIC HS_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(host_renderer PUBLIC localcube)
target_compile_options(host_renderer PRIVATE -Wall -Wextra)
find_path(LC_GLES3_INCLUDE_DIR GLES3/gl3.h REQUIRED)
target_include_directories(host_renderer PUBLIC ${LC_GLES3_INCLUDE_DIR})

if(LC_BUILD_EXAMPLES)
  add_executable(host_shader host_shader.c)
  target_link_libraries(host_shader PRIVATE host_renderer localcube_platform examples_cli m)
  target_compile_options(host_shader PRIVATE -Wall -Wextra)
endif()
