# The chess-room demo, run as a user would (label demo): the offscreen main
# job at a tiny size, its usage on a bad option, and the SDL2 viewer in a
# real window under Xvfb. demo_test.sh says what each one checks.
if(NOT TARGET chess_room)
  return()  # examples not built
endif()

add_executable(png_check png_check.c)
target_link_libraries(png_check PRIVATE PkgConfig::STB)
target_compile_options(png_check PRIVATE -Wall -Wextra)

set(LC_DEMO_TEST ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh)
set(LC_DEMO_OUT ${CMAKE_BINARY_DIR}/test-output/demo)

add_test(NAME demo_offscreen_writes_frames_sheet_and_comparisons
         COMMAND ${LC_DEMO_TEST} offscreen $<TARGET_FILE:chess_room> $<TARGET_FILE:png_check> ${LC_DEMO_OUT}/offscreen)
add_test(NAME demo_bad_option_exits_nonzero_with_usage
         COMMAND ${LC_DEMO_TEST} bad-option $<TARGET_FILE:chess_room>)
# Without SDL2 the viewer test still exists, and says why it skips.
set(LC_EXAMPLES $<TARGET_FILE:chess_room> $<TARGET_FILE:first_frame> $<TARGET_FILE:bake_probe>
                $<TARGET_FILE:host_shader>)
if(TARGET chess_viewer)
  set(LC_DEMO_VIEWER $<TARGET_FILE:chess_viewer>)
  list(APPEND LC_EXAMPLES $<TARGET_FILE:chess_viewer>)
else()
  set(LC_DEMO_VIEWER "")
endif()
add_test(NAME examples_help_exits_zero_with_usage COMMAND ${LC_DEMO_TEST} help ${LC_EXAMPLES})
add_test(NAME examples_misuse_exits_two_with_usage COMMAND ${LC_DEMO_TEST} misuse ${LC_EXAMPLES})
add_test(NAME examples_host_shader_draws_its_room
         COMMAND ${LC_DEMO_TEST} host $<TARGET_FILE:host_shader> $<TARGET_FILE:png_check> ${LC_DEMO_OUT}/host)
add_test(NAME demo_viewer_screenshot_under_xvfb
         COMMAND ${LC_DEMO_TEST} viewer "${LC_DEMO_VIEWER}" $<TARGET_FILE:png_check> ${LC_DEMO_OUT}/viewer)

set_tests_properties(demo_offscreen_writes_frames_sheet_and_comparisons demo_bad_option_exits_nonzero_with_usage
                     examples_help_exits_zero_with_usage examples_misuse_exits_two_with_usage examples_host_shader_draws_its_room
                     demo_viewer_screenshot_under_xvfb PROPERTIES LABELS demo SKIP_RETURN_CODE 77 TIMEOUT 180)
