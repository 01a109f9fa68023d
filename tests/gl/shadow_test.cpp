// Dynamic soft shadows from a local cubemap, and shadow maps for dynamic
// casters, against the Embree reference's light visibility, in a room whose
// +x wall has two windows and whose light is outside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <GLES3/gl3.h>

#include "core/context.h"
#include "render/draw.h"
#include "support/example_renderer.h"
#include "support/gl_fixture.h"
#include "support/host_program.h"
#include "support/images.h"
#include "support/shadow_room.h"

namespace lc_test {
namespace {

// Light positions outside the windows, each throwing patches onto the floor.
const glm::vec3 kLights[] = {{5.0f, 3.5f, 0.5f}, {4.5f, 3.0f, -1.5f}, {6.0f, 4.5f, 1.2f}};

// Where the room is seen from: the floor and the far walls, where the light falls.
const Camera kView{{-1.8f, 2.3f, 0.1f}, {0.6f, 0.0f, 0.2f}, 75.0f};

class Shadows : public GlTest {
protected:
    static constexpr uint32_t kImageSize = 128;
    static constexpr int kBakeSize = 256;

    Shadows() { size_ = kImageSize; }

    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context(0, loader_));
        for (const lc_ref::Mesh& m : shadow_room_meshes(room_)) {
            lc_mesh mesh;
            ASSERT_EQ(create_module_mesh(ctx_, m, &mesh), LC_OK) << log_.errors();
            meshes_.push_back(mesh);
            truth_room_.add_mesh(m);
            truth_room_and_sphere_.add_mesh(m);
        }
        truth_room_.commit();
        truth_room_and_sphere_.add_mesh(sphere(kSphereCentre, kSphereRadius, 24, 48));
        truth_room_and_sphere_.commit();
        lc_ref::Mesh s = sphere(glm::vec3(0.0f), 1.0f, 24, 48);
        ASSERT_EQ(create_module_mesh(ctx_, s, &sphere_), LC_OK) << log_.errors();
    }

    // The room baked from its capture point into a probe: opaque walls,
    // the windows open (alpha 0).
    lc_probe bake_probe(lc_mip_mode mips) {
        lc_probe probe{0};
        EXPECT_EQ(bake_shadow_room_probe(ctx_, room_, meshes_, kBakeSize, mips, &probe), LC_OK) << log_.errors();
        return probe;
    }

    static lc_light_desc light_desc(glm::vec3 position, lc_probe shadow_probe, float softness) {
        lc_light_desc d{};
        std::copy_n(glm::value_ptr(position), 3, d.position);
        d.shadow_probe = shadow_probe;
        d.softness = softness;
        return d;
    }

    lc_light make_light(const lc_light_desc& d) {
        lc_light light{0};
        EXPECT_EQ(lc_light_create(ctx_, &d, &light), LC_OK) << log_.errors();
        return light;
    }

    lc_draw_desc room_draw(lc_light light, uint32_t shadows, const Camera& camera) const {
        lc_draw_desc d{};
        d.material.base_color[0] = d.material.base_color[1] = d.material.base_color[2] = 1.0f;
        d.light = light;
        d.shadows = shadows;
        const glm::mat4 vp = camera.view_projection();
        std::copy_n(glm::value_ptr(vp), 16, d.view_projection);
        std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
        return d;
    }

    // The room drawn lit by `light` (white, no ambient), read back; `meshes`
    // null: the room's own.
    RgbaImage draw_room(lc_light light, uint32_t shadows = 0, const Camera& camera = kView,
                        const std::vector<lc_mesh>* meshes = nullptr) {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        lc_draw_desc d = room_draw(light, shadows, camera);
        for (lc_mesh mesh : meshes ? *meshes : meshes_) {
            d.mesh = mesh;
            EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        }
        return RgbaImage{size_, size_, read_rgba8()};
    }

    lc_ref::LightImage truth(glm::vec3 light, float radius, bool with_sphere, const Camera& camera = kView,
                             int samples = 256) const {
        lc_ref::Light l;
        l.position = light;
        l.radius = radius;
        l.samples = samples;
        return lc_ref::trace_light(truth_room_, with_sphere ? truth_room_and_sphere_ : truth_room_,
                                   reference_view(camera, size_), l);
    }

    lc_shadow_caster sphere_caster() const {
        lc_shadow_caster c{};
        c.mesh = sphere_;
        const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), kSphereCentre), glm::vec3(kSphereRadius));
        std::copy_n(glm::value_ptr(model), 16, c.model);
        return c;
    }

    // The soft-shadow comparison the host tests share: the filtered shadow
    // probe, the truth of the first light as a 0.25 m area light (diffuse
    // image, eroded mask), and two lights at it: hard (the control) and by
    // the area-light rule.
    struct SoftShadowCase {
        lc_probe probe{0};
        RgbaImage expected;
        std::vector<uint8_t> mask;
        lc_light hard{0}, area{0};
        ImageError error_of(const RgbaImage& image) const { return compare_rgb(image, expected, mask, 8.0); }
    };
    SoftShadowCase soft_shadow_case() {
        constexpr float kLightRadius = 0.25f;
        SoftShadowCase c;
        c.probe = bake_probe(LC_MIPS_FILTERED);
        const lc_ref::LightImage soft = truth(kLights[0], kLightRadius, false);
        c.expected = diffuse_image(soft);
        c.mask = erode(soft.mask, soft.width, soft.height);
        c.hard = make_light(light_desc(kLights[0], c.probe, 0.0f));
        lc_light_desc area = light_desc(kLights[0], c.probe, 0.0f);
        area.radius = kLightRadius;
        c.area = make_light(area);
        return c;
    }

    // Between the first light and the floor's lit patch under the +z window,
    // so its shadow falls inside the patch.
    static constexpr glm::vec3 kSphereCentre{0.457f, 0.5f, 0.843f};
    static constexpr float kSphereRadius = 0.22f;

    lc_get_proc_address_fn loader_ = nullptr;  // 0 = the platform's
    ShadowRoom room_;
    std::vector<lc_mesh> meshes_;
    lc_mesh sphere_{0};
    lc_ref::Scene truth_room_, truth_room_and_sphere_;
};

