#include "support/room_test.h"

#include "support/mirror_check.h"

#include <cstdio>
#include <cstdlib>

#include <glm/gtc/type_ptr.hpp>

namespace lc_test {

const lc_ref::Scene& RoomTest::environment() {
    static const lc_ref::Scene* scene = [] {
        auto* s = new lc_ref::Scene();
        add_room_walls(Room{}, s);
        return s;
    }();
    return *scene;
}

const std::vector<std::vector<uint8_t>>& RoomTest::cubemap_faces() {
    // 2x2 rays per texel, so the cubemap is the walls' area average, as a bake with filtering would be.
    static const auto faces = lc_ref::render_cubemap(environment(), Room{}.capture, kCubemapSize, 2);
    return faces;
}

void RoomTest::SetUp() {
    GlTest::SetUp();
    if (IsSkipped() || HasFailure()) return;
    ASSERT_TRUE(make_context());
    ASSERT_EQ(create_module_cubemap(ctx_, cubemap_faces(), kCubemapSize, &cubemap_), LC_OK) << log_.errors();
    ASSERT_EQ(create_room_probe(ctx_, room_, cubemap_, true, &box_probe_), LC_OK) << log_.errors();
    ASSERT_EQ(create_room_probe(ctx_, room_, cubemap_, false, &infinite_probe_), LC_OK) << log_.errors();
}

void RoomTest::use_cubemap(lc_cubemap cubemap) {
    ASSERT_EQ(lc_probe_destroy(ctx_, box_probe_), LC_OK);
    ASSERT_EQ(lc_probe_destroy(ctx_, infinite_probe_), LC_OK);
    ASSERT_EQ(create_room_probe(ctx_, room_, cubemap, true, &box_probe_), LC_OK) << log_.errors();
    ASSERT_EQ(create_room_probe(ctx_, room_, cubemap, false, &infinite_probe_), LC_OK) << log_.errors();
}

RgbaImage RoomTest::draw(const lc_ref::Mesh& surface, lc_material material, bool local, const Camera& camera) {
    lc_mesh mesh{0};
    EXPECT_EQ(create_module_mesh(ctx_, surface, &mesh), LC_OK) << log_.errors();
    lc_draw_desc d{};
    d.mesh = mesh;
    d.material = material;
    d.material.environment = local ? box_probe_ : infinite_probe_;
    const glm::mat4 vp = camera.view_projection();
    std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    lc_platform_clear(platform_, 0, 0, 0, 1);
    EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
    return RgbaImage{size_, size_, read_rgba8()};
}

RoomTest::Expected RoomTest::trace(const lc_ref::Mesh& surface, const lc_ref::SecondaryRay& ray, const Camera& camera) {
    lc_ref::Scene surfaces;
    surfaces.add_mesh(surface);
    surfaces.commit();
    const lc_ref::Image image = lc_ref::trace(surfaces, environment(), reference_view(camera, size_), ray);
    return Expected{RgbaImage{size_, size_, image.rgba8()}, erode(image.mask, size_, size_)};
}

void RoomTest::expect_local_beats_infinite(const std::string& view, const lc_ref::Mesh& surface, lc_material material,
                                           const lc_ref::SecondaryRay& ray, const Camera& camera) {
    const Expected expected = trace(surface, ray, camera);
    const RgbaImage local = draw(surface, material, true, camera);
    const RgbaImage infinite = draw(surface, material, false, camera);
    const ImageError e_local = compare_rgb(local, expected.image, expected.mask, kPixelThreshold);
    const ImageError e_infinite = compare_rgb(infinite, expected.image, expected.mask, kPixelThreshold);
    std::printf("[ measured ] %-28s local    %s\n[ measured ] %-28s infinite %s\n", view.c_str(),
                describe(e_local).c_str(), view.c_str(), describe(e_infinite).c_str());

    if (std::getenv("LC_TEST_WRITE_IMAGES")) {  // to look at passing comparisons too
        write_failure_images(current_test_file_name() + "." + view + ".local", local, expected.image);
        write_failure_images(current_test_file_name() + "." + view + ".infinite", infinite, expected.image);
    }
    ASSERT_GT(e_local.pixels, size_t(size_) * size_ / 20) << view << ": the surface should fill a good part of the view";
    const bool ok = e_local.mean <= kMaxMean && e_local.p99 <= kMaxP99;
    EXPECT_TRUE(ok) << view << ": local correction vs ground truth: " << describe(e_local) << "; images in "
                    << write_failure_images(current_test_file_name() + "." + view, local, expected.image);
    // Control: without the correction the same view must be far worse.
    EXPECT_GE(e_infinite.mean, kControlRatio * e_local.mean)
        << view << ": infinite " << describe(e_infinite) << " vs local " << describe(e_local);
}

void RoomTest::expect_shader_equals_mirror(lc_material material) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    lc_mesh mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, sphere(centre, 0.55f), &mesh), LC_OK) << log_.errors();
    const Camera camera{{-1.5f, 1.5f, 1.6f}, centre, 45.0f};
    lc_draw_desc d{};
    d.mesh = mesh;
    d.material = material;
    d.material.environment = box_probe_;
    const glm::mat4 vp = camera.view_projection();
    std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    const MirrorCheck check = check_against_mirror(ctx_, platform_, d, room_);
    ASSERT_EQ(check.error, "") << log_.errors();
    std::printf("[ measured ] %zu fragments, largest relative difference %.3g\n", check.fragments, check.max_relative);
    EXPECT_GT(check.fragments, 500u);
    EXPECT_EQ(check.non_finite, 0u);
    EXPECT_LE(check.max_relative, 1e-5);
}

}  // namespace lc_test
