# The module: C++17 behind the C99 header, GLES3 entry points through the
# host's loader, so it links no GL, EGL or platform library.
include(GNUInstallDirs)
file(GLOB LC_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders_gles/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders_gles/*.vert ${PROJECT_SOURCE_DIR}/shaders_gles/*.frag)
set(LC_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
# The GLSL library hosts' own shaders take, in the order
# lc_shader_library_source() joins them; cmake/install.cmake installs them.
set(LC_HOST_LIBRARY_FILES lc_local_correction.glsl lc_proxy.glsl lc_cubemap_shadow.glsl lc_blend.glsl)
set(LC_HOST_LIBRARY_FILES ${LC_HOST_LIBRARY_FILES} PARENT_SCOPE)
add_custom_command(
  OUTPUT ${LC_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${LC_EMBEDDED_SHADERS} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders_gles
          "-DHOST_LIBRARY=${LC_HOST_LIBRARY_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${LC_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders_gles/ into the module"
  VERBATIM)

find_path(LC_GLES3_INCLUDE_DIR GLES3/gl3.h REQUIRED)
find_path(LC_GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(LC_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)

# astcenc compresses cubemaps to ASTC on save. Debian's libastcenc-dev ships
# one shared library built for baseline x86-64 (SSE2), so it runs anywhere;
# upstream's static builds are named for their ISA (SSE2 is the portable one).
# The header needs ASTCENC_DYNAMIC_LIBRARY for a shared build's C linkage.
# Without it (LC_WITH_ASTCENC=OFF, e.g. an Android build that ships
# pre-compressed probes) saving as ASTC returns LC_ERROR_UNSUPPORTED; loading
# ASTC files needs no encoder and still works.
option(LC_WITH_ASTCENC "Link astcenc to compress cubemaps to ASTC on save" ON)
add_library(lc_astcenc INTERFACE)
if(LC_WITH_ASTCENC)
  find_library(LC_ASTCENC_LIBRARY NAMES astcenc astcenc-sse2-static REQUIRED)
  find_path(LC_ASTCENC_INCLUDE_DIR astcenc.h REQUIRED)
  target_include_directories(lc_astcenc INTERFACE ${LC_ASTCENC_INCLUDE_DIR})
  target_link_libraries(lc_astcenc INTERFACE ${LC_ASTCENC_LIBRARY})
  if(NOT LC_ASTCENC_LIBRARY MATCHES "\\.a$")
    target_compile_definitions(lc_astcenc INTERFACE ASTCENC_DYNAMIC_LIBRARY)
  endif()
  set(LC_ASTC_ENCODER_SOURCE src/image/astc_encoder.cpp)
  set(LC_ASTCENC_INSTALLED_LINK ${LC_ASTCENC_LIBRARY})  # by path in the exported static target
else()
  set(LC_ASTC_ENCODER_SOURCE src/image/astc_encoder_none.cpp)
endif()

# One set of objects, packaged twice: a static library for tests and hosts
# that embed it, a shared one that exports only the lc_* API.
# The layers of src/, lowest first (docs/architecture.md draws them; the
# layers test checks the include rules).
add_library(localcube_objects OBJECT
  src/image/pixel_format.cpp src/image/box_mips.cpp src/image/filtered_mips.cpp src/image/ktx_format.cpp
  ${LC_ASTC_ENCODER_SOURCE}
  src/gl/gl_api.cpp src/gl/gl_state.cpp src/gl/gl_formats.cpp src/gl/gl_texture.cpp
  src/core/log.cpp src/core/host_memory.cpp src/core/context.cpp
  src/resources/mesh.cpp src/resources/texture.cpp src/resources/cubemap.cpp src/resources/light.cpp
  src/shaders/shader_library.cpp src/shaders/program_cache.cpp src/shaders/program_blob.cpp src/shaders/uniform_blocks.cpp
  src/io/stb_allocator.cpp src/io/image_files.cpp src/io/png_faces.cpp src/io/ktx_files.cpp
  src/render/draw.cpp src/render/probe_blending.cpp src/render/proxy_shapes.cpp src/render/shadow_map.cpp src/render/bake.cpp
  src/render/prepare.cpp src/render/gpu_mips.cpp src/render/back_faces.cpp
  src/api/context_api.cpp src/api/mesh_api.cpp src/api/texture_api.cpp src/api/cubemap_api.cpp
  src/api/probe_api.cpp src/api/light_api.cpp src/api/draw_api.cpp src/api/prepare_api.cpp src/api/shader_api.cpp
  ${LC_EMBEDDED_SHADERS})
target_include_directories(localcube_objects
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${LC_GLES3_INCLUDE_DIR} ${LC_GLM_INCLUDE_DIR} ${LC_STB_INCLUDE_DIR})
target_compile_definitions(localcube_objects PRIVATE LC_BUILDING_MODULE GL_GLES_PROTOTYPES=0)
target_link_libraries(localcube_objects PRIVATE lc_astcenc)
target_compile_options(localcube_objects PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Wshadow)
target_compile_features(localcube_objects PRIVATE cxx_std_17)
set_target_properties(localcube_objects PROPERTIES
  CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(localcube_static STATIC $<TARGET_OBJECTS:localcube_objects>)
add_library(localcube SHARED $<TARGET_OBJECTS:localcube_objects>)
# The names a host uses, the same through add_subdirectory and find_package.
add_library(localcube::localcube ALIAS localcube)
add_library(localcube::localcube_static ALIAS localcube_static)
foreach(lib localcube_static localcube)
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
# liblocalcube.a beside liblocalcube.so, as C libraries are installed.
set_target_properties(localcube_static PROPERTIES OUTPUT_NAME localcube)
# The static library's objects need astcenc (when on) and the C++ runtime at
# the host's link; the exported target names both, so a C-only host links it.
target_link_libraries(localcube_static PRIVATE $<BUILD_INTERFACE:lc_astcenc>
                      INTERFACE $<INSTALL_INTERFACE:${LC_ASTCENC_INSTALLED_LINK}> ${LC_CXX_RUNTIME_LIBRARIES})
target_link_libraries(localcube PRIVATE lc_astcenc)
set_target_properties(localcube PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/localcube.map)
target_link_options(localcube PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/localcube.map)
# A parent builds only the library it links (unless it installs ours).
if(NOT PROJECT_IS_TOP_LEVEL AND NOT LC_INSTALL)
  set_target_properties(localcube_objects localcube_static localcube PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# Private headers for the module's own tests (pools, variants, the mirror);
# the KTX test decodes ASTC with astcenc itself.
add_library(localcube_internal INTERFACE)
target_include_directories(localcube_internal INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/src ${LC_GLES3_INCLUDE_DIR} ${LC_GLM_INCLUDE_DIR})
target_compile_definitions(localcube_internal INTERFACE GL_GLES_PROTOTYPES=0)
target_link_libraries(localcube_internal INTERFACE localcube_static lc_astcenc)
