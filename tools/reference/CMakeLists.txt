# The Embree ground-truth renderer (lc_reference): the tests compare the
# module against it, and programs (the bench, the glTF scene tool) link it
# too, so it needs nothing of the tests (no GoogleTest). Its own tests are
# tests/reference/. Users include it as "reference/reference.h".
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)
find_path(LC_REF_GLM glm/glm.hpp REQUIRED)

add_library(lc_reference STATIC texture_sampling.cpp scene.cpp tracing.cpp glossy_tracing.cpp cubemap_render.cpp
            light_visibility.cpp)
target_include_directories(lc_reference PUBLIC ${PROJECT_SOURCE_DIR}/tools ${LC_REF_GLM})
target_compile_options(lc_reference PRIVATE -Wall -Wextra)
target_link_libraries(lc_reference PUBLIC embree Threads::Threads)
