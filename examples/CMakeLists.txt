# Small programs that use the module only through its public C API, as a
# host engine would.
# The one option parser of every example (getopt_long, usage from the same table).
add_library(examples_cli STATIC common/cli.c)
target_include_directories(examples_cli PUBLIC common)
target_link_libraries(examples_cli PUBLIC localcube_platform)
target_compile_options(examples_cli PRIVATE -Wall -Wextra)

add_executable(first_frame first_frame.c)
target_link_libraries(first_frame PRIVATE localcube localcube_platform examples_cli m)
target_compile_options(first_frame PRIVATE -Wall -Wextra)

add_executable(bake_probe bake_probe.c)
target_link_libraries(bake_probe PRIVATE localcube localcube_platform examples_cli)
target_compile_options(bake_probe PRIVATE -Wall -Wextra)

# The chess room: one scene description and one render loop, shared by the
# offscreen main job (chess_room) and the interactive viewer (chess_viewer).
add_library(chess_room_common STATIC chess_room/scene.c chess_room/render.c chess_room/options.c
            chess_room/image.c)
target_link_libraries(chess_room_common PUBLIC localcube localcube_platform examples_cli m)
target_compile_options(chess_room_common PRIVATE -Wall -Wextra)

add_executable(chess_room chess_room/chess_room.c)
target_link_libraries(chess_room PRIVATE chess_room_common)
target_compile_options(chess_room PRIVATE -Wall -Wextra)

# The viewer needs a window: built only where SDL2 is found (Debian:
# libsdl2-dev), by its CMake package or else by pkg-config.
find_package(SDL2 CONFIG QUIET)
if(TARGET SDL2::SDL2)
  set(LC_SDL2_TARGET SDL2::SDL2)
else()
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(LC_SDL2 QUIET IMPORTED_TARGET sdl2)
  endif()
  if(LC_SDL2_FOUND)
    set(LC_SDL2_TARGET PkgConfig::LC_SDL2)
  endif()
endif()
if(LC_SDL2_TARGET)
  add_executable(chess_viewer chess_room/chess_viewer.c)
  target_link_libraries(chess_viewer PRIVATE chess_room_common ${LC_SDL2_TARGET})
  target_compile_options(chess_viewer PRIVATE -Wall -Wextra)
else()
  message(STATUS "chess_viewer not built: SDL2 not found (Debian: libsdl2-dev)")
endif()

# A host with its own shaders calling the module's GLSL library.
add_subdirectory(host_shader)