void report(const char* what, const Agreement& a) {
    std::printf("[ measured ] %s: %.2f%% of %zu receiver pixels agree (%.0f%% lit in the truth)\n", what,
                100.0 * a.fraction, a.judged, 100.0 * a.truth_lit);
}

// Hard shadows' thresholds: the classification matches the truth; without
// the cubemap term (everything lit, the control) it does not.
void expect_hard_shadows(const std::string& who, const Agreement& shadowed, const Agreement& unshadowed) {
    report((who + "cubemap shadows").c_str(), shadowed);
    report((who + "control, no shadow term").c_str(), unshadowed);
    EXPECT_GE(shadowed.judged, 5000u);
    EXPECT_GE(shadowed.fraction, 0.97);
    EXPECT_LE(unshadowed.fraction, 0.75) << "the control must be far worse";
    EXPECT_LE(unshadowed.fraction, shadowed.fraction - 0.2);
}

// Hard shadows (softness 0, point light): the classification matches the
// truth; without the cubemap term (everything lit) it does not.
TEST_P(Shadows, HardCubemapShadowsAgreeWithTheTruth) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    const lc_light light = make_light(light_desc(kLights[0], probe, 0.0f));
    const lc_ref::LightImage expected = truth(kLights[0], 0.0f, false);
    const RgbaImage drawn = draw_room(light);
    const Agreement shadowed = classify(drawn, expected);
    if (shadowed.fraction < 0.97 || std::getenv("LC_TEST_IMAGES"))
        std::printf("images in %s\n",
                    write_failure_images(current_test_file_name(), drawn, diffuse_image(expected)).c_str());
    const Agreement unshadowed = classify(draw_room(light, LC_SHADOWS_NO_CUBEMAP), expected);
    expect_hard_shadows("", shadowed, unshadowed);
}

// A lit bake: the room baked white and lit by a low light through the
// windows, its cubemap shadows from the (unlit) shadow probe, so that the
// sun patches on the -x wall are in the probe. A mirror floor reflecting it
// is held to the truth of the lit room (each reflected point shaded as a lit
// draw shades it, its visibility traced by Embree); the controls, the room
// baked unlit (white, or at the lit room's mean brightness as the demo used
// to) or lit without its shadows, show no patches and fail.
TEST_P(Shadows, LitBakeReflectionsShowTheSunPatchesOfTheTruth) {
    constexpr uint32_t kLitBakeSize = 256;
    const glm::vec3 low_light(6.0f, 1.8f, 0.1f);  // through both windows onto the -x wall
    const glm::vec3 ambient(0.15f);
    const lc_probe shadow_probe = bake_probe(LC_MIPS_NONE);
    const lc_light light = make_light(light_desc(low_light, shadow_probe, 0.0f));
    auto lit_probe = [&](lc_light by, uint32_t shadows, float white) {
        lc_bake_item look{};
        look.material.base_color[0] = look.material.base_color[1] = look.material.base_color[2] = white;
        look.light = by;
        std::copy_n(glm::value_ptr(ambient), 3, look.ambient);
        look.shadows = shadows;
        lc_probe probe{0};
        EXPECT_EQ(bake_room_probe(ctx_, room_, meshes_, kLitBakeSize, LC_MIPS_NONE, look, LC_BAKE_ON_GPU, &probe),
                  LC_OK)
            << log_.errors();
        return probe;
    };

    const Camera camera{{1.5f, 1.6f, 0.0f}, {-0.8f, 0.0f, 0.0f}, 75.0f};
    const lc_ref::Mesh mirror = quad({-1.9f, 0.01f, -1.9f}, {0.0f, 0.0f, 3.8f}, {3.8f, 0.0f, 0.0f});
    lc_ref::Scene surfaces;
    surfaces.add_mesh(mirror);
    surfaces.commit();
    lc_ref::Light point;
    point.position = low_light;
    lc_ref::Lighting lighting;
    lighting.light = &point;
    lighting.ambient = ambient;
    lc_ref::SecondaryRay ray;
    ray.lighting = &lighting;
    const lc_ref::Image truth_image = lc_ref::trace(surfaces, truth_room_, reference_view(camera, size_), ray);
    const RgbaImage expected{size_, size_, truth_image.rgba8()};
    const std::vector<uint8_t> mask = erode(truth_image.mask, size_, size_);
    double mean_brightness = 0.0, patches = 0.0;
    for (size_t i = 0; i < mask.size(); ++i) {
        mean_brightness += mask[i] * double(truth_image.rgb[i].r);
        patches += mask[i] && truth_image.rgb[i].r > ambient.r + 0.2f;
    }
    mean_brightness /= double(std::count(mask.begin(), mask.end(), uint8_t(1)));
    ASSERT_GT(patches, 0.05 * double(size_) * size_) << "the view must show the reflected sun patches";

    lc_mesh mirror_mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, mirror, &mirror_mesh), LC_OK) << log_.errors();
    // Judged twice: over the whole mirror, and away from the truth's hard
    // patch edges, where the 1-pixel band of rasterization against pixel
    // centres and of the probes' texel placement holds the p99 (measured:
    // 1.2% of the mirror's pixels over 24 at 256^2 faces, 1.4% at 128^2).
    const std::vector<uint8_t> inner = away_from_edges(expected, mask, 24);
    struct Errors {
        ImageError whole, inner;
    };
    auto reflection = [&](const char* name, lc_probe probe) {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        lc_draw_desc d = room_draw(lc_light{0}, 0, camera);
        d.mesh = mirror_mesh;
        d.material = lc_material{};
        d.material.reflectivity = 1.0f;
        d.material.environment = probe;
        EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        const RgbaImage image{size_, size_, read_rgba8()};
        const Errors e{compare_rgb(image, expected, mask, 24.0), compare_rgb(image, expected, inner, 24.0)};
        std::printf("[ measured ] lit bake reflection, %-10s whole %s\n", name, describe(e.whole).c_str());
        std::printf("[ measured ] lit bake reflection, %-10s inner %s\n", name, describe(e.inner).c_str());
        if (std::getenv("LC_TEST_WRITE_IMAGES"))
            write_failure_images(current_test_file_name() + "." + name, image, expected);
        return e;
    };
    const Errors lit = reflection("lit", lit_probe(light, 0, 1.0f));
    const Errors unlit = reflection("unlit", lit_probe(lc_light{0}, 0, 1.0f));  // controls: no sun patches
    const Errors exposed = reflection("exposed", lit_probe(lc_light{0}, 0, float(mean_brightness)));
    const Errors unshadowed = reflection("unshadowed", lit_probe(light, LC_SHADOWS_NO_CUBEMAP, 1.0f));
    EXPECT_GT(lit.inner.pixels, lit.whole.pixels * 9 / 10) << "the edges are a thin band";
    EXPECT_LE(lit.whole.mean, 1.5) << describe(lit.whole);
    EXPECT_TRUE(lit.inner.mean <= 1.0 && lit.inner.p99 <= 16.0) << describe(lit.inner);
    for (const Errors& control : {unlit, exposed, unshadowed}) {
        EXPECT_GE(control.whole.mean, 5.0 * lit.whole.mean) << describe(control.whole) << " vs " << describe(lit.whole);
        EXPECT_GT(control.inner.p99, 16.0) << describe(control.inner);
    }
}

