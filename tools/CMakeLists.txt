# Libraries and programs beside the module, built before tests/ and bench/,
# which link them: the measurement core (lc_measure) that the bench and the
# glTF scene tool share, the Embree ground truth (lc_reference), and the glTF
# scene tool. lc_measure needs no Embree: the tests' image comparison lives
# in it, so it is built for the suites without the ground truth too (the
# aarch64 cross build).
add_subdirectory(measure)
if(LC_TEST_WITH_EMBREE)
  add_subdirectory(reference)
  # A program on the module, the platform library and the ground truth.
  if(LC_BUILD_EXAMPLES)
    add_subdirectory(gltf_scene)
  endif()
endif()
