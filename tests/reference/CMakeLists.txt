# The tests of the Embree ground truth (lc_reference, tools/reference/):
# its conventions against hand-computed answers.
# The parent normally provides these; repeating them is harmless.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(reference_tests reference_test.cpp)
target_compile_options(reference_tests PRIVATE -Wall -Wextra)
target_link_libraries(reference_tests PRIVATE lc_reference GTest::gtest_main)
gtest_discover_tests(reference_tests PROPERTIES LABELS reference DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
