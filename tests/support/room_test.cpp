#include "support/room_test.h"

#include "support/mirror_check.h"

#include "core/context.h"
#include "render/draw.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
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
    return draw_with(surface, material, local ? box_probe_ : infinite_probe_, camera);
}

RgbaImage RoomTest::draw_with(const lc_ref::Mesh& surface, lc_material material, lc_probe probe, const Camera& camera,
                              bool blended) {
    lc_mesh mesh{0};
    EXPECT_EQ(create_module_mesh(ctx_, surface, &mesh), LC_OK) << log_.errors();
    lc_draw_desc d{};
    d.mesh = mesh;
    d.material = material;
    if (blended) {
        d.material.blending = LC_BLENDING_INFLUENCES;
        d.blend_probes[0] = probe;
        d.blend_probes[1] = blend_partner_;
    } else {
        d.material.environment = probe;
    }
    aim(camera, &d);
    if (blended)  // not the probe read alone: the partner's influence reaches the draw
        EXPECT_TRUE(lc::detail::variant_for(ctx_, d) & lc::detail::kVariantBlendTwo) << "the draw should blend two";
    lc_platform_clear(platform_, 0, 0, 0, 1);
    EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
    return RgbaImage{size_, size_, read_rgba8()};
}

void RoomTest::make_blend_partner(glm::vec3 centre) {
    lc_probe_desc d{};
    d.cubemap = cubemap_;
    d.proxy = LC_PROXY_BOX;
    d.label = "blend partner";
    for (int axis = 0; axis < 3; ++axis) {
        d.position[axis] = centre[axis];
        d.box_min[axis] = centre[axis] - 0.5f;
        d.box_max[axis] = centre[axis] + 0.5f;
        d.influence.sphere_center[axis] = centre[axis];
    }
    d.influence.shape = LC_INFLUENCE_SPHERE;
    d.influence.sphere_radius = 0.5f;
    d.influence.priority = -1;
    ASSERT_EQ(lc_probe_create(ctx_, &d, &blend_partner_), LC_OK) << log_.errors();
}

RoomTest::Expected RoomTest::trace(const lc_ref::Mesh& surface, const lc_ref::SecondaryRay& ray, const Camera& camera) {
    return trace(environment(), surface, ray, camera);
}

RoomTest::Expected RoomTest::trace(const lc_ref::Scene& environment, const lc_ref::Mesh& surface,
                                   const lc_ref::SecondaryRay& ray, const Camera& camera) {
    lc_ref::Scene surfaces;
    surfaces.add_mesh(surface);
    surfaces.commit();
    const lc_ref::Image image = lc_ref::trace(surfaces, environment, reference_view(camera, size_), ray);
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
    ASSERT_GT(e_local.pixels, size_t(size_) * size_ / 20)
        << view << ": the surface should fill a good part of the view";
    const bool ok = e_local.mean <= kMaxMean && e_local.p99 <= kMaxP99;
    EXPECT_TRUE(ok) << view << ": local correction vs ground truth: " << describe(e_local) << "; images in "
                    << write_failure_images(current_test_file_name() + "." + view, local, expected.image);
    // Control: without the correction the same view must be far worse.
    EXPECT_GE(e_infinite.mean, kControlRatio * e_local.mean)
        << view << ": infinite " << describe(e_infinite) << " vs local " << describe(e_local);
}

