# Measurements, not tests: programs that print tables for bench/results/.
add_executable(stability_table stability_table.cpp)
target_compile_options(stability_table PRIVATE -Wall -Wextra)
target_link_libraries(stability_table PRIVATE lc_stability)

# The static op counter of speed_accuracy, standalone so that its unit test
# (tests/unit/spirv_cost_test.cpp, suite spirv_cost_tests) checks it on known SPIR-V.
find_program(LC_SPIRV_AS spirv-as)
find_program(LC_SPIRV_OPT spirv-opt)
find_program(LC_SPIRV_DIS spirv-dis)
find_program(LC_SPIRV_VAL spirv-val)
add_library(lc_spirv_cost STATIC speed_accuracy/spirv_cost.cpp)
target_include_directories(lc_spirv_cost PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/speed_accuracy)
target_compile_options(lc_spirv_cost PRIVATE -Wall -Wextra)
target_compile_definitions(lc_spirv_cost PUBLIC LC_GLSLANG_VALIDATOR="${LC_GLSLANG_VALIDATOR}"
                           LC_SPIRV_AS="${LC_SPIRV_AS}" LC_SPIRV_OPT="${LC_SPIRV_OPT}" LC_SPIRV_DIS="${LC_SPIRV_DIS}"
                           LC_SPIRV_VAL="${LC_SPIRV_VAL}")

# Speed against accuracy of every technique and knob, against the Embree
# ground truth; shares the tests' scenes through lc_test_kit (no GoogleTest:
# it is a program, not a test), the extreme matrix (precision rows) through
# lc_stability, and times and writes its rows with lc_measure (tools/measure/). One file per role, see speed_accuracy/main.cpp.
add_executable(speed_accuracy speed_accuracy/main.cpp speed_accuracy/harness.cpp speed_accuracy/reflection.cpp
               speed_accuracy/refraction.cpp speed_accuracy/shadows.cpp speed_accuracy/scaling.cpp
               speed_accuracy/bake.cpp speed_accuracy/precision.cpp speed_accuracy/static_costs.cpp
               speed_accuracy/targets.cpp speed_accuracy/report.cpp)
target_include_directories(speed_accuracy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(speed_accuracy PRIVATE -Wall -Wextra)
target_link_libraries(speed_accuracy PRIVATE lc_test_kit lc_measure lc_stability lc_spirv_cost)

# The host-state guard's cost per draw (restore, skip, one lc_begin/lc_end
# pass); self-contained: the module and the offscreen platform only.
add_executable(guard_cost guard_cost.cpp)
target_link_libraries(guard_cost PRIVATE localcube_internal localcube_platform)

# The bench, the kit it shares with the tests, and the libraries programs
# link (the measurement core, the ground truth) hold no GoogleTest.
add_test(NAME bench_links_no_gtest
         COMMAND ${CMAKE_COMMAND}
                 "-DFILES=$<TARGET_FILE:speed_accuracy>;$<TARGET_FILE:lc_test_kit>;$<TARGET_FILE:lc_measure>;$<TARGET_FILE:lc_reference>"
                 -P ${PROJECT_SOURCE_DIR}/tests/check_no_gtest.cmake)
set_tests_properties(bench_links_no_gtest PROPERTIES LABELS core)

# The chess room's first frame against its steady frame: cold, after
# lc_prepare, and with a warm program-binary cache. Drives the room through
# the demo's own scene and frame code (examples/chess_room).
if(TARGET chess_room_common)
  add_executable(frame_hitch frame_hitch.cpp)
  target_include_directories(frame_hitch PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  target_compile_options(frame_hitch PRIVATE -Wall -Wextra)
  target_link_libraries(frame_hitch PRIVATE chess_room_common)
endif()
