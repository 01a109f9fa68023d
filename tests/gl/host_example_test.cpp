// The host example's own renderer (examples/host_shader/host_renderer.c: a C
// host with its own GLSL, vertex arrays, buffers and blocks, calling the
// module's GLSL library) held to lc_draw's thresholds against the Embree
// truth, on both backends: its mirror floor and its water plane. The
// control: the same renderer looking the ray up uncorrected, at least 5x worse.
#include <cstdio>

#include <glm/gtc/type_ptr.hpp>

#include "support/example_renderer.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

class HostExample : public RoomTest {
protected:
    void SetUp() override {
        RoomTest::SetUp();
        if (HasFatalFailure() || IsSkipped()) return;
        ASSERT_EQ(renderer_.init(platform_), "");
    }
    void TearDown() override {
        renderer_.destroy();
        RoomTest::TearDown();
    }

    // The renderer's draw of `surface` (as the host's mesh) from `camera`.
    RgbaImage host_draw(const lc_ref::Mesh& surface, const hs_material& material, const Camera& camera) {
        hs_view view{};
        std::memcpy(view.view_projection, glm::value_ptr(camera.view_projection()), sizeof view.view_projection);
        std::memcpy(view.eye, glm::value_ptr(camera.eye), sizeof view.eye);
        uint32_t room = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, cubemap_, &room), LC_OK);
        lc_platform_clear(platform_, 0, 0, 0, 1);
        renderer_.gl().Enable(GL_DEPTH_TEST);
        renderer_.draw(ctx_, surface, material, view, box_probe_, room);
        renderer_.gl().Disable(GL_DEPTH_TEST);
        EXPECT_EQ(log_.errors(), "");
        return RgbaImage{size_, size_, read_rgba8()};
    }

    // The host's look against the trace of `ray`, and the uncorrected control.
    void expect_host_matches_truth(const char* name, const lc_ref::Mesh& surface, hs_material material,
                                   const lc_ref::SecondaryRay& ray, const Camera& camera) {
        const Expected truth = trace(surface, ray, camera);
        const ImageError host =
            compare_rgb(host_draw(surface, material, camera), truth.image, truth.mask, kPixelThreshold);
        material.uncorrected = 1;
        const ImageError plain =
            compare_rgb(host_draw(surface, material, camera), truth.image, truth.mask, kPixelThreshold);
        std::printf("[ measured ] %s host renderer %s\n[ measured ] %s uncorrected   %s\n", name,
                    describe(host).c_str(), name, describe(plain).c_str());
        ASSERT_GT(host.pixels, size_t(size_) * size_ / 20) << name;
        EXPECT_LE(host.mean, kMaxMean) << name;
        EXPECT_LE(host.p99, kMaxP99) << name;
        EXPECT_GE(plain.mean, kControlRatio * host.mean) << name << ": the control, the ray uncorrected";
    }

    ExampleRenderer renderer_;
};

TEST_P(HostExample, ItsMirrorFloorMatchesTheTruth) {
    hs_material mirror{};
    mirror.look = HS_MIRROR;
    mirror.reflectivity = 1.0f;  // the reflection alone, as the truth traces it
    const lc_ref::Mesh floor = subdivided(floor_mirror(room_), 8);
    expect_host_matches_truth("mirror/front", floor, mirror, {lc_ref::SecondaryRay::Kind::kReflection},
                              {{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}});
    expect_host_matches_truth("mirror/corner", floor, mirror, {lc_ref::SecondaryRay::Kind::kReflection},
                              {{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}});
}

TEST_P(HostExample, ItsWaterPlaneMatchesTheTruth) {
    hs_material water{};
    water.look = HS_WATER;
    water.ior = 1.33f;
    const lc_ref::Mesh plane = water_plane(room_, 0.8f);
    // The refraction tests' views (tests/gl/refraction_test.cpp).
    expect_host_matches_truth("water/above", plane, water, {lc_ref::SecondaryRay::Kind::kRefraction, 1.33f},
                              {{0.2f, 2.0f, 1.5f}, {0.0f, 0.0f, -1.0f}});
    expect_host_matches_truth("water/corner", plane, water, {lc_ref::SecondaryRay::Kind::kRefraction, 1.33f},
                              {{-1.6f, 2.3f, -2.6f}, {1.5f, 0.0f, 1.0f}});
}

LC_INSTANTIATE_GL_TEST(HostExample);

}  // namespace
}  // namespace lc_test
