# Measurements, not tests: programs that print tables for bench/results/.
add_executable(stability_table stability_table.cpp)
target_link_libraries(stability_table PRIVATE lc_stability)