// One bake, three light positions: the shadows follow the light.
TEST_P(Shadows, OneBakeFollowsTheLight) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    const lc_light light = make_light(light_desc(kLights[0], probe, 0.0f));
    std::vector<double> lit;
    for (const glm::vec3& position : kLights) {
        ASSERT_EQ(lc_light_set_position(ctx_, light, glm::value_ptr(position)), LC_OK);
        const lc_ref::LightImage expected = truth(position, 0.0f, false);
        const Agreement a = classify(draw_room(light), expected);
        char what[96];
        std::snprintf(what, sizeof what, "light at (%.1f, %.1f, %.1f)", position.x, position.y, position.z);
        report(what, a);
        EXPECT_GE(a.fraction, 0.97) << what;
        lit.push_back(a.truth_lit);
    }
    // The three really are different lightings, not the same picture thrice.
    EXPECT_GT(std::max({lit[0], lit[1], lit[2]}) - std::min({lit[0], lit[1], lit[2]}), 0.02);
}

// Straight down onto the floor under the +z window's patch, for profiles.
const Camera kTopDown{{-0.2f, 2.45f, 0.35f}, {-0.19f, 0.0f, 0.35f}, 60.0f};

// The 10%-90% width, along z, of a visibility profile across a shadow edge
// on the floor line x = x0 (pixels within 2 cm of it), between z_from and
// z_to, shadow on the low side. Visibility and positions per pixel, as
// drawn_visibility and LightImage give them (-1 = not judged).
double penumbra_width(const std::vector<float>& visibility, const std::vector<glm::vec3>& positions, float x0,
                      float z_from, float z_to) {
    constexpr float kBin = 0.02f;
    const int bins = int((z_to - z_from) / kBin);
    std::vector<double> sum(size_t(bins), 0.0), count(size_t(bins), 0.0);
    for (size_t i = 0; i < visibility.size(); ++i) {
        const glm::vec3 p = positions[i];
        if (visibility[i] < 0.0f || p.y > 0.01f || std::abs(p.x - x0) > 0.02f) continue;
        const int b = int((p.z - z_from) / kBin);
        if (b < 0 || b >= bins) continue;
        sum[size_t(b)] += std::min(visibility[i], 1.0f);
        count[size_t(b)] += 1.0;
    }
    // Where the profile first rises through `level`, by linear interpolation between bins.
    auto crossing = [&](double level) {
        double previous = -1.0;
        for (int b = 0; b < bins; ++b) {
            if (count[size_t(b)] == 0.0) continue;
            const double v = sum[size_t(b)] / count[size_t(b)];
            if (previous >= 0.0 && previous < level && v >= level)
                return z_from + kBin * (b - 0.5 + (level - previous) / (v - previous));
            previous = v;
        }
        return double(z_to);
    };
    return crossing(0.9) - crossing(0.1);
}

