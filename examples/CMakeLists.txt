# Small programs that use the module only through its public C API, as a
# host engine would.
add_executable(first_frame first_frame.c)
target_link_libraries(first_frame PRIVATE localcube localcube_platform m)
target_compile_options(first_frame PRIVATE -Wall -Wextra)

add_executable(bake_probe bake_probe.c)
target_link_libraries(bake_probe PRIVATE localcube localcube_platform)
target_compile_options(bake_probe PRIVATE -Wall -Wextra)
