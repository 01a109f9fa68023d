# lc_measure: the measurement core the bench (bench/speed_accuracy) and the
# glTF scene tool share (measure.h, results.h), and the image error the tests
# assert with (image_error.h, through tests/support/images.h). No
# GoogleTest and nothing of tests/support: programs link it, not only tests.
# Users include it as "measure/measure.h".

# The plots are drawn from summary.csv by bench/plot_results.py with
# matplotlib; Debian's python3-matplotlib serves the system interpreter,
# which a python3 earlier in PATH (a virtual environment, pyenv) may not be,
# so draw_plots() tries the system one first, then python3 from PATH.
find_program(LC_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)

add_library(lc_measure STATIC image_error.cpp measure.cpp results.cpp)
target_include_directories(lc_measure PUBLIC ${PROJECT_SOURCE_DIR}/tools)
target_compile_options(lc_measure PRIVATE -Wall -Wextra)
target_link_libraries(lc_measure PUBLIC localcube_internal localcube_platform)
target_compile_definitions(lc_measure PRIVATE LC_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/bench/plot_results.py"
                           LC_SYSTEM_PYTHON3="${LC_SYSTEM_PYTHON3}")