void RoomTest::expect_candidate_beats_controls(const std::string& view, const lc_ref::Scene& environment,
                                               const lc_ref::Mesh& surface, const Camera& camera,
                                               const std::vector<NamedProbe>& probes, lc_correction correction) {
    const Expected truth =
        trace(environment, surface, lc_ref::SecondaryRay{lc_ref::SecondaryRay::Kind::kReflection}, camera);
    const RgbaImage& expected = truth.image;
    const std::vector<uint8_t>& mask = truth.mask;
    std::vector<ImageError> error;
    std::vector<RgbaImage> image;
    for (const NamedProbe& p : probes) {
        lc_material mirror{};
        mirror.reflectivity = 1.0f;  // what the reflected ray sees
        mirror.correction = correction;
        image.push_back(draw_with(surface, mirror, p.probe, camera, p.blended));
        error.push_back(compare_rgb(image.back(), expected, mask, kPixelThreshold));
        std::printf("[ measured ] %-16s %-13s %s\n", view.c_str(), p.name, describe(error.back()).c_str());
        if (std::getenv("LC_TEST_WRITE_IMAGES"))  // to look at passing comparisons too
            write_failure_images(current_test_file_name() + "." + view + "." + p.name, image.back(), expected);
    }
    const ImageError& candidate = error[0];
    ASSERT_GT(candidate.pixels, size_t(size_) * size_ / 20)
        << view << ": the surface should fill a good part of the view";
    EXPECT_TRUE(candidate.mean <= kMaxMean && candidate.p99 <= kMaxP99)
        << view << ": " << probes[0].name << " vs ground truth: " << describe(candidate) << "; images in "
        << write_failure_images(current_test_file_name() + "." + view, image[0], expected);
    for (size_t k = 1; k < probes.size(); ++k)
        EXPECT_GE(error[k].mean, kControlRatio * candidate.mean)
            << view << ": " << probes[k].name << " " << describe(error[k]) << " vs " << probes[0].name << " "
            << describe(candidate);
}

namespace {

// `v` rounded to float. Through a volatile, since GCC 12 at -O2 was seen to
// carry a vectorised double-to-float conversion on unrounded, which here
// would quietly undo the very rounding the far tests are about.
float to_float(double v) {
    volatile float f = float(v);
    return f;
}

// `p` moved by `offset` and rounded to float, as a host far away stores it.
glm::vec3 far_float(glm::vec3 p, glm::dvec3 offset) {
    return {to_float(p.x + offset.x), to_float(p.y + offset.y), to_float(p.z + offset.z)};
}

// The test hook to the path before re-centring: puts the mesh's centre back
// into its stored positions (exactly: each is float(host - centre) with the
// difference exact) and uploads them as the host gave them.
void undo_recentring(lc_context* ctx, lc_mesh handle) {
    lc::detail::Mesh* mesh = ctx->meshes.get(handle.id);
    ASSERT_NE(mesh, nullptr);
    for (size_t i = 0; i < mesh->positions.size(); ++i)
        mesh->positions[i] = to_float(double(mesh->positions[i]) + mesh->centre[int(i % 3)]);
    mesh->centre = glm::dvec3(0.0);
    mesh->destroy_gl(ctx->gl);
    ASSERT_TRUE(mesh->upload(ctx->gl));
}

// A far float moved back to the origin: exact (the difference of nearby floats).
glm::vec3 back_home(glm::vec3 far, glm::dvec3 offset) { return glm::vec3(glm::dvec3(far) - offset); }

}  // namespace

glm::dmat4 RoomTest::AxisView::view_projection(glm::dvec3 offset) const {
    const glm::dvec3 f(forward), u(up), r = glm::cross(f, u), e = glm::dvec3(eye) + offset;
    glm::dmat4 view(1.0);  // rows right, up, back; column-major
    for (int i = 0; i < 3; ++i) {
        view[i][0] = r[i];
        view[i][1] = u[i];
        view[i][2] = -f[i];
    }
    view[3] = glm::dvec4(-glm::dot(r, e), -glm::dot(u, e), glm::dot(f, e), 1.0);
    // Off-axis perspective: x_clip = (x + shift.x z) / half, w = -z (view space looks down -z).
    const double n = 0.05, fa = 50.0, h = half;
    glm::dmat4 projection(0.0);
    projection[0][0] = projection[1][1] = 1.0 / h;
    projection[2][0] = double(shift.x) / h;
    projection[2][1] = double(shift.y) / h;
    projection[2][2] = -(fa + n) / (fa - n);
    projection[2][3] = -1.0;
    projection[3][2] = -2.0 * fa * n / (fa - n);
    return projection * view;
}