// Soft shadows: against a spherical area light, the error per softness
// factor (the table in the README), the default factor's place in it, the
// area-light rule (blur from the light's radius), and penumbrae that widen
// with the distance from the opening.
TEST_P(Shadows, SoftShadowsWidenWithDistanceAndMatchAnAreaLight) {
    constexpr float kLightRadius = 0.25f;
    const lc_probe probe = bake_probe(LC_MIPS_FILTERED);
    const lc_light light = make_light(light_desc(kLights[0], probe, 0.0f));
    const lc_ref::LightImage soft = truth(kLights[0], kLightRadius, false);
    const RgbaImage expected = diffuse_image(soft);
    const std::vector<uint8_t> mask = erode(soft.mask, soft.width, soft.height);
    const float factors[] = {0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.0f};
    std::map<float, ImageError> errors;
    std::printf("[ measured ] softness  mean  p99   (0-255, vs a %.2f m area light, %dx%d cubemap)\n", kLightRadius,
                kBakeSize, kBakeSize);
    for (float softness : factors) {
        lc_light_desc d = light_desc(kLights[0], probe, softness);
        ASSERT_EQ(lc_light_update(ctx_, light, &d), LC_OK);
        errors[softness] = compare_rgb(draw_room(light), expected, mask, 8.0);
        std::printf("[ measured ] %8.1f %5.2f %5.1f\n", softness, errors[softness].mean, errors[softness].p99);
    }
    float best = factors[0];
    for (float f : factors)
        if (errors[f].mean < errors[best].mean) best = f;
    std::printf("[ measured ] lowest mean error at softness %.1f; LC_DEFAULT_SOFTNESS is %.1f\n", best,
                double(LC_DEFAULT_SOFTNESS));
    // The area-light rule: the blur from the light's own radius, no factor.
    lc_light_desc area = light_desc(kLights[0], probe, 0.0f);
    area.radius = kLightRadius;
    ASSERT_EQ(lc_light_update(ctx_, light, &area), LC_OK);
    const ImageError area_error = compare_rgb(draw_room(light), expected, mask, 8.0);
    std::printf("[ measured ] radius %.2f (area-light rule) %5.2f %5.1f\n", kLightRadius, area_error.mean,
                area_error.p99);
    EXPECT_LT(errors[best].mean, 0.7 * errors[0.0f].mean) << "blurring must bring the area light closer";
    EXPECT_LE(area_error.mean, errors[best].mean) << "no factor to tune, and at least as close as the best one";
    ASSERT_TRUE(errors.count(LC_DEFAULT_SOFTNESS));
    EXPECT_LE(errors[LC_DEFAULT_SOFTNESS].mean, 1.1 * errors[best].mean) << "the default is the measured best";

    // The +z window's x = 0.4 edge crosses the floor near z = 0.3; measured
    // 1.9 m (x = 0.5) and 3.4 m (x = -0.9) from the opening.
    lc_light_desc d = light_desc(kLights[0], probe, LC_DEFAULT_SOFTNESS);
    ASSERT_EQ(lc_light_update(ctx_, light, &d), LC_OK);
    const lc_ref::LightImage top = truth(kLights[0], kLightRadius, false, kTopDown);
    const std::vector<float> drawn = drawn_visibility(draw_room(light, 0, kTopDown), top);
    const std::vector<float> traced(top.visibility.begin(), top.visibility.end());
    const double near_drawn = penumbra_width(drawn, top.position, 0.5f, -0.2f, 0.9f);
    const double far_drawn = penumbra_width(drawn, top.position, -0.9f, -0.2f, 0.9f);
    const double near_traced = penumbra_width(traced, top.position, 0.5f, -0.2f, 0.9f);
    const double far_traced = penumbra_width(traced, top.position, -0.9f, -0.2f, 0.9f);
    ASSERT_EQ(lc_light_update(ctx_, light, &area), LC_OK);
    const std::vector<float> drawn_area = drawn_visibility(draw_room(light, 0, kTopDown), top);
    const double near_area = penumbra_width(drawn_area, top.position, 0.5f, -0.2f, 0.9f);
    const double far_area = penumbra_width(drawn_area, top.position, -0.9f, -0.2f, 0.9f);
    std::printf(
        "[ measured ] penumbra 10-90%% width near / far from the opening: softness %.3f / %.3f m, "
        "area-light rule %.3f / %.3f m, the area light itself %.3f / %.3f m\n",
        near_drawn, far_drawn, near_area, far_area, near_traced, far_traced);
    EXPECT_GT(far_traced, 1.4 * near_traced) << "the reference's own penumbra grows (sanity)";
    EXPECT_GT(far_drawn, 1.4 * near_drawn);
    EXPECT_GT(near_drawn, 0.04) << "soft, not hard";
    EXPECT_GT(far_area, 1.4 * near_area);
}

// The LOD per vertex (lc_light_desc.shadow_lod), against the area light: on
// the room tessellated to 1 m cells as close as per fragment; on the room's
// own 2-triangle walls and floor far off, the control that the LOD really
// comes from the vertices.
TEST_P(Shadows, PerVertexLodMatchesAnAreaLightOnTessellatedReceivers) {
    constexpr float kLightRadius = 0.25f;
    std::vector<lc_mesh> fine;
    for (const lc_ref::Mesh& m : shadow_room_meshes(room_)) {
        lc_mesh mesh;
        ASSERT_EQ(create_module_mesh(ctx_, subdivided(m, 4), &mesh), LC_OK) << log_.errors();
        fine.push_back(mesh);
    }
    const lc_probe probe = bake_probe(LC_MIPS_FILTERED);
    lc_light_desc d = light_desc(kLights[0], probe, 0.0f);
    d.radius = kLightRadius;
    const lc_light per_fragment = make_light(d);
    d.shadow_lod = LC_SHADOW_LOD_PER_VERTEX;
    const lc_light per_vertex = make_light(d);
    lc_draw_desc draw = room_draw(per_vertex, 0, kView);
    draw.mesh = meshes_[0];
    EXPECT_TRUE(lc::detail::variant_for(ctx_, draw) & lc::detail::kVariantShadowLodPerVertex);

    const lc_ref::LightImage soft = truth(kLights[0], kLightRadius, false);
    const RgbaImage expected = diffuse_image(soft);
    const std::vector<uint8_t> mask = erode(soft.mask, soft.width, soft.height);
    const ImageError fragment_error = compare_rgb(draw_room(per_fragment, 0, kView, &fine), expected, mask, 8.0);
    const ImageError vertex_error = compare_rgb(draw_room(per_vertex, 0, kView, &fine), expected, mask, 8.0);
    const ImageError coarse_error = compare_rgb(draw_room(per_vertex), expected, mask, 8.0);
    std::printf(
        "[ measured ] LOD per fragment %5.2f, per vertex %5.2f (1 m cells), per vertex %5.2f (2 triangles "
        "a wall): mean error, 0-255\n",
        fragment_error.mean, vertex_error.mean, coarse_error.mean);
    EXPECT_LE(vertex_error.mean, 1.05 * fragment_error.mean) << "as close to the area light as per fragment";
    EXPECT_GT(coarse_error.mean, 1.3 * fragment_error.mean) << "control: interpolated over large triangles";
}

