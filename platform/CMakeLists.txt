# Offscreen contexts for tests, tools and CI. Backends are opened with
# dlopen at run time, so a machine without one gets a clear error instead of
# a binary that will not start; only the headers are needed to build, and
# nothing of EGL or OSMesa is in the library's interface.
include(GNUInstallDirs)
find_path(LC_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_path(LC_GLES3_INCLUDE_DIR GLES3/gl3.h REQUIRED)
# A host embedding us need not have OSMesa's header: without it the osmesa
# backend answers that it was not built, and the EGL ones work as before.
option(LC_PLATFORM_OSMESA "Build the platform library's OSMesa backend (needs GL/osmesa.h)" ${PROJECT_IS_TOP_LEVEL})
if(LC_PLATFORM_OSMESA)
  find_path(LC_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
  set(LC_OSMESA_SOURCE src/osmesa_backend.cpp)
else()
  set(LC_OSMESA_SOURCE src/osmesa_unavailable.cpp)
endif()

add_library(localcube_platform STATIC
  src/platform.cpp
  src/egl_backend.cpp
  ${LC_OSMESA_SOURCE}
  src/png_writer.cpp)
add_library(localcube::platform ALIAS localcube_platform)
target_include_directories(localcube_platform
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/module/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${LC_EGL_INCLUDE_DIR} ${LC_GLES3_INCLUDE_DIR} ${LC_OSMESA_INCLUDE_DIR})
target_compile_options(localcube_platform PRIVATE -Wall -Wextra)
target_compile_features(localcube_platform PRIVATE cxx_std_17)
# Static, so its needs go to the host's link: stb (by the path pkg-config
# found, in an installed package too), dlopen's library and the C++ runtime.
target_link_libraries(localcube_platform PRIVATE $<BUILD_INTERFACE:PkgConfig::STB>
                      INTERFACE $<INSTALL_INTERFACE:${STB_LINK_LIBRARIES}> ${CMAKE_DL_LIBS} ${LC_CXX_RUNTIME_LIBRARIES})
set_target_properties(localcube_platform PROPERTIES
  EXPORT_NAME platform CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
if(NOT PROJECT_IS_TOP_LEVEL AND NOT LC_INSTALL)
  set_target_properties(localcube_platform PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
