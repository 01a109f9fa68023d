# GoogleTest suites run through ctest. Each test carries a label naming its
# capability (core, platform, shaders, ...): `ctest -L core`.
find_package(GTest REQUIRED)
include(GoogleTest)
find_program(LC_GLSLANG_VALIDATOR glslangValidator)

# Two libraries from tests/support: lc_test_kit, the scenes, images,
# comparisons and the Embree glue, with no GoogleTest (the bench links it);
# lc_test_support, the gtest fixtures (gl_fixture, room_test, module_room) on top of it.
# Without Embree (LC_TEST_WITH_EMBREE=OFF) they keep only what needs no
# ground truth: images, the mirror sphere, the GL fixture.
add_library(lc_test_kit STATIC support/images.cpp support/mirror_sphere.cpp)
target_include_directories(lc_test_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# LC_TEST_WITH_ASTCENC: the module can encode ASTC (not in the cross build).
target_compile_definitions(lc_test_kit PUBLIC LC_GLSLANG_VALIDATOR="${LC_GLSLANG_VALIDATOR}"
                           LC_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
                           LC_TEST_WITH_ASTCENC=$<BOOL:${LC_WITH_ASTCENC}>)
target_link_libraries(lc_test_kit PUBLIC localcube_internal localcube_platform lc_measure PkgConfig::STB)

add_library(lc_test_support STATIC support/gl_fixture.cpp)
target_link_libraries(lc_test_support PUBLIC lc_test_kit GTest::gtest)

if(LC_TEST_WITH_EMBREE)
  add_subdirectory(reference)  # the ground truth's own tests (lc_reference is tools/reference/)
  target_sources(lc_test_kit PRIVATE support/room_scene.cpp support/mirror_check.cpp support/shadow_room.cpp
                 support/glass_solids.cpp)
  # The glass queen revolves the chess room's own profile (chess_room/queen_profile.h).
  target_include_directories(lc_test_kit PUBLIC ${PROJECT_SOURCE_DIR}/examples)
  target_link_libraries(lc_test_kit PUBLIC lc_reference)
  target_sources(lc_test_support PRIVATE support/room_test.cpp support/host_program.cpp support/module_room.cpp)
endif()

# lc_add_test_suite(NAME LABEL sources...): one executable, its tests labelled LABEL.
function(lc_add_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lc_test_support GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
endfunction()

# The suites that need no Embree come first: the aarch64 cross build
# (scripts/cross_check.sh) builds only these.
lc_add_test_suite(unit_tests core unit/handle_pool_test.cpp unit/context_args_test.cpp unit/ktx_gl_names_test.cpp
                  unit/proxy_shapes_test.cpp unit/variant_key_test.cpp unit/probe_blending_test.cpp
                  unit/glossy_lobe_test.cpp unit/host_containers_test.cpp)
lc_add_test_suite(filter_tests bake unit/cubemap_filter_test.cpp)
lc_add_test_suite(gpu_mips_tests bake gl/gpu_mips_test.cpp)
lc_add_test_suite(platform_tests platform gl/platform_test.cpp)
add_library(lc_stability STATIC stability/extreme_matrix.cpp)
target_include_directories(lc_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lc_stability PUBLIC localcube_internal)
lc_add_test_suite(stability_tests stability stability/stability_test.cpp stability/obb_stability_test.cpp
                  stability/sphere_stability_test.cpp stability/gpu_stability_test.cpp)
target_link_libraries(stability_tests PRIVATE lc_stability)
lc_add_test_suite(gl_core_tests core gl/draw_test.cpp gl/api_errors_test.cpp gl/gl_state_test.cpp
                  gl/context_loss_test.cpp gl/draw_pipeline_test.cpp gl/prepare_test.cpp gl/debug_labels_test.cpp
                  gl/host_memory_test.cpp)

if(LC_TEST_WITH_EMBREE)
  target_sources(gl_core_tests PRIVATE gl/mesh_input_test.cpp)
  # The bench's static op counter (lc_spirv_cost, defined in bench/).
  lc_add_test_suite(spirv_cost_tests core unit/spirv_cost_test.cpp)
  target_link_libraries(spirv_cost_tests PRIVATE lc_spirv_cost)
  lc_add_test_suite(variant_tests shaders unit/variant_test.cpp shaders/glslang_validation_test.cpp
                    shaders/program_build_test.cpp shaders/uniform_block_test.cpp)
  lc_add_test_suite(reflection_tests reflection gl/reflection_test.cpp gl/obb_reflection_test.cpp gl/blend_test.cpp
                    gl/sphere_reflection_test.cpp gl/glossy_test.cpp gl/host_shader_test.cpp
                    unit/local_correction_test.cpp gl/cubemap_sources_test.cpp gl/material_test.cpp)
  lc_add_test_suite(refraction_tests refraction gl/refraction_test.cpp)
  lc_add_test_suite(solid_glass_tests refraction gl/solid_glass_test.cpp)
  lc_add_test_suite(glass_solids_tests refraction unit/glass_solids_test.cpp)
  # The host example's renderer (examples/host_shader), made here too when the
  # examples are not built.
  if(NOT TARGET host_renderer)
    add_subdirectory(${PROJECT_SOURCE_DIR}/examples/host_shader ${CMAKE_BINARY_DIR}/examples/host_shader)
  endif()
  lc_add_test_suite(host_example_tests reflection gl/host_example_test.cpp)
  target_link_libraries(host_example_tests PRIVATE host_renderer)
  lc_add_test_suite(bake_tests bake gl/bake_test.cpp)
  lc_add_test_suite(realtime_probe_tests bake gl/realtime_probe_test.cpp)
  lc_add_test_suite(bake_io_tests bake gl/ktx_test.cpp gl/memory_load_test.cpp)
  lc_add_test_suite(shadow_tests shadow gl/shadow_test.cpp)
  target_link_libraries(shadow_tests PRIVATE host_renderer)
  # The glTF scene tool (tools/gltf_scene, built with the examples where
  # tinygltf is found). Its tests write their glTF files at test time and
  # run the program; Debian's assimp-testmodels, where installed, adds its
  # glTF samples.
  if(TARGET lc_gltf)
    set(LC_ASSIMP_MODELS_DIR /usr/share/assimp/models CACHE PATH "assimp-testmodels' models (glTF2 samples)")
    lc_add_test_suite(gltf_scene_tests gltf gl/gltf_scene_test.cpp)
    target_link_libraries(gltf_scene_tests PRIVATE lc_gltf)
    target_compile_definitions(gltf_scene_tests PRIVATE LC_GLTF_SCENE_EXE="$<TARGET_FILE:gltf_scene>"
                               LC_ASSIMP_MODELS_DIR="${LC_ASSIMP_MODELS_DIR}")
    add_dependencies(gltf_scene_tests gltf_scene)
    add_test(NAME gltf_scene_help_exits_zero COMMAND gltf_scene --help)
    set_tests_properties(gltf_scene_help_exits_zero PROPERTIES LABELS gltf)
  endif()
endif()

# The header is C99: a C program built with every warning as an error, then run.
add_executable(c99_consumer c99/c99_consumer.c)
target_compile_options(c99_consumer PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
target_link_libraries(c99_consumer PRIVATE localcube)
add_test(NAME c99_header_compiles_and_links COMMAND c99_consumer)
set_tests_properties(c99_header_compiles_and_links PROPERTIES LABELS core)

# The shared library exports the lc_* API and nothing else.
add_test(NAME shared_library_exports_only_api
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:localcube> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.cmake)
set_tests_properties(shared_library_exports_only_api PROPERTIES LABELS core)

# ... and links no GL, EGL, GLES, OSMesa or X11 library: the host's loader
# supplies GL, so the same library serves EGL, OSMesa and Android.
add_test(NAME shared_library_links_no_gl_or_window_system
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:localcube> "-DBANNED=^lib(GL|GLX|EGL|GLES|OpenGL|OSMesa|X11|xcb)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_needed.cmake)
set_tests_properties(shared_library_links_no_gl_or_window_system PROPERTIES LABELS core)

# ... and allocates only through the host's callbacks (core/host_memory.h).
add_test(NAME module_allocates_only_through_the_host
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:localcube_static> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_allocations.cmake)
set_tests_properties(module_allocates_only_through_the_host PROPERTIES LABELS core)

add_subdirectory(demo)

# module/src keeps its layers' include rules (docs/architecture.md).
add_test(NAME module_layers_keep_their_include_rules
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/module/src -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(module_layers_keep_their_include_rules PROPERTIES LABELS core)

# ... and its SONAME follows the header's major.minor version.
add_test(NAME shared_library_soname_follows_the_api_version
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:localcube>
                 -DHEADER=${PROJECT_SOURCE_DIR}/module/include/localcube/localcube.h
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_soname.cmake)
set_tests_properties(shared_library_soname_follows_the_api_version PROPERTIES LABELS core)

# A 16384^2 cubemap under a 2 GiB address-space cap returns
# LC_ERROR_OUT_OF_MEMORY before GL sees it: a process of its own per backend,
# since the cap is the whole process's (77: the backend cannot start here).
add_executable(address_space_cap gl/address_space_cap.cpp)
target_link_libraries(address_space_cap PRIVATE localcube_static localcube_platform)
foreach(backend egl-surfaceless osmesa)
  string(REPLACE "-" "_" test_suffix ${backend})
  add_test(NAME cubemap_16384_under_2gib_cap/${test_suffix} COMMAND address_space_cap ${backend})
  set_tests_properties(cubemap_16384_under_2gib_cap/${test_suffix} PROPERTIES LABELS core SKIP_RETURN_CODE 77)
endforeach()
