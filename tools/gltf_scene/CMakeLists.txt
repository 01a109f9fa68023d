# The glTF 2.0 scene tool. tinygltf is Debian's libtinygltf-dev, linked as
# its shared library (the package builds the implementation, with its JSON
# parser and stb_image, so none of it is compiled here or clashes with the
# platform library's stb).
find_package(TinyGLTF QUIET)
if(NOT TinyGLTF_FOUND)
  message(STATUS "gltf_scene not built: tinygltf not found (Debian: libtinygltf-dev)")
  return()
endif()
# Its header as a system header: its warnings are not ours under LC_WERROR.
get_target_property(LC_TINYGLTF_INCLUDES TinyGLTF::TinyGLTF INTERFACE_INCLUDE_DIRECTORIES)

# lc_gltf: the loader, the module's draw of a scene, its ground-truth twin,
# the measure mode and the writer of the example scene (the tool and its
# tests link it; the tests write their files with the writer too).
add_library(lc_gltf STATIC scene.cpp module_scene.cpp reference_scene.cpp measure.cpp gltf_writer.cpp)
target_include_directories(lc_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(LC_TINYGLTF_INCLUDES)
  target_include_directories(lc_gltf SYSTEM PRIVATE ${LC_TINYGLTF_INCLUDES})
endif()
target_compile_options(lc_gltf PRIVATE -Wall -Wextra)
# stb_image_write (the writer's PNG textures) is compiled in the platform library.
target_link_libraries(lc_gltf PUBLIC localcube lc_reference lc_measure PRIVATE TinyGLTF::TinyGLTF localcube_platform PkgConfig::STB)

add_executable(gltf_scene main.cpp)
target_compile_options(gltf_scene PRIVATE -Wall -Wextra)
target_link_libraries(gltf_scene PRIVATE lc_gltf localcube_platform)
