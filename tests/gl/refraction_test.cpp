// Refraction through one interface (a water plane: the technique is exact
// there) and through a solid sphere (two interfaces in reality, one in the
// technique), against the Embree ground truth.
#include <cmath>
#include <cstdlib>

#include "math/local_correction.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

lc_material glass(float ior) {
    lc_material m{};
    m.reflectivity = 1.0f;
    m.ior = ior;
    m.fresnel = LC_FRESNEL_NONE;  // the refracted ray alone, as the reference traces it
    m.double_sided = 1;           // the water is seen from above and from below
    return m;
}

lc_ref::SecondaryRay refraction(float ior) { return {lc_ref::SecondaryRay::Kind::kRefraction, ior}; }

const Camera kAboveWater{{0.2f, 2.0f, 1.5f}, {0.0f, 0.0f, -1.0f}};

class Refraction : public RoomTest {};

TEST_P(Refraction, IndexOneIsAStraightLookThrough) {
    expect_local_beats_infinite("water/ior1.00", water_plane(room_, 0.8f), glass(1.0f), refraction(1.0f), kAboveWater);
}

TEST_P(Refraction, WaterAndGlassIndicesMatchGroundTruth) {
    const lc_ref::Mesh water = water_plane(room_, 0.8f);
    expect_local_beats_infinite("water/ior1.33", water, glass(1.33f), refraction(1.33f), kAboveWater);
    expect_local_beats_infinite("water/ior1.50", water, glass(1.5f), refraction(1.5f), kAboveWater);
    expect_local_beats_infinite("water/ior1.33/corner", water, glass(1.33f), refraction(1.33f),
                                {{-1.6f, 2.3f, -2.6f}, {1.5f, 0.0f, 1.0f}});
}

// Schlick mixing: the expected image is the traced refraction and
// reflection mixed per pixel by F(cos) of that pixel's view ray and the
// water's normal, as the header defines it.
TEST_P(Refraction, FresnelMixesTheReflectionIn) {
    const lc_ref::Mesh water = water_plane(room_, 0.8f);
    const Camera camera{{0.2f, 1.6f, 1.8f}, {-0.5f, 0.6f, -3.0f}};  // low, so F reaches well above F0
    lc_ref::Scene surfaces;
    surfaces.add_mesh(water);
    surfaces.commit();
    const lc_ref::View view = reference_view(camera, size_);
    const lc_ref::Image refracted = lc_ref::trace(surfaces, environment(), view, refraction(1.33f));
    const lc_ref::Image reflected =
        lc_ref::trace(surfaces, environment(), view, {lc_ref::SecondaryRay::Kind::kReflection});
    lc_ref::Image mixed = refracted;
    const glm::mat4 inverse = glm::inverse(view.view_projection);
    double f_min = 1, f_max = 0;
    for (uint32_t y = 0; y < size_; ++y) {
        for (uint32_t x = 0; x < size_; ++x) {
            const size_t i = size_t(y) * size_ + x;
            if (!refracted.mask[i]) continue;
            const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(size_) - 1.0f,
                                1.0f - 2.0f * (float(y) + 0.5f) / float(size_));
            const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - camera.eye);
            const float f = lc::detail::schlick_fresnel(-d.y, 1.33f);  // the normal is +y
            f_min = std::min(f_min, double(f));
            f_max = std::max(f_max, double(f));
            mixed.rgb[i] = glm::mix(refracted.rgb[i], reflected.rgb[i], f);
        }
    }
    const RgbaImage expected{size_, size_, mixed.rgba8()};
    const std::vector<uint8_t> mask = erode(refracted.mask, size_, size_);
    lc_material schlick = glass(1.33f);
    schlick.fresnel = LC_FRESNEL_SCHLICK;
    const RgbaImage with = draw(water, schlick, true, camera);
    const RgbaImage without = draw(water, glass(1.33f), true, camera);
    const ImageError e_with = compare_rgb(with, expected, mask, kPixelThreshold);
    const ImageError e_without = compare_rgb(without, expected, mask, kPixelThreshold);
    std::printf(
        "[ measured ] water/fresnel (F %.3f..%.3f)   schlick  %s\n[ measured ] water/fresnel               none     "
        "%s\n",
        f_min, f_max, describe(e_with).c_str(), describe(e_without).c_str());
    EXPECT_LE(e_with.mean, kMaxMean) << "images in " << write_failure_images(current_test_file_name(), with, expected);
    EXPECT_LE(e_with.p99, kMaxP99);
    EXPECT_GE(e_without.mean, kControlRatio * e_with.mean) << "control: refraction without Fresnel";
}

