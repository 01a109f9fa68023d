// Locally corrected reflections in the textured box room, against the
// Embree ground truth, with the infinite cubemap as the control; and the
// shader's corrected direction against the C++ mirror.
#include <algorithm>
#include <cstdio>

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
    expect_local_beats_infinite("floor/corner", floor, mirror(), kReflection,
                                {{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}});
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

// Far from the origin (1e5 on every axis), with the origin's thresholds on
// the same view. Probe space absorbs an offset in the model matrix; vertices
// that sit far away themselves need the module's re-centring of each mesh
// at upload, and the same vertices drawn without it (the control) fail.
class FarFromOrigin : public RoomTest {
protected:
    void expect_as_at_origin(const std::string& name, const lc_ref::Mesh& surface, const AxisView& view) {
        const glm::dvec3 offset(1e5);
        const FarDraw origin = draw_far(surface, mirror(), kReflection, view, glm::dvec3(0.0), FarMode::kModelMatrix);
        const FarDraw in_model = draw_far(surface, mirror(), kReflection, view, offset, FarMode::kModelMatrix);
        const FarDraw in_vertices = draw_far(surface, mirror(), kReflection, view, offset, FarMode::kVertices);
        const FarDraw raw = draw_far(surface, mirror(), kReflection, view, offset, FarMode::kVerticesRaw);
        std::printf("[ measured ] %-12s at the origin        %s\n", name.c_str(), describe(origin.error).c_str());
        std::printf("[ measured ] %-12s offset in the model  %s\n", name.c_str(), describe(in_model.error).c_str());
        std::printf("[ measured ] %-12s offset in vertices   %s\n", name.c_str(), describe(in_vertices.error).c_str());
        std::printf("[ measured ] %-12s not re-centred       %s (%.1fx the origin's mean)\n", name.c_str(),
                    describe(raw.error).c_str(), raw.error.mean / std::max(origin.error.mean, 1e-9));
        for (const FarDraw* far : {&origin, &in_model, &in_vertices}) {
            const std::string what = name + (far == &origin     ? " (at the origin)"
                                             : far == &in_model ? " (offset in the model)"
                                                                : " (offset in vertices)");
            ASSERT_GT(far->error.pixels, size_t(size_) * size_ / 20) << what << ": the surface should fill the view";
            EXPECT_TRUE(far->error.mean <= kMaxMean && far->error.p99 <= kMaxP99)
                << what << ": " << describe(far->error) << "; images in "
                << write_failure_images(current_test_file_name() + "." + name, far->image, far->expected.image);
        }
        // Control: the same far vertices without re-centring miss the same thresholds.
        EXPECT_TRUE(raw.error.mean > kMaxMean || raw.error.p99 > kMaxP99)
            << name << ": not re-centred " << describe(raw.error) << " should fail where re-centred passes";
    }
};

// Looking along -z from near the +z wall, the window shifted down onto the floor.
TEST_P(FarFromOrigin, FloorMirrorMeetsTheOriginThresholds) {
    expect_as_at_origin("far/floor", floor_mirror(room_), {{0.5f, 1.5f, 1.75f}, {0, 0, -1}, {0, 1, 0}, {0.0f, -0.75f}});
}

// Looking along +x, the window shifted onto the sphere (as the "sphere/side" view sees it).
TEST_P(FarFromOrigin, SphereMeetsTheOriginThresholds) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    expect_as_at_origin("far/sphere", sphere(centre, 0.55f),
                        {{-1.5f, 1.5f, 1.5f}, {1, 0, 0}, {0, 1, 0}, {-0.375f, -0.25f}, 0.5f});
}

LC_INSTANTIATE_GL_TEST(FarFromOrigin);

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
        const ImageError per_fragment =
            compare_rgb(draw(surface, m, true, camera), expected.image, expected.mask, 24.0);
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

// Geometry partly outside the box: the vertex stage clamps the shaded point
// into the box once per vertex, so a triangle that leaves the box is shaded,
// inside it too, at points interpolated from its clamped corners. A floor
// twice the room's size as 2 triangles is seen squeezed into the box; the
// same floor cut into a grid is exact again wherever its cells are inside.
// (Measured: 2 triangles mean 52; 16x16 cells 0.24 on this view, which sees
// only floor inside the room, well away from the walls.)
class OutsideTheBox : public PerVertexReflection {};

TEST_P(OutsideTheBox, TrianglesLeavingTheBoxAreShadedAtClampedPointsAndAGridIsExact) {
    const glm::vec3 lo = room_.box_min, e = room_.box_max - room_.box_min;
    const lc_ref::Mesh wide =
        quad({lo.x - 0.5f * e.x, lo.y + 0.02f, lo.z + 1.5f * e.z}, {2.0f * e.x, 0, 0}, {0, 0, -2.0f * e.z});
    // From inside, looking steeply down at the floor's middle: every visible
    // fragment is inside the room.
    const Camera view{{0.4f, 2.2f, -0.4f}, {0.5f, 0.0f, -0.5f}, 40.0f};
    const Errors two = measure("wide floor of 2 triangles", wide, view);
    const Errors grid = measure("wide floor, 16x16 cells", subdivided(wide, 16), view);
    EXPECT_GE(two.per_fragment.mean, 10.0 * kMaxMean) << "the clamped corners must show on 2 triangles";
    EXPECT_LE(grid.per_fragment.mean, kMaxMean);
    EXPECT_LE(grid.per_fragment.p99, kMaxP99);
}

LC_INSTANTIATE_GL_TEST(OutsideTheBox);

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
