// Glossy reflections against the GGX truth (tools/reference, trace_glossy):
// a rough floor in the textured room at roughness 0.05 to 0.5, read from a
// 256^2 LC_MIPS_FILTERED box probe at one LOD per draw (the plain level) and
// per fragment (distance-based roughness), with the old mapping
// roughness * (levels - 1) as the control.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "support/room_test.h"

namespace lc_test {
namespace {

constexpr int kProbeSize = 256;
constexpr uint32_t kProbeLevels = 9;  // 256 down to 1
constexpr uint32_t kSize = 96;
constexpr int kCount = 5;
const float kRoughness[kCount] = {0.05f, 0.1f, 0.2f, 0.3f, 0.5f};
// Reflected directions per pixel in each of the two independent half
// truths (the truth is their mean): more where the lobe is wide, so that
// the truth's noise stays under 0.7 (0-255) at every roughness.
const int kHalfSamples[kCount] = {256, 256, 512, 1024, 1024};

// The roughness whose LOD, by the header's mapping (sigma = 2 atan(alpha /
// sqrt(1 + 2 alpha^2)) / sqrt(2 ln 2), LOD = log2(sigma * size)), is `lod`:
// how this test draws at another mapping's LOD through the public API.
float roughness_for_lod(float lod) {
    const double sigma = std::exp2(double(lod)) * LC_FILTERED_LOD_ANGLE / kProbeSize;
    const double t = std::tan(0.5 * sigma * std::sqrt(2.0 * std::log(2.0)));  // alpha / sqrt(1 + 2 alpha^2)
    return float(std::sqrt(t / std::sqrt(1.0 - 2.0 * t * t)));
}

// Mean over the masked pixels and channels of |a - b|, in 0-255 units.
double mean_difference(const lc_ref::Image& a, const lc_ref::Image& b, const std::vector<uint8_t>& mask) {
    double sum = 0.0;
    size_t count = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        const glm::vec3 d = glm::abs(a.rgb[i] - b.rgb[i]);
        sum += double(d.x + d.y + d.z);
        count += 3;
    }
    return count ? 255.0 * sum / double(count) : 0.0;
}

lc_ref::Image average(const lc_ref::Image& a, const lc_ref::Image& b) {
    lc_ref::Image mean = a;
    for (size_t i = 0; i < mean.rgb.size(); ++i) mean.rgb[i] = 0.5f * (a.rgb[i] + b.rgb[i]);
    return mean;
}

// One roughness's truths, traced once per process.
struct GlossyTruth {
    RgbaImage real;              // through the room: the mean of two independent halves
    RgbaImage proxy_only;        // the first half's samples through the box, read from the capture point
    double half_noise = 0.0;     // mean |half A - half B| / sqrt(2): one half's noise
    double noise = 0.0;          // mean |A - B| / 2: the noise of their mean, the truth used
    double proxy_vs_real = 0.0;  // mean |proxy-only - real|: the proxy's own error
};

class GlossyFloor : public RoomTest {
protected:
    GlossyFloor() { size_ = kSize; }

    void SetUp() override {
        RoomTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        static const auto faces = lc_ref::render_cubemap(environment(), Room{}.capture, kProbeSize, 2);
        lc_cubemap_desc d{};
        for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{kProbeSize, kProbeSize, faces[size_t(f)].data()};
        d.mips = LC_MIPS_FILTERED;
        d.label = "room (traced, filtered)";
        ASSERT_EQ(lc_cubemap_create(ctx_, &d, &filtered_), LC_OK) << log_.errors();
        ASSERT_EQ(create_room_probe(ctx_, room_, filtered_, true, &probe_), LC_OK) << log_.errors();
    }