// LC_SHADOW_LOD_NEAREST_LEVEL: one mip level read, the blur widths stepping
// by levels: still close to the area light, and really another image (the
// control: were the flag ignored, the two images would be the same).
TEST_P(Shadows, NearestLevelStaysCloseToAnAreaLight) {
    constexpr float kLightRadius = 0.25f;
    const lc_probe probe = bake_probe(LC_MIPS_FILTERED);
    lc_light_desc d = light_desc(kLights[0], probe, 0.0f);
    d.radius = kLightRadius;
    const lc_light trilinear = make_light(d);
    d.shadow_lod = LC_SHADOW_LOD_NEAREST_LEVEL;
    const lc_light nearest = make_light(d);

    const lc_ref::LightImage soft = truth(kLights[0], kLightRadius, false);
    const RgbaImage expected = diffuse_image(soft);
    const std::vector<uint8_t> mask = erode(soft.mask, soft.width, soft.height);
    const RgbaImage trilinear_image = draw_room(trilinear), nearest_image = draw_room(nearest);
    const ImageError trilinear_error = compare_rgb(trilinear_image, expected, mask, 8.0);
    const ImageError nearest_error = compare_rgb(nearest_image, expected, mask, 8.0);
    const ImageError difference = compare_rgb(nearest_image, trilinear_image, mask, 8.0);
    std::printf("[ measured ] trilinear %5.2f, nearest level %5.2f: mean error, 0-255; %5.2f between the two\n",
                trilinear_error.mean, nearest_error.mean, difference.mean);
    EXPECT_LE(nearest_error.mean, 1.15 * trilinear_error.mean) << "close to the area light still";
    EXPECT_GT(difference.mean, 0.1) << "control: the nearest level is another image";
}

// Cubemap shadows in a host's own shader (issue 15): its own program,
// buffers and uniform buffer, lit as lc_draw lights the white room (N.L
// times the visibility, no ambient), the visibility from the library's
// lc_cubemap_shadow_visibility on the values lc_light_get_shader_params
// fills. Held to lc_draw's thresholds, with the shadow term left out as
// the control.
const char* const kHostLitVertex = R"(
layout(std140) uniform HostLight { lc_cubemap_shadow_params shadow; } light;
uniform mat4 u_model_view_projection;
uniform vec3 u_light_position;  // world; the room's model is the identity
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_shadow_point;
out vec3 v_to_light;
out vec3 v_normal;
void main() {
    v_shadow_point = lc_cubemap_shadow_point(a_position, light.shadow);
    v_to_light = u_light_position - a_position;
    v_normal = a_normal;
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
)";
const char* const kHostLitFragment = R"(
layout(std140) uniform HostLight { lc_cubemap_shadow_params shadow; } light;
uniform samplerCube u_shadow_cubemap;
uniform int u_shadowed;
in vec3 v_shadow_point;
in vec3 v_to_light;
in vec3 v_normal;
out vec4 colour;
void main() {
    float n_dot_l = max(dot(normalize(v_normal), normalize(v_to_light)), 0.0);
    float visibility = 1.0;
    if (u_shadowed != 0) visibility = lc_cubemap_shadow_visibility(u_shadow_cubemap, v_shadow_point, light.shadow);
    colour = vec4(vec3(n_dot_l * visibility), 1.0);
}
)";

class HostShadows : public Shadows {
protected:
    // The room drawn by the host's program, lit by `light` at `position`
    // with its cubemap shadows (`shadowed`) or without (the control).
    RgbaImage host_draw_room(lc_light light, glm::vec3 position, bool shadowed) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const GLuint program = host_program(gl, kHostLitVertex, kHostLitFragment);
        lc_light_shader_params params{};
        EXPECT_EQ(lc_light_get_shader_params(ctx_, light, nullptr, &params), LC_OK) << log_.errors();
        GLuint block = 0;
        gl.GenBuffers(1, &block);
        gl.BindBuffer(GL_UNIFORM_BUFFER, block);
        gl.BufferData(GL_UNIFORM_BUFFER, sizeof params, &params, GL_STATIC_DRAW);
        gl.UniformBlockBinding(program, gl.GetUniformBlockIndex(program, "HostLight"), 11);  // the host's point
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 11, block);
        // The shadow probe's cubemap, as the host holds it.
        const lc::detail::Light* l = ctx_->lights.get(light.id);
        const lc::detail::Probe* probe = l ? ctx_->probes.get(l->shadow_probe) : nullptr;
        uint32_t shadow_cubemap = 0;
        EXPECT_TRUE(probe);
        if (probe) EXPECT_EQ(lc_cubemap_gl_texture(ctx_, lc_cubemap{probe->cubemap}, &shadow_cubemap), LC_OK);

        gl.UseProgram(program);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, shadow_cubemap);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_shadow_cubemap"), 0);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_shadowed"), shadowed ? 1 : 0);
        gl.Uniform3fv(gl.GetUniformLocation(program, "u_light_position"), 1, glm::value_ptr(position));
        gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_model_view_projection"), 1, GL_FALSE,
                            glm::value_ptr(kView.view_projection()));
        lc_platform_clear(platform_, 0, 0, 0, 1);
        gl.Enable(GL_DEPTH_TEST);
        gl.Enable(GL_CULL_FACE);  // the room's inward faces, as lc_draw culls them
        for (const lc_ref::Mesh& m : shadow_room_meshes(room_)) {
            HostMesh mesh(gl, m);
            mesh.draw(gl);
            mesh.destroy(gl);
        }
        gl.Disable(GL_CULL_FACE);
        gl.Disable(GL_DEPTH_TEST);
        RgbaImage image{size_, size_, read_rgba8()};
        gl.UseProgram(0);
        gl.DeleteBuffers(1, &block);
        gl.DeleteProgram(program);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        return image;
    }
};

