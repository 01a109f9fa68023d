# `cmake --install`: the libraries, the headers, the CMake package
# (localcube::localcube, localcube::localcube_static, localcube::platform)
# and the pkg-config files. Included from the top CMakeLists when LC_INSTALL
# is on (the default at top level).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/localcube)
set(LC_INSTALLED_TARGETS localcube localcube_static)
set(LC_INSTALLED_HEADERS ${PROJECT_SOURCE_DIR}/module/include/localcube/localcube.h)
if(LC_BUILD_PLATFORM)
  list(APPEND LC_INSTALLED_TARGETS localcube_platform)
  list(APPEND LC_INSTALLED_HEADERS ${PROJECT_SOURCE_DIR}/platform/include/localcube/platform.h)
endif()
# The GLSL library hosts' own shaders take (localcube.h, "The correction in
# the host's own shaders"): the same files the module embeds, in the order
# lc_shader_library_source() joins them (module/CMakeLists.txt).
list(TRANSFORM LC_HOST_LIBRARY_FILES PREPEND ${PROJECT_SOURCE_DIR}/shaders_gles/ OUTPUT_VARIABLE LC_INSTALLED_GLSL)

install(TARGETS ${LC_INSTALLED_TARGETS} EXPORT localcubeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${LC_INSTALLED_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/localcube)
install(FILES ${LC_INSTALLED_GLSL} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/localcube/glsl)
install(EXPORT localcubeTargets NAMESPACE localcube:: DESTINATION ${LC_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/localcubeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/localcubeConfig.cmake INSTALL_DESTINATION ${LC_CMAKE_DIR})
# While the major version is 0 a minor version may change the API (and the
# SOVERSION is major.minor), so 0.4.x satisfies only requests for 0.4.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/localcubeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/localcubeConfig.cmake ${PROJECT_BINARY_DIR}/localcubeConfigVersion.cmake
        DESTINATION ${LC_CMAKE_DIR})

# pkg-config: the prefix is found from the .pc file's own place, so an
# install with `cmake --install --prefix P` (or a moved tree) stays right.
file(RELATIVE_PATH LC_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" LC_PC_TO_PREFIX "${LC_PC_TO_PREFIX}")
set(LC_PC_PREFIX "\${pcfiledir}/${LC_PC_TO_PREFIX}")
if(IS_ABSOLUTE ${CMAKE_INSTALL_LIBDIR})
  set(LC_PC_PREFIX ${CMAKE_INSTALL_PREFIX})
endif()
# -lNAME for each library the C++ compiler adds and astcenc, for a static link.
set(LC_PC_LIBS_PRIVATE "")
if(LC_WITH_ASTCENC)
  string(APPEND LC_PC_LIBS_PRIVATE " ${LC_ASTCENC_LIBRARY}")
endif()
foreach(lib ${LC_CXX_RUNTIME_LIBRARIES})
  string(APPEND LC_PC_LIBS_PRIVATE " -l${lib}")
endforeach()
string(STRIP "${LC_PC_LIBS_PRIVATE}" LC_PC_LIBS_PRIVATE)
configure_file(${CMAKE_CURRENT_LIST_DIR}/localcube.pc.in ${PROJECT_BINARY_DIR}/localcube.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/localcube.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(LC_BUILD_PLATFORM)
  # Static only, so what it needs is in Libs itself, not Libs.private.
  set(LC_PC_PLATFORM_LIBS "")
  foreach(lib ${CMAKE_DL_LIBS} ${LC_CXX_RUNTIME_LIBRARIES})
    string(APPEND LC_PC_PLATFORM_LIBS " -l${lib}")
  endforeach()
  string(STRIP "${LC_PC_PLATFORM_LIBS}" LC_PC_PLATFORM_LIBS)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/localcube-platform.pc.in ${PROJECT_BINARY_DIR}/localcube-platform.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/localcube-platform.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