    // The GGX truths of `roughness` from `camera`, with their noise.
    GlossyTruth truth(float roughness, int half_samples, const Camera& camera) {
        lc_ref::Scene floor;
        floor.add_mesh(floor_mirror(room_));
        floor.commit();
        const lc_ref::View view = reference_view(camera, size_);
        const lc_ref::BoxProxy box{room_.box_min, room_.box_max, room_.capture};
        const lc_ref::GlossyRay a{roughness, half_samples, 1}, b{roughness, half_samples, 2};
        const lc_ref::Image real_a = lc_ref::trace_glossy(floor, environment(), view, a);
        const lc_ref::Image real_b = lc_ref::trace_glossy(floor, environment(), view, b);
        // The proxy-only truth of the first half's very samples: its difference
        // from that half is the proxy's error alone, without noise.
        const lc_ref::Image proxy_a = lc_ref::trace_glossy(floor, environment(), view, a, &box);
        mask_ = erode(real_a.mask, size_, size_);
        GlossyTruth t;
        t.real = RgbaImage{size_, size_, average(real_a, real_b).rgba8()};
        t.proxy_only = RgbaImage{size_, size_, proxy_a.rgba8()};
        const double d = mean_difference(real_a, real_b, mask_);
        t.half_noise = d / std::sqrt(2.0);
        t.noise = d / 2.0;
        t.proxy_vs_real = mean_difference(real_a, proxy_a, mask_);
        return t;
    }

    RgbaImage draw_glossy(float roughness, lc_glossy glossy, const Camera& camera) {
        lc_material m{};
        m.reflectivity = 1.0f;
        m.roughness = roughness;
        m.glossy = glossy;
        return draw_with(floor_mirror(room_), m, probe_, camera);
    }

    ImageError error(const RgbaImage& image, const RgbaImage& truth) const {
        return compare_rgb(image, truth, mask_, kPixelThreshold);
    }

