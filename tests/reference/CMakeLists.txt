# The Embree ground-truth renderer (lc_reference) and its own tests.
# Users include it as "reference/reference.h".
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
find_path(LC_REF_GLM glm/glm.hpp REQUIRED)
# The parent normally provides these; repeating them is harmless.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(lc_reference STATIC texture_sampling.cpp scene.cpp tracing.cpp glossy_tracing.cpp cubemap_render.cpp
            light_visibility.cpp)
target_include_directories(lc_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${LC_REF_GLM})
target_compile_options(lc_reference PRIVATE -Wall -Wextra)
target_link_libraries(lc_reference PUBLIC embree Threads::Threads)

add_executable(reference_tests reference_test.cpp)
target_compile_options(reference_tests PRIVATE -Wall -Wextra)
target_link_libraries(reference_tests PRIVATE lc_reference GTest::gtest_main)
gtest_discover_tests(reference_tests PROPERTIES LABELS reference DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