// Hard shadows: lc_draw's agreement with the truth (>= 97% of the judged
// pixels), and without the shadow term far worse.
TEST_P(HostShadows, AHostsOwnShaderCastsHardCubemapShadows) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    const lc_light light = make_light(light_desc(kLights[0], probe, 0.0f));
    const lc_ref::LightImage expected = truth(kLights[0], 0.0f, false);
    const Agreement shadowed = classify(host_draw_room(light, kLights[0], true), expected);
    const Agreement unshadowed = classify(host_draw_room(light, kLights[0], false), expected);
    expect_hard_shadows("host shader, ", shadowed, unshadowed);
}

// Soft shadows by both rules (the default softness, and the area-light rule
// from the light's radius) against the 0.25 m area light: each as close as
// lc_draw's with the same light (within 5% of its mean error), and, as
// lc_draw is held to, clearly closer than hard shadows (the control).
TEST_P(HostShadows, AHostsOwnShaderCastsSoftCubemapShadowsByBothRules) {
    const SoftShadowCase c = soft_shadow_case();
    const ImageError hard_error = c.error_of(host_draw_room(c.hard, kLights[0], true));
    const struct {
        const char* rule;
        lc_light light;
    } rules[] = {{"softness 1.5", make_light(light_desc(kLights[0], c.probe, LC_DEFAULT_SOFTNESS))},
                 {"area-light rule", c.area}};
    for (const auto& r : rules) {
        const ImageError host = c.error_of(host_draw_room(r.light, kLights[0], true));
        const ImageError module = c.error_of(draw_room(r.light));
        std::printf("[ measured ] %-16s host shader %5.2f, lc_draw %5.2f, hard (control) %5.2f: mean error, 0-255\n",
                    r.rule, host.mean, module.mean, hard_error.mean);
        EXPECT_LE(host.mean, 1.05 * module.mean) << r.rule;
        EXPECT_LT(host.mean, 0.7 * hard_error.mean) << r.rule << ": blurring must bring the area light closer";
    }
}

LC_INSTANTIATE_GL_TEST(HostShadows);

// The host example's renderer (examples/host_shader/host_renderer.c, C, its
// own GLSL, buffers and blocks) lighting the white room with the same light:
// its Lambert term times the library's visibility, no ambient, held to the
// same thresholds as the host shader above and lc_draw.
class HostExampleShadows : public Shadows {
protected:
    void SetUp() override {
        Shadows::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        ASSERT_EQ(renderer_.init(platform_), "");
    }
    void TearDown() override {
        renderer_.destroy();
        Shadows::TearDown();
    }

    // The room through the renderer; `light` {0}: unshadowed (the control).
    RgbaImage example_draw_room(lc_light light, lc_probe probe, glm::vec3 position) {
        hs_view view{};
        std::copy_n(glm::value_ptr(kView.view_projection()), 16, view.view_projection);
        std::copy_n(glm::value_ptr(kView.eye), 3, view.eye);
        std::copy_n(glm::value_ptr(position), 3, view.light);
        view.light_color[0] = view.light_color[1] = view.light_color[2] = 1.0f;
        view.shadow_light = light;
        const lc::detail::Probe* p = ctx_->probes.get(probe.id);
        EXPECT_TRUE(p);
        uint32_t cubemap = 0;
        if (p) EXPECT_EQ(lc_cubemap_gl_texture(ctx_, lc_cubemap{p->cubemap}, &cubemap), LC_OK);
        view.shadow_cubemap = cubemap;
        hs_material white{};
        white.look = HS_MATTE;
        white.albedo_color[0] = white.albedo_color[1] = white.albedo_color[2] = 1.0f;
        const lc::detail::GlApi& gl = ctx_->gl;
        lc_platform_clear(platform_, 0, 0, 0, 1);
        gl.Enable(GL_DEPTH_TEST);
        gl.Enable(GL_CULL_FACE);  // the room's inward faces, as lc_draw culls them
        for (const lc_ref::Mesh& m : shadow_room_meshes(room_)) renderer_.draw(ctx_, m, white, view, probe, cubemap);
        gl.Disable(GL_CULL_FACE);
        gl.Disable(GL_DEPTH_TEST);
        EXPECT_EQ(log_.errors(), "");
        return RgbaImage{size_, size_, read_rgba8()};
    }

    ExampleRenderer renderer_;
};

TEST_P(HostExampleShadows, ItsRendererCastsHardCubemapShadows) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    const lc_light light = make_light(light_desc(kLights[0], probe, 0.0f));
    const lc_ref::LightImage expected = truth(kLights[0], 0.0f, false);
    const Agreement shadowed = classify(example_draw_room(light, probe, kLights[0]), expected);
    const Agreement unshadowed = classify(example_draw_room(lc_light{0}, probe, kLights[0]), expected);
    expect_hard_shadows("host example, ", shadowed, unshadowed);
}

TEST_P(HostExampleShadows, ItsRendererCastsSoftCubemapShadowsByTheAreaLightRule) {
    const SoftShadowCase c = soft_shadow_case();
    const ImageError example = c.error_of(example_draw_room(c.area, c.probe, kLights[0]));
    const ImageError module = c.error_of(draw_room(c.area));
    const ImageError hard_error = c.error_of(example_draw_room(c.hard, c.probe, kLights[0]));
    std::printf("[ measured ] host example, area-light rule %5.2f, lc_draw %5.2f, hard (control) %5.2f: mean, 0-255\n",
                example.mean, module.mean, hard_error.mean);
    EXPECT_LE(example.mean, 1.05 * module.mean);
    EXPECT_LT(example.mean, 0.7 * hard_error.mean) << "blurring must bring the area light closer";
}

LC_INSTANTIATE_GL_TEST(HostExampleShadows);