// From under the water, looking up beyond the critical angle (48.8 degrees
// from the normal for 1.33): total internal reflection everywhere in view.
// The result must be the reflection, never black.
TEST_P(Refraction, TotalInternalReflectionReturnsTheReflection) {
    const lc_ref::Mesh water = water_plane(room_, 0.8f);
    const glm::vec3 eye(0.5f, 0.3f, 1.5f);
    const Camera under{eye, eye + glm::vec3(0.0f, std::tan(glm::radians(20.0f)), -1.0f), 36.0f};
    const lc_ref::SecondaryRay reflection{lc_ref::SecondaryRay::Kind::kReflection};
    expect_local_beats_infinite("water/from-below-tir", water, glass(1.33f), reflection, under);
    const RgbaImage local = draw(water, glass(1.33f), true, under);
    const Expected expected = trace(water, reflection, under);
    size_t black = 0;
    for (size_t i = 0; i < expected.mask.size(); ++i)
        if (expected.mask[i]) black += local.pixels[i * 4] + local.pixels[i * 4 + 1] + local.pixels[i * 4 + 2] == 0;
    EXPECT_EQ(black, 0u);
}

// A solid glass sphere: the technique refracts once and looks up the room;
// the truth refracts in and out. Reported, and held only to finite, bounded.
TEST_P(Refraction, SolidSphereIsBoundedAgainstTwoInterfaces) {
    const glm::vec3 centre(0.9f, 1.0f, 0.6f);
    const lc_ref::Mesh ball = sphere(centre, 0.55f);
    const Camera camera{{-1.5f, 1.5f, 1.6f}, centre, 45.0f};
    lc_material m = glass(1.5f);
    m.double_sided = 0;
    const RgbaImage local = draw(ball, m, true, camera);
    const Expected truth = trace(ball, {lc_ref::SecondaryRay::Kind::kTwoInterfaces, 1.5f}, camera);
    const Expected one = trace(ball, refraction(1.5f), camera);
    const ImageError vs_truth = compare_rgb(local, truth.image, truth.mask, kPixelThreshold);
    const ImageError vs_one = compare_rgb(local, one.image, one.mask, kPixelThreshold);
    std::printf(
        "[ measured ] glass sphere, local single interface vs two-interface truth: %s\n"
        "[ measured ] glass sphere, local single interface vs single-interface trace: %s\n",
        describe(vs_truth).c_str(), describe(vs_one).c_str());
    if (std::getenv("LC_TEST_WRITE_IMAGES")) {
        write_failure_images(current_test_file_name() + ".vs_truth", local, truth.image);
        write_failure_images(current_test_file_name() + ".vs_one", local, one.image);
    }
    EXPECT_GT(vs_truth.pixels, 1000u);
    EXPECT_LE(vs_truth.mean, 100.0) << "bounded: not garbage";
    // Against its own single-interface trace the technique is exact up to
    // filtering, as on the flat water.
    EXPECT_LE(vs_one.mean, kMaxMean);
    size_t black = 0;  // what a NaN would have become
    for (size_t i = 0; i < truth.mask.size(); ++i)
        if (truth.mask[i]) black += local.pixels[i * 4] + local.pixels[i * 4 + 1] + local.pixels[i * 4 + 2] == 0;
    EXPECT_EQ(black, 0u);
}

LC_INSTANTIATE_GL_TEST(Refraction);

class RefractionMirror : public RoomTest {
protected:
    RefractionMirror() {
        size_ = 64;
        color_format_ = LC_PLATFORM_COLOR_RGBA32F;
    }
};

TEST_P(RefractionMirror, ShaderDirectionEqualsCppMirror) {
    lc_material m = glass(1.33f);
    m.double_sided = 0;  // front faces only: the mirror check refracts with eta = 1 / ior
    expect_shader_equals_mirror(m);
}

LC_INSTANTIATE_GL_TEST(RefractionMirror);

}  // namespace
}  // namespace lc_test
