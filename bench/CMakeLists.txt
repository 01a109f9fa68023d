# Measurements, not tests: programs that print tables for bench/results/.
add_executable(stability_table stability_table.cpp)
target_link_libraries(stability_table PRIVATE lc_stability)

# Speed against accuracy of every technique and knob, against the Embree
# ground truth; shares the tests' scenes through lc_test_support and the
# extreme matrix (precision rows) through lc_stability.
find_program(LC_SPIRV_OPT spirv-opt)
find_program(LC_SPIRV_DIS spirv-dis)
add_executable(speed_accuracy speed_accuracy.cpp plot.cpp)
target_link_libraries(speed_accuracy PRIVATE lc_test_support lc_stability)
target_compile_definitions(speed_accuracy PRIVATE LC_SPIRV_OPT="${LC_SPIRV_OPT}" LC_SPIRV_DIS="${LC_SPIRV_DIS}")

# The host-state guard's cost per draw (restore, skip, one lc_begin/lc_end
# pass); self-contained: the module and the offscreen platform only.
add_executable(guard_cost guard_cost.cpp)
target_link_libraries(guard_cost PRIVATE localcube_internal localcube_platform)
