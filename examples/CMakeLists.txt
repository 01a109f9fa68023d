# Small programs that use the module only through its public C API, as a
# host engine would.
add_executable(first_frame first_frame.c)
target_link_libraries(first_frame PRIVATE localcube localcube_platform m)
target_compile_options(first_frame PRIVATE -Wall -Wextra)