// A dynamic sphere through the shadow map, at each PCF setting: its shadow
// region matches the truth's, and the combined image holds both shadows.
TEST_P(Shadows, ShadowMapCasterAndCubemapShadowsCombine) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    const lc_ref::LightImage room_only = truth(kLights[0], 0.0f, false);
    const lc_ref::LightImage with_sphere = truth(kLights[0], 0.0f, true);
    for (uint32_t taps : {1u, 4u, 16u}) {
        lc_light_desc d = light_desc(kLights[0], probe, 0.0f);
        d.shadow_map_size = 1024;
        d.shadow_map_taps = taps;
        const lc_light light = make_light(d);
        const lc_shadow_caster caster = sphere_caster();
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
        const RgbaImage combined = draw_room(light);
        const RgbaImage cubemap_only = draw_room(light, LC_SHADOWS_NO_SHADOW_MAP);
        const std::vector<float> both = drawn_visibility(combined, with_sphere);
        const std::vector<float> cube = drawn_visibility(cubemap_only, with_sphere);
        // The sphere's shadow: lit without the sphere, dark with it; in the
        // drawings, lit without the shadow map, dark with it. Edge pixels of
        // the truth (a neighbour of the other class) are not judged.
        size_t in_truth = 0, in_drawn = 0, in_both = 0, room_shadow = 0, room_shadow_dark = 0, sphere_dark = 0;
        size_t sphere_dark_without_map = 0;
        for (size_t i : judged_pixels(both, with_sphere)) {
            const bool truth_sphere = room_only.visibility[i] > 0.5f && with_sphere.visibility[i] <= 0.5f;
            const bool drawn_sphere = cube[i] > 0.5f && both[i] <= 0.5f;
            in_truth += truth_sphere;
            in_drawn += drawn_sphere;
            in_both += truth_sphere && drawn_sphere;
            sphere_dark += truth_sphere && both[i] <= 0.5f;
            sphere_dark_without_map += truth_sphere && cube[i] <= 0.5f;
            if (room_only.visibility[i] <= 0.5f) {
                ++room_shadow;
                room_shadow_dark += both[i] <= 0.5f;
            }
        }
        const double overlap = double(in_both) / double(std::max<size_t>(1, in_truth + in_drawn - in_both));
        std::printf(
            "[ measured ] PCF %2u: sphere shadow %zu px in the truth, %zu drawn, %.2f%% agree "
            "(intersection over union); room shadow %.2f%% dark in the combined image; "
            "control without the map: %.2f%% of the sphere's shadow dark\n",
            taps, in_truth, in_drawn, 100.0 * overlap, 100.0 * room_shadow_dark / double(room_shadow),
            100.0 * sphere_dark_without_map / double(std::max<size_t>(1, in_truth)));
        EXPECT_GE(in_truth, 150u) << "the sphere's shadow is in view";
        EXPECT_GE(overlap, 0.95) << taps << " taps";
        EXPECT_GE(double(sphere_dark) / double(in_truth), 0.95) << "combined: the sphere's shadow";
        EXPECT_GE(double(room_shadow_dark) / double(room_shadow), 0.97) << "combined: the room's shadow";
        EXPECT_LE(double(sphere_dark_without_map) / double(in_truth), 0.05) << "control: no map, no sphere shadow";
        if (overlap < 0.95)
            write_failure_images(current_test_file_name() + "_pcf" + std::to_string(taps), combined,
                                 diffuse_image(with_sphere));
        ASSERT_EQ(lc_light_destroy(ctx_, light), LC_OK);
    }
}

// With no caster, a light's map is empty and draws compile no shadow-map code.
TEST_P(Shadows, NoCasterMeansNoShadowMapCode) {
    const lc_probe probe = bake_probe(LC_MIPS_NONE);
    lc_light_desc d = light_desc(kLights[0], probe, 0.0f);
    d.shadow_map_size = 256;
    const lc_light light = make_light(d);
    const lc_draw_desc draw = room_draw(light, 0, kView);
    EXPECT_FALSE(lc::detail::variant_for(ctx_, draw) & lc::detail::kVariantShadowMap) << "never rendered";
    const lc_shadow_caster caster = sphere_caster();
    ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
    EXPECT_TRUE(lc::detail::variant_for(ctx_, draw) & lc::detail::kVariantShadowMap);
    EXPECT_TRUE(lc::detail::variant_for(ctx_, draw) & lc::detail::kVariantPcf4) << "the default is 4 taps";
    ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, nullptr, 0), LC_OK) << log_.errors();
    EXPECT_FALSE(lc::detail::variant_for(ctx_, draw) & lc::detail::kVariantShadowMap) << "no casters this frame";
    // And the draws that run then are the cubemap-shadow variant alone.
    draw_room(light);
    for (const auto& name : {"lit+cubeshadow"})
        EXPECT_NE(std::strstr(lc::detail::variant_name(lc::detail::variant_for(ctx_, draw)).c_str(), name), nullptr);
}

// GL calls that make objects or storage, counted behind the module's back.
int g_allocations = 0;
#define LC_COUNTED(Name, Ret, Params, Args)         \
    Ret(GL_APIENTRY* real_##Name) Params = nullptr; \
    Ret GL_APIENTRY counted_##Name Params {         \
        ++g_allocations;                            \
        return real_##Name Args;                    \
    }
LC_COUNTED(glGenTextures, void, (GLsizei n, GLuint* t), (n, t))
LC_COUNTED(glGenBuffers, void, (GLsizei n, GLuint* b), (n, b))
LC_COUNTED(glGenFramebuffers, void, (GLsizei n, GLuint* f), (n, f))
LC_COUNTED(glGenRenderbuffers, void, (GLsizei n, GLuint* r), (n, r))
LC_COUNTED(glGenVertexArrays, void, (GLsizei n, GLuint* v), (n, v))
LC_COUNTED(glCreateProgram, GLuint, (), ())
LC_COUNTED(glCreateShader, GLuint, (GLenum type), (type))
LC_COUNTED(glTexImage2D, void,
           (GLenum t, GLint l, GLint f, GLsizei w, GLsizei h, GLint b, GLenum pf, GLenum ty, const void* p),
           (t, l, f, w, h, b, pf, ty, p))
