# Libraries for programs, not only tests: the Embree ground truth
# (lc_reference) and the measurement core (lc_measure) that the bench and
# the glTF scene tool share. Before tests/ and bench/, which link them.
# lc_measure needs no Embree: the tests' image comparison lives in it, so it
# is built for the suites without the ground truth too (the aarch64 cross build).
add_subdirectory(measure)
if(LC_TEST_WITH_EMBREE)
  add_subdirectory(reference)
endif()
