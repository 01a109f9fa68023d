// Locally corrected reflections in the textured box room, against the
// Embree ground truth, with the infinite cubemap as the control; and the
// shader's corrected direction against the C++ mirror.
#include "support/room_test.h"

namespace lc_test {
namespace {

lc_material mirror() {
    lc_material m{};
    m.reflectivity = 1.0f;  // pure environment: what the reflected ray sees
    return m;
}

const lc_ref::SecondaryRay kReflection{lc_ref::SecondaryRay::Kind::kReflection};

class LocalReflection : public RoomTest {};

TEST_P(LocalReflection, FloorMirrorMatchesGroundTruthFromThreeViews) {
    const lc_ref::Mesh floor = floor_mirror(room_);
    expect_local_beats_infinite("floor/front", floor, mirror(), kReflection, {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}});
    expect_local_beats_infinite("floor/corner", floor, mirror(), kReflection, {{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}});
    expect_local_beats_infinite("floor/low", floor, mirror(), kReflection, {{2.5f, 0.6f, 1.8f}, {-1.0f, 0.0f, -2.0f}});
}

TEST_P(LocalReflection, WallMirrorMatchesGroundTruthFromThreeViews) {
    const lc_ref::Mesh wall = wall_mirror(room_);
    expect_local_beats_infinite("wall/facing", wall, mirror(), kReflection, {{-1.5f, 1.3f, 0.0f}, {3.0f, 1.2f, -0.5f}});
    expect_local_beats_infinite("wall/high", wall, mirror(), kReflection, {{0.0f, 2.2f, 1.5f}, {3.0f, 1.0f, -1.0f}});
    expect_local_beats_infinite("wall/low", wall, mirror(), kReflection, {{1.0f, 0.5f, -2.5f}, {3.0f, 1.5f, 0.5f}});
}

TEST_P(LocalReflection, SphereMatchesGroundTruthFromThreeViews) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    const lc_ref::Mesh ball = sphere(centre, 0.55f);
    expect_local_beats_infinite("sphere/side", ball, mirror(), kReflection, {{-1.5f, 1.5f, 1.6f}, centre, 45.0f});
    expect_local_beats_infinite("sphere/above", ball, mirror(), kReflection, {{2.5f, 2.1f, -2.0f}, centre, 40.0f});
    expect_local_beats_infinite("sphere/below", ball, mirror(), kReflection, {{0.0f, 0.4f, 1.9f}, centre, 45.0f});
}

LC_INSTANTIATE_GL_TEST(LocalReflection);

class ReflectionMirror : public RoomTest {
protected:
    ReflectionMirror() {
        size_ = 64;
        color_format_ = LC_PLATFORM_COLOR_RGBA32F;
    }
};

// The corrected lookup direction the shader computes equals the C++
// mirror's within 1e-5 relative, fragment by fragment.
TEST_P(ReflectionMirror, ShaderDirectionEqualsCppMirror) { expect_shader_equals_mirror(mirror()); }

LC_INSTANTIATE_GL_TEST(ReflectionMirror);

}  // namespace
}  // namespace lc_test