LC_COUNTED(glBufferData, void, (GLenum t, GLsizeiptr s, const void* d, GLenum u), (t, s, d, u))
LC_COUNTED(glRenderbufferStorage, void, (GLenum t, GLenum f, GLsizei w, GLsizei h), (t, f, w, h))
#undef LC_COUNTED

lc_gl_proc counting_loader(void* platform, const char* name) {
    const lc_gl_proc real = lc_platform_get_proc_address(platform, name);
#define LC_WRAP(Name)                                                \
    if (std::strcmp(name, #Name) == 0) {                             \
        real_##Name = reinterpret_cast<decltype(real_##Name)>(real); \
        return reinterpret_cast<lc_gl_proc>(counted_##Name);         \
    }
    // clang-format off
    LC_WRAP(glGenTextures) LC_WRAP(glGenBuffers) LC_WRAP(glGenFramebuffers) LC_WRAP(glGenRenderbuffers)
    LC_WRAP(glGenVertexArrays) LC_WRAP(glCreateProgram) LC_WRAP(glCreateShader) LC_WRAP(glTexImage2D)
    LC_WRAP(glBufferData) LC_WRAP(glRenderbufferStorage)
#undef LC_WRAP
    return real;
    // clang-format on
}

class ShadowFrames : public Shadows {
protected:
    ShadowFrames() { loader_ = counting_loader; }
};

// Frame after frame the light and the caster move: no program is built and
// no GL object or storage is made after the first frame.
TEST_P(ShadowFrames, MovingTheLightBuildsAndAllocatesNothing) {
    const lc_probe probe = bake_probe(LC_MIPS_FILTERED);
    lc_light_desc d = light_desc(kLights[0], probe, LC_DEFAULT_SOFTNESS);
    d.shadow_map_size = 512;
    const lc_light light = make_light(d);
    auto frame = [&](int i) {
        const float t = float(i) / 10.0f;
        const glm::vec3 position = glm::mix(kLights[0], kLights[1], t);
        ASSERT_EQ(lc_light_set_position(ctx_, light, glm::value_ptr(position)), LC_OK);
        lc_shadow_caster caster = sphere_caster();
        caster.model[12] += 0.3f * t;  // the caster moves too
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
        draw_room(light);
    };
    frame(0);
    const size_t programs = ctx_->programs.built_count();
    const int allocations = g_allocations;
    EXPECT_GT(allocations, 0) << "the counting loader is in the path";
    for (int i = 1; i <= 10; ++i) frame(i);
    EXPECT_EQ(ctx_->programs.built_count(), programs);
    EXPECT_EQ(g_allocations, allocations) << "GL objects or storage made while the light moved";
    std::printf(
        "[ measured ] 10 frames of a moving light and caster: %zu programs before and after, "
        "%d GL allocations during\n",
        programs, g_allocations - allocations);
}

// Bad light input gets the documented error and one log line.
TEST_P(Shadows, LightsRejectBadInput) {
    lc_light light;
    lc_light_desc d{};
    d.position[0] = NAN;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "position");
    d = lc_light_desc{};
    d.color[1] = 2.0f;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "color");
    d = lc_light_desc{};
    d.shadow_map_taps = 3;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "taps");
    d = lc_light_desc{};
    d.shadow_map_size = 8;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "shadow_map_size");
    d = lc_light_desc{};
    d.softness = -1.0f;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "softness");
    d = lc_light_desc{};
    d.shadow_lod = 4;
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_ARGUMENT, "shadow_lod");
    d = lc_light_desc{};
    d.shadow_probe = lc_probe{12345};
    expect_rejected(lc_light_create(ctx_, &d, &light), LC_ERROR_INVALID_HANDLE, "probe");

    d = lc_light_desc{};
    ASSERT_EQ(lc_light_create(ctx_, &d, &light), LC_OK);
    const lc_shadow_caster caster = sphere_caster();
    expect_rejected(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_ERROR_INVALID_ARGUMENT, "no shadow map");
    const float nan3[3] = {NAN, 0.0f, 0.0f};
    expect_rejected(lc_light_set_position(ctx_, light, nan3), LC_ERROR_INVALID_ARGUMENT, "position");
    lc_draw_desc draw = room_draw(light, 0, kView);
    draw.mesh = meshes_[0];
    draw.ambient[0] = -1.0f;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "ambient");
    draw.ambient[0] = 0.0f;
    draw.shadows = 1u << 7;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "shadows");
    ASSERT_EQ(lc_light_destroy(ctx_, light), LC_OK);
    expect_rejected(lc_light_set_position(ctx_, light, glm::value_ptr(kLights[0])), LC_ERROR_INVALID_HANDLE, "light");
    draw.shadows = 0;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_HANDLE, "light");

    // A light inside its casters' bounds: no frustum fits; warned once, map empty.
    d.shadow_map_size = 64;
    std::copy_n(glm::value_ptr(kSphereCentre), 3, d.position);
    ASSERT_EQ(lc_light_create(ctx_, &d, &light), LC_OK);
    log_.clear();
    EXPECT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK);
    EXPECT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK);
    EXPECT_EQ(log_.count(LC_LOG_WARNING), 1);
    EXPECT_FALSE(lc::detail::variant_for(ctx_, room_draw(light, 0, kView)) & lc::detail::kVariantShadowMap);
}

// After a context loss the shadow map comes back (empty) with the light.
TEST_P(Shadows, ShadowMapsSurviveAContextLoss) {
    lc_light_desc d{};
    d.shadow_map_size = 128;
    const lc_light light = make_light(d);
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    uint32_t texture = 0;
    ASSERT_EQ(lc_light_shadow_map_texture(ctx_, light, &texture), LC_OK);
    EXPECT_NE(texture, 0u);
    const lc_shadow_caster caster = sphere_caster();
    EXPECT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
}

}  // namespace
}  // namespace lc_test

using lc_test::ShadowFrames;
using lc_test::Shadows;
LC_INSTANTIATE_GL_TEST(Shadows);
LC_INSTANTIATE_GL_TEST(ShadowFrames);