    lc_cubemap filtered_{0};
    lc_probe probe_{0};
    std::vector<uint8_t> mask_;
};

// Measured (EGL and OSMesa alike, 96^2, the truth the mean of 2 x 256 to
// 2 x 1024 samples), mean / p99 in 0-255 against the GGX truth:
//   roughness    plain        distance     old mapping   truth noise (half)
//   0.05         2.47 / 19    2.52 / 19    2.07          0.16 (0.23)
//   0.1          5.96 / 35    4.69 / 25    9.36          0.32 (0.45)
//   0.2          7.34 / 45    5.60 / 26    22.7          0.36 (0.51)
//   0.3          6.12 / 42    4.65 / 21    24.2          0.30 (0.42)
//   0.5          8.22 / 45    6.55 / 30    16.0          0.46 (0.65)
// The proxy-only truth equals the real one to 0.000 here (the room is its
// box), so all of the error is the filtering's: an isotropic Gaussian per
// draw (or per fragment) for a lobe that the oblique view stretches, and the
// 256^2 level 0 at 0.05, where the old mapping's LOD 0.4 happens to do a
// little better. The thresholds sit about 25% above the means and 20-30%
// above the p99s; the old mapping (roughness * (levels - 1)) is the control,
// measured 1.6-3.9x the plain level's mean from 0.1 up.
TEST_P(GlossyFloor, DistanceBasedRoughnessBeatsThePlainLevelAgainstTheGgxTruth) {
    const Camera camera{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}};  // RoomTest's floor/front view
    const double max_plain_mean[kCount] = {3.1, 7.5, 9.2, 7.7, 10.3};
    const double max_plain_p99[kCount] = {24, 44, 56, 53, 56};
    const double max_distance_mean[kCount] = {3.2, 5.9, 7.0, 5.8, 8.2};
    const double max_distance_p99[kCount] = {24, 32, 33, 27, 38};
    constexpr double kOldMappingRatio = 1.4;  // old mapping mean >= this x the plain level's, from 0.1 up
    std::printf(
        "[ measured ] roughness | plain mean p99 | distance mean p99 | old mapping mean | plain/dist vs "
        "proxy-only truth | proxy-only vs real | truth noise (half)\n");
    for (int k = 0; k < kCount; ++k) {
        const float r = kRoughness[k];
        const GlossyTruth t = truth(r, kHalfSamples[k], camera);
        const RgbaImage plain = draw_glossy(r, LC_GLOSSY_FILTERED_LEVEL, camera);
        const RgbaImage distance = draw_glossy(r, LC_GLOSSY_DISTANCE, camera);
        const RgbaImage old =
            draw_glossy(roughness_for_lod(r * float(kProbeLevels - 1)), LC_GLOSSY_FILTERED_LEVEL, camera);
        const ImageError e_plain = error(plain, t.real), e_distance = error(distance, t.real);
        const ImageError e_old = error(old, t.real);
        const ImageError p_plain = error(plain, t.proxy_only), p_distance = error(distance, t.proxy_only);
        std::printf(
            "[ measured ] %.2f      | %5.2f %5.1f    | %5.2f %5.1f       | %6.2f           | %5.2f %5.2f"
            "                   | %5.3f              | %5.3f (%5.3f)\n",
            double(r), e_plain.mean, e_plain.p99, e_distance.mean, e_distance.p99, e_old.mean, p_plain.mean,
            p_distance.mean, t.proxy_vs_real, t.noise, t.half_noise);
        if (std::getenv("LC_TEST_WRITE_IMAGES")) {
            char name[64];
            std::snprintf(name, sizeof name, ".r%.2f", double(r));
            write_failure_images(current_test_file_name() + name + ".plain", plain, t.real);
            write_failure_images(current_test_file_name() + name + ".distance", distance, t.real);
        }
        ASSERT_GT(e_plain.pixels, size_t(size_) * size_ / 4) << "the floor should fill a good part of the view";
        EXPECT_LE(e_plain.mean, max_plain_mean[k]) << "roughness " << r << " plain: " << describe(e_plain);
        EXPECT_LE(e_plain.p99, max_plain_p99[k]) << "roughness " << r << " plain: " << describe(e_plain);
        EXPECT_LE(e_distance.mean, max_distance_mean[k]) << "roughness " << r << ": " << describe(e_distance);
        EXPECT_LE(e_distance.p99, max_distance_p99[k]) << "roughness " << r << ": " << describe(e_distance);
        if (k == 3) {
            // The oriented box supplies its hit through its own function: with a
            // zero orientation it is the box, and so is its distance-based image.
            lc_probe_desc o{};
            o.cubemap = filtered_;
            o.proxy = LC_PROXY_OBB;
            for (int i = 0; i < 3; ++i) {
                o.position[i] = room_.capture[i];
                o.box_min[i] = room_.box_min[i];
                o.box_max[i] = room_.box_max[i];
            }
            lc_probe obb{0};
            ASSERT_EQ(lc_probe_create(ctx_, &o, &obb), LC_OK) << log_.errors();
            lc_material m{};
            m.reflectivity = 1.0f;
            m.roughness = r;
            m.glossy = LC_GLOSSY_DISTANCE;
            const int worst = largest_difference(draw_with(floor_mirror(room_), m, obb, camera), distance);
            std::printf("[ measured ] roughness %.2f distance-based, oriented box vs box: largest difference %d\n",
                        double(r), worst);
            EXPECT_LE(worst, 1) << "the oriented box's hit at a zero turn is the box's";
        }
        if (r >= 0.1f) {
            EXPECT_LT(e_distance.mean, e_plain.mean)
                << "roughness " << r << ": distance-based must beat the plain level";
            EXPECT_GE(e_old.mean, kOldMappingRatio * e_plain.mean)
                << "roughness " << r << ": the old mapping " << describe(e_old) << " should be clearly worse";
        }
        EXPECT_LE(t.noise, 0.7) << "the truth's own noise must stay small next to the errors it judges";
    }
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

LC_INSTANTIATE_GL_TEST(GlossyFloor);

}  // namespace
}  // namespace lc_test
