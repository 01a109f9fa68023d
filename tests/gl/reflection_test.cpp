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

// Per-vertex correction: measured against the same truth, next to the
// per-fragment correction of the same view; fine where the correction is
// close to linear across a triangle, broken across large ones.
class PerVertexReflection : public RoomTest {
protected:
    struct Errors {
        ImageError per_vertex, per_fragment;
    };
    Errors measure(const std::string& view, const lc_ref::Mesh& surface, const Camera& camera) {
        const Expected expected = trace(surface, kReflection, camera);
        lc_material m = mirror();
        const ImageError per_fragment = compare_rgb(draw(surface, m, true, camera), expected.image, expected.mask, 24.0);
        m.correction = LC_CORRECTION_PER_VERTEX;
        const ImageError per_vertex = compare_rgb(draw(surface, m, true, camera), expected.image, expected.mask, 24.0);
        std::printf("[ measured ] %-24s per vertex %s\n[ measured ] %-24s per fragment %s\n", view.c_str(),
                    describe(per_vertex).c_str(), view.c_str(), describe(per_fragment).c_str());
        return {per_vertex, per_fragment};
    }
};

// The error falls as the triangles shrink: measured mean 2.9 on the 48x96
// sphere, and on the floor 2.5 at 32x32 quads, 1.3 at 64x64 (0-255, vs the
// per-fragment 0.4-0.5 on the same views).
TEST_P(PerVertexReflection, ConvergesAsTrianglesShrink) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    const Errors ball = measure("sphere 48x96", sphere(centre, 0.55f), {{-1.5f, 1.5f, 1.6f}, centre, 45.0f});
    const Camera floor_view{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};
    const Errors coarse = measure("floor 8x8 quads", subdivided(floor_mirror(room_), 8), floor_view);
    const Errors fine = measure("floor 32x32 quads", subdivided(floor_mirror(room_), 32), floor_view);
    const Errors finer = measure("floor 64x64 quads", subdivided(floor_mirror(room_), 64), floor_view);
    EXPECT_LE(ball.per_vertex.mean, 4.0);
    EXPECT_LE(finer.per_vertex.mean, 2.0);
    EXPECT_LT(finer.per_vertex.mean, fine.per_vertex.mean);
    EXPECT_LT(fine.per_vertex.mean, 0.5 * coarse.per_vertex.mean);
    EXPECT_GE(ball.per_vertex.mean, ball.per_fragment.mean) << "per fragment is the exact one";
}

TEST_P(PerVertexReflection, BreaksAcrossLargeTriangles) {
    const Errors quad = measure("floor of 2 triangles", floor_mirror(room_), {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}});
    EXPECT_LE(quad.per_fragment.mean, kMaxMean);
    EXPECT_GE(quad.per_vertex.mean, 5.0 * quad.per_fragment.mean) << "interpolating across 2 triangles must show";
}

LC_INSTANTIATE_GL_TEST(PerVertexReflection);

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
