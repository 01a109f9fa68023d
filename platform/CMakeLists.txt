# Offscreen contexts for tests, tools and CI. Backends are opened with
# dlopen at run time, so a machine without one gets a clear error instead of
# a binary that will not start; only the headers are needed to build.
find_path(LC_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_path(LC_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

add_library(localcube_platform STATIC
  src/platform.cpp
  src/egl_backend.cpp
  src/osmesa_backend.cpp
  src/png_writer.cpp)
target_include_directories(localcube_platform
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/module/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${LC_EGL_INCLUDE_DIR} ${LC_OSMESA_INCLUDE_DIR})
target_compile_options(localcube_platform PRIVATE -Wall -Wextra)
target_link_libraries(localcube_platform PRIVATE PkgConfig::STB ${CMAKE_DL_LIBS})
set_target_properties(localcube_platform PROPERTIES POSITION_INDEPENDENT_CODE ON)
