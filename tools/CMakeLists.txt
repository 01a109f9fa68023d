# Libraries for programs, not only tests: the Embree ground truth
# (lc_reference), which the tests, the bench and the glTF scene tool link.
# Before tests/ and bench/, which link it.
if(LC_TEST_WITH_EMBREE)
  add_subdirectory(reference)
endif()