RoomTest::FarDraw RoomTest::draw_far(const lc_ref::Mesh& surface, const lc_material& material,
                                     const lc_ref::SecondaryRay& ray, const AxisView& view, glm::dvec3 offset,
                                     FarMode mode) {
    FarDraw out;
    // The probe: box and capture point moved and rounded to float, and a
    // cubemap traced from where the rounded capture point really is.
    const glm::vec3 capture = far_float(room_.capture, offset);
    static glm::vec3 traced_from(NAN);
    static std::vector<std::vector<uint8_t>> faces;
    if (!(back_home(capture, offset) == traced_from)) {
        traced_from = back_home(capture, offset);
        faces = lc_ref::render_cubemap(environment(), traced_from, kCubemapSize, 2);
    }
    lc_cubemap cubemap{0};
    lc_probe probe{0};
    EXPECT_EQ(create_module_cubemap(ctx_, faces, kCubemapSize, &cubemap), LC_OK) << log_.errors();
    lc_probe_desc probe_desc{};
    probe_desc.cubemap = cubemap;
    probe_desc.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        probe_desc.position[i] = capture[i];
        probe_desc.box_min[i] = far_float(room_.box_min, offset)[i];
        probe_desc.box_max[i] = far_float(room_.box_max, offset)[i];
    }
    probe_desc.label = "far room (box)";
    EXPECT_EQ(lc_probe_create(ctx_, &probe_desc, &probe), LC_OK) << log_.errors();

    // The mesh, and the same triangles at the origin for the reference.
    lc_ref::Mesh far_surface = surface, home_surface = surface;
    glm::dmat4 model(1.0);
    if (mode == FarMode::kModelMatrix) {
        model = glm::translate(glm::dmat4(1.0), offset);
    } else {
        for (size_t i = 0; i < surface.positions.size(); ++i) {
            far_surface.positions[i] = far_float(surface.positions[i], offset);
            home_surface.positions[i] = back_home(far_surface.positions[i], offset);
        }
    }
    lc_mesh mesh{0};
    EXPECT_EQ(create_module_mesh(ctx_, far_surface, &mesh), LC_OK) << log_.errors();
    if (mode == FarMode::kVerticesRaw) undo_recentring(ctx_, mesh);

    lc_draw_desc d{};
    d.mesh = mesh;
    d.material = material;
    d.material.environment = probe;
    for (int i = 0; i < 16; ++i) d.model[i] = to_float(glm::value_ptr(model)[i]);
    // The view: its x, y and w rows must survive the rounding to float
    // unchanged (the depth row only orders fragments).
    const glm::dmat4 view_projection = view.view_projection(offset);
    for (int i = 0; i < 16; ++i) {
        d.view_projection[i] = to_float(glm::value_ptr(view_projection)[i]);
        if (i % 4 != 2) {
            EXPECT_EQ(double(d.view_projection[i]), glm::value_ptr(view_projection)[i])
                << "the view is not exact in float at this offset";
        }
    }
    const glm::vec3 eye = far_float(view.eye, offset);
    std::copy_n(glm::value_ptr(eye), 3, d.camera_position);
    lc_platform_clear(platform_, 0, 0, 0, 1);
    EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    out.image = RgbaImage{size_, size_, read_rgba8()};
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
    EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
    EXPECT_EQ(lc_cubemap_destroy(ctx_, cubemap), LC_OK);

    lc_ref::Scene surfaces;
    surfaces.add_mesh(home_surface);
    surfaces.commit();
    lc_ref::View home_view;
    home_view.view_projection = glm::mat4(view.view_projection(glm::dvec3(0.0)));
    home_view.eye = back_home(eye, offset);
    home_view.width = home_view.height = size_;
    const lc_ref::Image traced = lc_ref::trace(surfaces, environment(), home_view, ray);
    out.expected = Expected{RgbaImage{size_, size_, traced.rgba8()}, erode(traced.mask, size_, size_)};
    out.error = compare_rgb(out.image, out.expected.image, out.expected.mask, kPixelThreshold);
    return out;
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
    aim(camera, &d);
    expect_draw_equals_mirror(d, nullptr);
    EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
}

void RoomTest::expect_draw_equals_mirror(const lc_draw_desc& d, const glm::dquat* obb_orientation, const Dome* dome) {
    const MirrorCheck check = check_against_mirror(ctx_, platform_, d, room_, obb_orientation, dome);
    ASSERT_EQ(check.error, "") << log_.errors();
    std::printf("[ measured ] %zu fragments, largest relative difference %.3g\n", check.fragments, check.max_relative);
    EXPECT_GT(check.fragments, 500u);
    EXPECT_EQ(check.non_finite, 0u);
    EXPECT_EQ(check.outside, 0u);
    EXPECT_LE(check.max_relative, 1e-5);
}

}  // namespace lc_test
