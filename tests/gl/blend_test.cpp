// Several probes blended per pixel (LC_BLENDING_INFLUENCES) against the
// Embree ground truth: an L-shaped room of two boxes joined by a wide
// opening, one box probe per wing, their influences overlapping across the
// opening. Thresholds (0-255 units): the blended probes meet mean <= 2 and
// p99 <= 24 in both wings (the issue's figures; RoomTest's box room is
// tighter because one box is its exact proxy, which no box is for an L);
// the control, one box probe around the whole L, is at least 5x worse in
// the far wing; and across the blend band the error is at most twice the
// error outside it (no seam).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "support/gl_fixture.h"
#include "support/host_program.h"
#include "support/images.h"
#include "support/room_scene.h"

#include "core/context.h"
#include "render/draw.h"
#include "render/probe_blending.h"

namespace lc_test {
namespace {

// The two wings: A is RoomTest's room; B, a corridor 1.2 m wide, leaves A's
// +x wall, its whole end open into A (the plane x = 3, z in [-2.1, -0.9]):
// a doorway's width, the full height.
constexpr glm::vec3 kWingAMin{-2.0f, 0.0f, -3.0f}, kWingAMax{3.0f, 2.5f, 2.0f};
constexpr glm::vec3 kWingBMin{3.0f, 0.0f, -2.1f}, kWingBMax{8.0f, 2.5f, -0.9f};
constexpr glm::vec3 kCaptureA{0.7f, 1.1f, -0.6f}, kCaptureB{5.6f, 1.2f, -1.6f};
// The blend band: 0.15 m either side of the opening. Each probe is read
// a little outside its own box there (its point clamped back onto the
// opening), so the band is kept narrow: wide, it mixes in a probe read far
// from where its proxy is right.
constexpr float kBandStart = 2.85f, kBandEnd = 3.15f;
constexpr float kMirrorHeight = 0.02f;

constexpr int kCubemapSize = 512;
constexpr double kMaxMean = 2.0, kMaxP99 = 24.0, kPixelThreshold = 24.0, kControlRatio = 5.0, kSeamRatio = 2.0;

// An axis-aligned rectangle [lo, hi] (lo[axis] == hi[axis]) facing +axis (facing > 0) or -axis.
lc_ref::Mesh rectangle(glm::vec3 lo, glm::vec3 hi, int axis, float facing) {
    const int b = (axis + 1) % 3, c = (axis + 2) % 3;
    glm::vec3 u(0.0f), v(0.0f);
    u[b] = hi[b] - lo[b];
    v[c] = hi[c] - lo[c];
    return facing > 0.0f ? quad(lo, u, v) : quad(lo, v, u);  // cross(e_b, e_c) = e_axis
}

// The wall texture of a surface facing along (axis, facing), as the box room's walls are numbered.
int texture_for(int axis, float facing) {
    const int facing_minus[3] = {0, 2, 4}, facing_plus[3] = {1, 3, 5};  // +X wall faces -x, ...
    return facing > 0.0f ? facing_plus[axis] : facing_minus[axis];
}

const lc_ref::Scene& l_room() {
    static const lc_ref::Scene* scene = [] {
        struct Piece {
            glm::vec3 lo, hi;
            int axis;
            float facing;
        };
        const Piece pieces[] = {
            {{-2, 0, -3}, {3, 0, 2}, 1, +1},         {{3, 0, -2.1f}, {8, 0, -0.9f}, 1, +1},      // floors
            {{-2, 2.5, -3}, {3, 2.5, 2}, 1, -1},     {{3, 2.5, -2.1f}, {8, 2.5, -0.9f}, 1, -1},  // ceilings
            {{-2, 0, -3}, {3, 2.5, -3}, 2, +1},      {{-2, 0, -3}, {-2, 2.5, 2}, 0, +1},         // A's walls
            {{-2, 0, 2}, {3, 2.5, 2}, 2, -1},        {{3, 0, -3}, {3, 2.5, -2.1f}, 0, -1},
            {{3, 0, -0.9f}, {3, 2.5, 2}, 0, -1},  // A's +x wall, beside the opening
            {{3, 0, -2.1f}, {8, 2.5, -2.1f}, 2, +1}, {{3, 0, -0.9f}, {8, 2.5, -0.9f}, 2, -1},  // the corridor's
            {{8, 0, -2.1f}, {8, 2.5, -0.9f}, 0, -1},
        };
        auto* s = new lc_ref::Scene();
        int textures[6];
        for (int w = 0; w < 6; ++w) textures[w] = s->add_texture(wall_texture(w));
        for (const Piece& p : pieces) {
            lc_ref::Mesh m = rectangle(p.lo, p.hi, p.axis, p.facing);
            m.texture = textures[texture_for(p.axis, p.facing)];
            m.wrap = lc_ref::Wrap::kClampToEdge;
            s->add_mesh(m);
        }
        s->commit();
        return s;
    }();
    return *scene;
}

// The floor mirror of both wings, one mesh (one draw), finely cut.
lc_ref::Mesh floor_mirror() {
    lc_ref::Mesh a = subdivided(rectangle({-2, kMirrorHeight, -3}, {3, kMirrorHeight, 2}, 1, +1), 8);
    const lc_ref::Mesh b = subdivided(rectangle({3, kMirrorHeight, -2.1f}, {8, kMirrorHeight, -0.9f}, 1, +1), 8);
    const uint32_t base = uint32_t(a.positions.size());
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    a.texcoords.insert(a.texcoords.end(), b.texcoords.begin(), b.texcoords.end());
    for (uint32_t i : b.indices) a.indices.push_back(base + i);
    return a;
}

// Which part of the floor a pixel's primary ray meets: 0 none, else wing and band.
struct FloorRegions {
    std::vector<uint8_t> wing_a, wing_b, band, outside_band;
};
FloorRegions floor_regions(const Camera& camera, uint32_t size, const std::vector<uint8_t>& mask) {
    FloorRegions r;
    for (auto* m : {&r.wing_a, &r.wing_b, &r.band, &r.outside_band}) m->assign(size_t(size) * size, 0);
    const glm::mat4 inverse = glm::inverse(camera.view_projection());
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            if (!mask[i]) continue;
            const glm::vec4 far =
                inverse * glm::vec4((x + 0.5f) / size * 2.0f - 1.0f, 1.0f - (y + 0.5f) / size * 2.0f, 1.0f, 1.0f);
            const glm::vec3 d = glm::vec3(far) / far.w - camera.eye;
            const glm::vec3 hit = camera.eye + d * ((kMirrorHeight - camera.eye.y) / d.y);
            (hit.x < kWingAMax.x ? r.wing_a : r.wing_b)[i] = 1;
            const bool in_band = hit.x > kBandStart && hit.x < kBandEnd;
            (in_band ? r.band : r.outside_band)[i] = 1;
        }
    return r;
}

class BlendTest : public GlTest {
protected:
    BlendTest() { size_ = 128; }

    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        ASSERT_EQ(cubemap_at(kCaptureA, &cubemap_a_), LC_OK) << log_.errors();
        ASSERT_EQ(cubemap_at(kCaptureB, &cubemap_b_), LC_OK) << log_.errors();

        // A's influence: its room and the band, hard-edged; B's: the corridor
        // and the band, rising from 0 to 1 across it. Both interior: no sky.
        // B, the smaller, takes its weight first.
        lc_probe_desc a = box_probe(cubemap_a_, kCaptureA, kWingAMin, kWingAMax, "wing A");
        a.influence.shape = LC_INFLUENCE_BOX;
        std::copy_n(&kWingAMin.x, 3, a.influence.box_min);
        const glm::vec3 a_reach{kBandEnd, kWingAMax.y, kWingAMax.z};
        std::copy_n(&a_reach.x, 3, a.influence.box_max);
        a.influence.interior = 1;
        ASSERT_EQ(lc_probe_create(ctx_, &a, &wing_a_), LC_OK) << log_.errors();

        lc_probe_desc b = box_probe(cubemap_b_, kCaptureB, kWingBMin, kWingBMax, "wing B");
        b.influence.shape = LC_INFLUENCE_BOX;
        const glm::vec3 b_reach{kBandStart, kWingBMin.y, kWingBMin.z};
        std::copy_n(&b_reach.x, 3, b.influence.box_min);
        std::copy_n(&kWingBMax.x, 3, b.influence.box_max);
        b.influence.blend_distance[0] = kBandEnd - kBandStart;  // its -x face: rises across the band
        b.influence.interior = 1;
        ASSERT_EQ(lc_probe_create(ctx_, &b, &wing_b_), LC_OK) << log_.errors();

        // The control: one box around the whole L, captured in wing A.
        const lc_probe_desc whole =
            box_probe(cubemap_a_, kCaptureA, kWingAMin, {kWingBMax.x, kWingAMax.y, kWingAMax.z}, "L");
        ASSERT_EQ(lc_probe_create(ctx_, &whole, &whole_l_), LC_OK) << log_.errors();
    }

    static lc_probe_desc box_probe(lc_cubemap cubemap, glm::vec3 capture, glm::vec3 lo, glm::vec3 hi,
                                   const char* label) {
        lc_probe_desc d{};
        d.cubemap = cubemap;
        d.proxy = LC_PROXY_BOX;
        std::copy_n(&capture.x, 3, d.position);
        std::copy_n(&lo.x, 3, d.box_min);
        std::copy_n(&hi.x, 3, d.box_max);
        d.label = label;
        return d;
    }

    lc_result cubemap_at(glm::vec3 capture, lc_cubemap* out) {
        return create_module_cubemap(ctx_, lc_ref::render_cubemap(l_room(), capture, kCubemapSize, 2), kCubemapSize,
                                     out);
    }

    // The floor drawn from `camera`, blending (environment {0}: no fallback,
    // both probes interior) or with `probe` alone.
    RgbaImage draw(const Camera& camera, bool blend, lc_probe probe = {0}) {
        return draw(floor_mirror(), camera, blend, probe);
    }
    RgbaImage draw(const lc_ref::Mesh& surface, const Camera& camera, bool blend, lc_probe probe) {
        lc_mesh mesh{0};
        EXPECT_EQ(create_module_mesh(ctx_, surface, &mesh), LC_OK) << log_.errors();
        lc_draw_desc d{};
        d.mesh = mesh;
        d.material.reflectivity = 1.0f;
        d.material.environment = probe;
        d.material.blending = blend ? LC_BLENDING_INFLUENCES : LC_BLENDING_NONE;
        aim(camera, &d);
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
        return RgbaImage{size_, size_, read_rgba8()};
    }

    struct Truth {
        RgbaImage image;
        std::vector<uint8_t> mask;
    };
    Truth trace(const Camera& camera) {
        lc_ref::Scene surfaces;
        surfaces.add_mesh(floor_mirror());
        surfaces.commit();
        const lc_ref::Image image =
            lc_ref::trace(surfaces, l_room(), reference_view(camera, size_), {lc_ref::SecondaryRay::Kind::kReflection});
        return Truth{RgbaImage{size_, size_, image.rgba8()}, erode(image.mask, size_, size_)};
    }

    ImageError measure(const RgbaImage& image, const Truth& truth, const std::vector<uint8_t>& region) {
        std::vector<uint8_t> mask(truth.mask.size());
        for (size_t i = 0; i < mask.size(); ++i) mask[i] = truth.mask[i] && region[i];
        return compare_rgb(image, truth.image, mask, kPixelThreshold);
    }

    void write_images(const std::string& view, const RgbaImage& image, const Truth& truth) {
        if (std::getenv("LC_TEST_WRITE_IMAGES"))
            write_failure_images(current_test_file_name() + "." + view, image, truth.image);
    }

    void expect_weights_equal_mirror(bool shapes);

    lc_cubemap cubemap_a_{0}, cubemap_b_{0};
    lc_probe wing_a_{0}, wing_b_{0}, whole_l_{0};
};

const Camera kWingAView{{2.6f, 2.0f, 1.6f}, {-0.5f, 0.0f, -1.5f}};
const Camera kWingBView{{3.4f, 1.9f, -1.5f}, {6.5f, 0.0f, -1.5f}};
const Camera kDoorwayView{{1.2f, 1.6f, -1.5f}, {3.2f, 0.0f, -1.5f}};

// The two wings' views, each measured over its own wing's floor.
struct WingView {
    const char* name;
    Camera camera;
    bool in_a;
};
const WingView kWingViews[] = {{"wing A", kWingAView, true}, {"wing B", kWingBView, false}};

TEST_P(BlendTest, TwoBlendedProbesMeetTheThresholdsInBothWingsWhereOneBoxForTheWholeLFails) {
    for (const WingView& v : kWingViews) {
        const Truth truth = trace(v.camera);
        const FloorRegions regions = floor_regions(v.camera, size_, truth.mask);
        const RgbaImage blended = draw(v.camera, true);
        const RgbaImage whole = draw(v.camera, false, whole_l_);
        write_images(std::string(v.name) + ".blended", blended, truth);
        write_images(std::string(v.name) + ".one_box", whole, truth);
        const std::vector<uint8_t>& wing = v.in_a ? regions.wing_a : regions.wing_b;
        const ImageError e_blend = measure(blended, truth, wing), e_whole = measure(whole, truth, wing);
        std::printf("[ measured ] %-8s blended  %s\n[ measured ] %-8s one box  %s\n", v.name, describe(e_blend).c_str(),
                    v.name, describe(e_whole).c_str());
        ASSERT_GT(e_blend.pixels, size_t(size_) * size_ / 10) << v.name << ": the wing's floor should fill the view";
        EXPECT_LE(e_blend.mean, kMaxMean) << v.name << ": " << describe(e_blend);
        EXPECT_LE(e_blend.p99, kMaxP99) << v.name << ": " << describe(e_blend);
        if (!v.in_a) EXPECT_GE(e_whole.mean, kControlRatio * e_blend.mean) << "one box for the whole L, far wing";
    }
}

TEST_P(BlendTest, AcrossTheBlendBandTheErrorStaysWithinTwiceTheErrorOutsideIt) {
    const Truth truth = trace(kDoorwayView);
    const FloorRegions regions = floor_regions(kDoorwayView, size_, truth.mask);
    const RgbaImage blended = draw(kDoorwayView, true);
    write_images("doorway.blended", blended, truth);
    const ImageError band = measure(blended, truth, regions.band),
                     outside = measure(blended, truth, regions.outside_band);
    std::printf("[ measured ] band     %s\n[ measured ] outside  %s\n", describe(band).c_str(),
                describe(outside).c_str());
    ASSERT_GT(band.pixels, size_t(size_) * size_ / 50) << "the band should fill a good part of the view";
    ASSERT_GT(outside.pixels, size_t(size_) * size_ / 20);
    EXPECT_LE(band.mean, kSeamRatio * outside.mean) << "a seam across the band";
    // The control: wing A's probe alone, read on the far side of the opening, is clearly worse in the band.
    const RgbaImage a_alone = draw(kDoorwayView, false, wing_a_);
    const ImageError a_band = measure(a_alone, truth, regions.band);
    std::printf("[ measured ] band, wing A alone  %s\n", describe(a_band).c_str());
    EXPECT_GE(a_band.mean, kSeamRatio * band.mean) << "blending should beat the near wing's probe alone in the band";
}

// The mean RGB change between two frames, over the pixels both cover.
double frame_change(const RgbaImage& a, const RgbaImage& b) {
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i + 3 < a.pixels.size(); i += 4) {
        const bool covered_a = a.pixels[i] || a.pixels[i + 1] || a.pixels[i + 2];
        const bool covered_b = b.pixels[i] || b.pixels[i + 1] || b.pixels[i + 2];
        if (!covered_a || !covered_b) continue;
        for (int c = 0; c < 3; ++c) sum += std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]));
        n += 3;
    }
    return n ? sum / double(n) : 0.0;
}

// A mirror ball carried through the opening, the camera following it (so
// it covers the same pixels in every frame and what changes is its
// reflection): the largest change from one frame to the next, blended,
// against wing A's probe alone (one probe: no switch at all) and the
// control, a hard switch from A's probe to B's at the opening, which jumps.
TEST_P(BlendTest, ABallCarriedThroughTheOpeningShowsNoJump) {
    constexpr int kFrames = 31;
    constexpr float kFrom = 1.8f, kTo = 4.2f, kRadius = 0.3f;
    double largest[3] = {0, 0, 0};  // blended, A alone, hard switch
    RgbaImage previous[3];
    for (int f = 0; f < kFrames; ++f) {
        const glm::vec3 centre{kFrom + (kTo - kFrom) * f / (kFrames - 1), 1.0f, -1.5f};
        const lc_ref::Mesh ball = sphere(centre, kRadius, 24, 48);
        const Camera camera{centre + glm::vec3(-0.9f, 0.35f, 0.25f), centre, 40.0f};
        const RgbaImage frames[3] = {draw(ball, camera, true, {0}), draw(ball, camera, false, wing_a_),
                                     draw(ball, camera, false, centre.x < kWingAMax.x ? wing_a_ : wing_b_)};
        for (int k = 0; k < 3; ++k) {
            if (f > 0) largest[k] = std::max(largest[k], frame_change(previous[k], frames[k]));
            previous[k] = frames[k];
        }
    }
    std::printf("[ measured ] largest frame-to-frame change: blended %.2f, wing A alone %.2f, hard switch %.2f\n",
                largest[0], largest[1], largest[2]);
    EXPECT_LE(largest[0], 1.5 * largest[1]) << "blending adds a jump that one probe does not have";
    EXPECT_GE(largest[2], 2.0 * largest[0]) << "the control: a hard switch at the opening must jump";
}

// The fallback: a uniform magenta sky. With wing A's probe given a blend
// distance at its walls, an exterior probe lets the sky in across that band
// and an interior one does not; a surface outside every influence reflects
// the sky alone. Measured as the difference between the draw with the sky
// and the same draw with no fallback (where the base colour, black, takes
// the leftover): exactly the sky's share.
TEST_P(BlendTest, InteriorProbesLetNoSkyInAndOutsideEveryInfluenceTheSkyAlone) {
    constexpr int kSkySize = 8;
    const std::vector<std::vector<uint8_t>> faces(6, [] {
        std::vector<uint8_t> face(kSkySize * kSkySize * 4);
        for (size_t i = 0; i < face.size(); i += 4)
            face[i] = 255, face[i + 1] = 0, face[i + 2] = 255, face[i + 3] = 255;
        return face;
    }());
    lc_cubemap sky_cubemap{0};
    ASSERT_EQ(create_module_cubemap(ctx_, faces, kSkySize, &sky_cubemap), LC_OK) << log_.errors();
    lc_probe_desc sky_desc{};
    sky_desc.cubemap = sky_cubemap;
    sky_desc.label = "sky";
    lc_probe sky{0};
    ASSERT_EQ(lc_probe_create(ctx_, &sky_desc, &sky), LC_OK) << log_.errors();

    auto room_probe = [&](bool interior) {
        lc_probe_desc a = box_probe(cubemap_a_, kCaptureA, kWingAMin, kWingAMax, interior ? "A interior" : "A open");
        a.influence.shape = LC_INFLUENCE_BOX;
        std::copy_n(&kWingAMin.x, 3, a.influence.box_min);
        std::copy_n(&kWingAMax.x, 3, a.influence.box_max);
        std::fill_n(a.influence.blend_distance, 6, 0.5f);
        a.influence.blend_distance[2] = a.influence.blend_distance[3] = 0.0f;  // floor and ceiling: hard
        a.influence.interior = interior ? 1 : 0;
        lc_probe p{0};
        EXPECT_EQ(lc_probe_create(ctx_, &a, &p), LC_OK) << log_.errors();
        return p;
    };
    // The sky's share of a draw: `probe` blended, with the sky as fallback and with none.
    auto sky_share = [&](const lc_ref::Mesh& surface, const Camera& camera, lc_probe probe, int* largest) {
        lc_mesh mesh{0};
        EXPECT_EQ(create_module_mesh(ctx_, surface, &mesh), LC_OK) << log_.errors();
        RgbaImage images[2];
        for (int with_sky = 0; with_sky < 2; ++with_sky) {
            lc_draw_desc d{};
            d.mesh = mesh;
            d.material.reflectivity = 1.0f;
            d.material.blending = LC_BLENDING_INFLUENCES;
            d.material.environment = with_sky ? sky : lc_probe{0};
            d.blend_probes[0] = probe;
            aim(camera, &d);
            lc_platform_clear(platform_, 0, 0, 0, 1);
            EXPECT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
            images[with_sky] = RgbaImage{size_, size_, read_rgba8()};
        }
        EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
        size_t leaking = 0;
        *largest = 0;
        for (size_t i = 0; i < images[0].pixels.size(); i += 4) {
            const int red = int(images[1].pixels[i]) - int(images[0].pixels[i]);
            *largest = std::max(*largest, red);
            leaking += red > 8;
        }
        return leaking;
    };
    const lc_ref::Mesh floor_a = subdivided(rectangle({-2, kMirrorHeight, -3}, {3, kMirrorHeight, 2}, 1, +1), 8);
    int largest_open = 0, largest_interior = 0;
    const size_t open = sky_share(floor_a, kWingAView, room_probe(false), &largest_open);
    const size_t interior = sky_share(floor_a, kWingAView, room_probe(true), &largest_interior);
    std::printf(
        "[ measured ] sky in the room: exterior probe %zu pixels (up to %d/255 of red), interior %zu (up to %d)\n",
        open, largest_open, interior, largest_interior);
    EXPECT_GT(open, size_t(size_) * size_ / 50) << "the control: an exterior probe's band lets the sky in";
    EXPECT_GT(largest_open, 100);
    EXPECT_LE(largest_interior, 1) << "an interior probe lets no sky in";

    // A floor far outside every influence, its probes found from its bounds: the sky alone.
    lc_mesh far_floor{0};
    ASSERT_EQ(create_module_mesh(ctx_, rectangle({20, 0, -1}, {22, 0, 1}, 1, +1), &far_floor), LC_OK);
    lc_draw_desc d{};
    d.mesh = far_floor;
    d.material.reflectivity = 1.0f;
    d.material.blending = LC_BLENDING_INFLUENCES;
    d.material.environment = sky;
    aim(Camera{{21.0f, 1.5f, 2.5f}, {21.0f, 0.0f, 0.0f}}, &d);
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    EXPECT_EQ(lc::detail::variant_for(ctx_, d), lc::detail::VariantKey(lc::detail::kVariantEnvironment))
        << "no influence reached: the fallback's plain variant, no blending code";
    const std::vector<uint8_t> image = read_rgba8();
    size_t covered = 0, sky_coloured = 0;
    for (size_t i = 0; i < image.size(); i += 4) {
        if (!(image[i] || image[i + 1] || image[i + 2])) continue;
        ++covered;
        sky_coloured += image[i] == 255 && image[i + 1] == 0 && image[i + 2] == 255;
    }
    EXPECT_GT(covered, size_t(size_) * size_ / 10);
    EXPECT_EQ(sky_coloured, covered) << "outside every influence: the sky, and nothing else";
    EXPECT_EQ(lc_mesh_destroy(ctx_, far_floor), LC_OK);
}

// A draw that lies where one probe has full weight reads it alone: the
// registered influences are found from the draw's bounds (no list), the
// variant is the plain box probe's, with no blending code, and the image is
// the plain draw's, byte for byte. The floor patch's bounding sphere pokes
// through the floor, so its box's corners are what show it is inside. The
// control: a patch reaching into the band blends the two wings.
TEST_P(BlendTest, ADrawInsideOneInfluenceReadsThatProbeAloneWithNoBlendingCode) {
    const lc_ref::Mesh inside = subdivided(rectangle({-1.5, kMirrorHeight, -2.5}, {1.5, kMirrorHeight, 1.5}, 1, +1), 4);
    const lc_ref::Mesh reaching =
        subdivided(rectangle({-1.5, kMirrorHeight, -2.5}, {3.0, kMirrorHeight, 1.5}, 1, +1), 4);
    auto variant = [&](const lc_ref::Mesh& surface) {
        lc_mesh mesh{0};
        EXPECT_EQ(create_module_mesh(ctx_, surface, &mesh), LC_OK) << log_.errors();
        lc_draw_desc d{};
        d.mesh = mesh;
        d.material.reflectivity = 1.0f;
        d.material.blending = LC_BLENDING_INFLUENCES;
        aim(kWingAView, &d);
        const lc::detail::VariantKey key = lc::detail::variant_for(ctx_, d);
        EXPECT_EQ(lc_mesh_destroy(ctx_, mesh), LC_OK);
        return key;
    };
    EXPECT_EQ(variant(inside), lc::detail::VariantKey(lc::detail::kVariantEnvironment | lc::detail::kVariantLocalBox))
        << "inside wing A's influence: its probe alone";
    EXPECT_EQ(variant(reaching), lc::detail::VariantKey(lc::detail::kVariantEnvironment | lc::detail::kVariantBlend |
                                                        lc::detail::kVariantBlendTwo))
        << "the control: into the band, both wings";
    const RgbaImage alone = draw(inside, kWingAView, true, lc_probe{0});
    const RgbaImage plain = draw(inside, kWingAView, false, wing_a_);
    EXPECT_EQ(alone.pixels, plain.pixels) << "read alone, the blending draw is the plain draw";
}

// Past LC_MAX_BLENDED_PROBES, the lowest in blend order are left out with
// one warning per context that names them, and the draw still succeeds.
TEST_P(BlendTest, PastFourProbesTheLowestAreLeftOutWithOneWarningNamingThem) {
    const char* const labels[3] = {"extra 1", "extra 2", "extra 3"};
    for (int k = 0; k < 3; ++k) {  // three more over wing A, priorities below the fixture's wings (0)
        lc_probe_desc d = box_probe(cubemap_a_, kCaptureA, kWingAMin, kWingAMax, labels[k]);
        d.influence.shape = LC_INFLUENCE_BOX;
        std::copy_n(&kWingAMin.x, 3, d.influence.box_min);
        std::copy_n(&kWingAMax.x, 3, d.influence.box_max);
        d.influence.priority = -1 - k;
        lc_probe p{0};
        ASSERT_EQ(lc_probe_create(ctx_, &d, &p), LC_OK) << log_.errors();
    }
    log_.clear();
    draw(kDoorwayView, true);  // each draw asserts LC_OK
    draw(kDoorwayView, true);
    std::vector<std::string> warnings;
    for (const auto& [level, line] : log_.lines)
        if (level == LC_LOG_WARNING) warnings.push_back(line);
    ASSERT_EQ(warnings.size(), 1u) << "one warning per context";
    EXPECT_NE(warnings[0].find("'extra 3'"), std::string::npos) << warnings[0];
    EXPECT_EQ(warnings[0].find("'extra 2'"), std::string::npos) << "the fourth probe is kept: " << warnings[0];
    EXPECT_EQ(log_.errors(), "");
}

// The shader's weights against their C++ mirror (math/blend_weights.h):
// three probes whose cubemaps are pure red, green and blue, no fallback, so
// a mirror floor's colour is 255 times the weights. Two boxes overlapping
// across a 1 m band and a sphere of higher priority over both, with a
// 0.7 m band; every pixel compared with the mirror at its floor point.
// The shader's weights against their C++ mirror on a floor under three
// probes of one colour each: two boxes side by side and a sphere over
// their facing sides. `shapes`: the second box's proxy and influence turned
// 25 degrees about the vertical through its capture point and the sphere's
// proxy a sphere (LC_BLEND_SHAPES), so the turned influence's weights are
// held to the mirror too.
void BlendTest::expect_weights_equal_mirror(bool shapes) {
    const uint8_t colours[3][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    lc_probe probes[3] = {};
    for (int k = 0; k < 3; ++k) {
        std::vector<std::vector<uint8_t>> faces(6, std::vector<uint8_t>(4 * 4 * 4, 255));
        for (auto& face : faces)
            for (size_t i = 0; i < face.size(); i += 4) std::copy_n(colours[k], 3, &face[i]);
        lc_cubemap cubemap{0};
        ASSERT_EQ(create_module_cubemap(ctx_, faces, 4, &cubemap), LC_OK) << log_.errors();
        const glm::vec3 lo{k == 1 ? 3.0f : 0.0f, 0.0f, 0.0f}, hi{k == 1 ? 7.0f : 4.0f, 3.0f, 4.0f};
        lc_probe_desc d = box_probe(cubemap, 0.5f * (lo + hi), lo, hi, "coloured");
        d.influence.shape = k == 2 ? LC_INFLUENCE_SPHERE : LC_INFLUENCE_BOX;
        std::copy_n(&lo.x, 3, d.influence.box_min);
        std::copy_n(&hi.x, 3, d.influence.box_max);
        d.influence.blend_distance[k == 1 ? 0 : 1] = 1.0f;  // the boxes' facing sides
        if (k == 2) {
            const float centre[3] = {2.5f, 0.0f, 2.0f};
            std::copy_n(centre, 3, d.influence.sphere_center);
            d.influence.sphere_radius = 1.5f;
            d.influence.blend_distance[0] = 0.7f;
            d.influence.priority = 1;
        }
        if (shapes && k == 1) {
            const float turn[4] = {0.0f, std::sin(glm::radians(12.5f)), 0.0f, std::cos(glm::radians(12.5f))};
            d.proxy = LC_PROXY_OBB;
            std::copy_n(turn, 4, d.orientation);
            d.influence.shape = LC_INFLUENCE_OBB;
            std::copy_n(turn, 4, d.influence.orientation);
        }
        if (shapes && k == 2) {
            d.proxy = LC_PROXY_SPHERE;
            std::copy_n(d.position, 3, d.sphere_center);
            d.sphere_radius = 2.0f;
        }
        ASSERT_EQ(lc_probe_create(ctx_, &d, &probes[k]), LC_OK) << log_.errors();
    }
    constexpr float kHeight = 0.01f;
    lc_mesh floor{0};
    ASSERT_EQ(create_module_mesh(ctx_, subdivided(rectangle({0, kHeight, 0}, {7, kHeight, 4}, 1, +1), 4), &floor),
              LC_OK);
    const Camera camera{{3.5f, 5.0f, 5.5f}, {3.5f, 0.0f, 2.0f}};
    lc_draw_desc d{};
    d.mesh = floor;
    d.material.reflectivity = 1.0f;
    d.material.blending = LC_BLENDING_INFLUENCES;
    std::copy_n(probes, 3, d.blend_probes);  // the fixture's wings have influences too
    aim(camera, &d);
    EXPECT_EQ(lc::detail::variant_for(ctx_, d),
              lc::detail::VariantKey(lc::detail::kVariantEnvironment | lc::detail::kVariantBlend |
                                     lc::detail::kVariantBlendThree | (shapes ? lc::detail::kVariantBlendShapes : 0)));
    lc_platform_clear(platform_, 0, 0, 0, 1);
    ASSERT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
    const std::vector<uint8_t> image = read_rgba8();

    // The mirror: the same selection and frames the draw makes.
    std::vector<const lc::detail::Probe*> registered;
    for (const lc_probe& p : probes) registered.push_back(ctx_->probes.get(p.id));
    const lc::detail::BlendSelection selection = lc::detail::select_blend_probes(registered, nullptr);
    ASSERT_EQ(selection.count, 3);
    const lc::detail::BlendSpace space = lc::detail::blend_space(selection.probes, selection.count);
    std::vector<lc::detail::InfluenceFrame> frames;
    for (int k = 0; k < selection.count; ++k)
        frames.push_back(lc::detail::influence_frame(selection.probes[k]->influence, space));
    const glm::mat4 inverse = glm::inverse(camera.view_projection());
    double largest = 0.0;
    size_t compared = 0, in_bands = 0;
    for (uint32_t y = 0; y < size_; ++y)
        for (uint32_t x = 0; x < size_; ++x) {
            const uint8_t* px = &image[(size_t(y) * size_ + x) * 4];
            const glm::vec4 far =
                inverse * glm::vec4((x + 0.5f) / size_ * 2.0f - 1.0f, 1.0f - (y + 0.5f) / size_ * 2.0f, 1.0f, 1.0f);
            const glm::vec3 ray = glm::vec3(far) / far.w - camera.eye;
            const glm::vec3 hit = camera.eye + ray * ((kHeight - camera.eye.y) / ray.y);
            if (hit.x < 0.02f || hit.x > 6.98f || hit.z < 0.02f || hit.z > 3.98f) continue;  // edges: coverage
            double w[4];
            lc::detail::blend_weights(frames.data(), 3, space.to_blend(glm::dvec3(hit)), w);
            double expected[3] = {0, 0, 0};
            for (size_t k = 0; k < 3; ++k) {
                const int colour =
                    int(std::find(registered.begin(), registered.end(), selection.probes[k]) - registered.begin());
                for (int c = 0; c < 3; ++c) expected[c] += w[k] * colours[colour][c];
            }
            for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(double(px[c]) - expected[c]));
            ++compared;
            in_bands += w[0] > 0.01 && w[0] < 0.99;
        }
    std::printf("[ measured ] weights%s, shader against mirror: largest %.2f/255 over %zu pixels (%zu in a band)\n",
                shapes ? " (turned, sphere)" : "", largest, compared, in_bands);
    EXPECT_GT(compared, size_t(size_) * size_ / 4);
    EXPECT_GT(in_bands, size_t(size_) * size_ / 50) << "the bands should be seen";
    // RGBA8 rounding (0.5) and a pixel centre's hit point against the
    // rasterized one's: 2 units.
    EXPECT_LE(largest, 2.0);
    EXPECT_EQ(lc_mesh_destroy(ctx_, floor), LC_OK);
}

TEST_P(BlendTest, ShaderWeightsEqualTheirCppMirror) { expect_weights_equal_mirror(false); }
TEST_P(BlendTest, TurnedInfluenceWeightsEqualTheirCppMirror) { expect_weights_equal_mirror(true); }

// The blend in a host's own shaders (lc_blend_get_shader_params): the
// host's stages, block and vertex array read the two wings' probes through
// the library's lc_blend_take / lc_blend_finish / lc_blend_lookup.
const char* const kHostBlendVertex = R"(
layout(std140) uniform HostBlend { mat4 model_to_blend; lc_blend_slot slot[4]; } blend;
uniform mat4 u_view_projection;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_world;
out vec3 v_blend;
out vec3 v_normal;
void main() {
    v_world = a_position;  // the identity model
    v_blend = (blend.model_to_blend * vec4(a_position, 1.0)).xyz;
    v_normal = a_normal;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";
// Blended, or (the control) slot 0's probe alone at full weight.
const char* const kHostBlendFragment = R"(
layout(std140) uniform HostBlend { mat4 model_to_blend; lc_blend_slot slot[4]; } blend;
uniform samplerCube u_slot_0;
uniform samplerCube u_slot_1;
uniform vec3 u_eye;
uniform int u_blended;
in vec3 v_world;
in vec3 v_blend;
in vec3 v_normal;
out vec4 colour;
void main() {
    vec3 ray = reflect(normalize(v_world - u_eye), normalize(v_normal));
    vec4 w = vec4(1.0, 0.0, 0.0, 0.0);
    if (u_blended != 0) {
        float taken = 0.0, interior = 0.0;
        w[0] = lc_blend_take(blend.slot[0], v_blend, taken, interior);
        w[1] = lc_blend_take(blend.slot[1], v_blend, taken, interior);
        lc_blend_finish(taken, interior, w);  // no fallback: its share is dropped
    }
    vec3 c = w[0] * textureLod(u_slot_0, lc_blend_lookup(blend.slot[0], v_blend, ray), blend.slot[0].lod).rgb;
    c += w[1] * textureLod(u_slot_1, lc_blend_lookup(blend.slot[1], v_blend, ray), blend.slot[1].lod).rgb;
    colour = vec4(c, 1.0);
}
)";

class HostBlend : public BlendTest {
protected:
    // The host's draw of the floor from `camera`, blended or not.
    RgbaImage host_draw(const Camera& camera, bool blended) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const GLuint program = host_program(gl, kHostBlendVertex, kHostBlendFragment);
        const lc_probe wings[2] = {wing_a_, wing_b_};
        lc_blend_shader_params params{};
        lc_probe slots[LC_MAX_BLENDED_PROBES];
        // No GL call: the context's GL table is emptied around it (a call would crash).
        const lc::detail::GlApi module_gl = ctx_->gl;
        ctx_->gl = lc::detail::GlApi{};
        const lc_result filled = lc_blend_get_shader_params(ctx_, wings, 2, nullptr, 0.0f, &params, slots);
        ctx_->gl = module_gl;
        EXPECT_EQ(filled, LC_OK) << log_.errors();
        // Blend order: the same priority, so the smaller volume, B's corridor, first.
        EXPECT_EQ(slots[0].id, wing_b_.id);
        EXPECT_EQ(slots[1].id, wing_a_.id);
        EXPECT_EQ(slots[2].id, 0u);
        GLuint block = 0;
        gl.GenBuffers(1, &block);
        gl.BindBuffer(GL_UNIFORM_BUFFER, block);
        gl.BufferData(GL_UNIFORM_BUFFER, sizeof params, &params, GL_STATIC_DRAW);
        gl.UniformBlockBinding(program, gl.GetUniformBlockIndex(program, "HostBlend"), 12);
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 12, block);
        HostMesh mesh(gl, floor_mirror());
        gl.UseProgram(program);
        for (int k = 0; k < 2; ++k) {
            uint32_t texture = 0;
            EXPECT_EQ(lc_cubemap_gl_texture(ctx_, slots[k].id == wing_a_.id ? cubemap_a_ : cubemap_b_, &texture),
                      LC_OK);
            gl.ActiveTexture(GL_TEXTURE0 + k);
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
            gl.Uniform1i(gl.GetUniformLocation(program, k ? "u_slot_1" : "u_slot_0"), k);
        }
        gl.Uniform1i(gl.GetUniformLocation(program, "u_blended"), blended ? 1 : 0);
        gl.Uniform3fv(gl.GetUniformLocation(program, "u_eye"), 1, glm::value_ptr(camera.eye));
        gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_view_projection"), 1, GL_FALSE,
                            glm::value_ptr(camera.view_projection()));
        lc_platform_clear(platform_, 0, 0, 0, 1);
        gl.Enable(GL_DEPTH_TEST);
        mesh.draw(gl);
        gl.Disable(GL_DEPTH_TEST);
        RgbaImage image{size_, size_, read_rgba8()};
        for (int k = 1; k >= 0; --k) {
            gl.ActiveTexture(GL_TEXTURE0 + k);
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
        }
        gl.UseProgram(0);
        mesh.destroy(gl);
        gl.DeleteBuffers(1, &block);
        gl.DeleteProgram(program);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        return image;
    }
};

// lc_draw's thresholds against the truth in both wings, and lc_draw's own
// blend within RGBA8 rounding; the control (the first slot's probe alone)
// fails them in wing A, which that probe does not see.
TEST_P(HostBlend, AHostsOwnShaderBlendsAsLcDrawDoes) {
    for (const WingView& v : kWingViews) {
        const Truth truth = trace(v.camera);
        const FloorRegions regions = floor_regions(v.camera, size_, truth.mask);
        const std::vector<uint8_t>& wing = v.in_a ? regions.wing_a : regions.wing_b;
        const RgbaImage host = host_draw(v.camera, true);
        const ImageError e_host = measure(host, truth, wing);
        const ImageError e_control = measure(host_draw(v.camera, false), truth, wing);
        const ImageError e_module = compare_rgb(host, draw(v.camera, true), truth.mask, kPixelThreshold);
        std::printf(
            "[ measured ] %-8s host blend %s\n[ measured ] %-8s host, slot 0 alone %s\n"
            "[ measured ] %-8s host blend vs lc_draw's %s\n",
            v.name, describe(e_host).c_str(), v.name, describe(e_control).c_str(), v.name, describe(e_module).c_str());
        write_images(std::string(v.name) + ".host_blend", host, truth);
        ASSERT_GT(e_host.pixels, size_t(size_) * size_ / 10) << v.name;
        EXPECT_LE(e_host.mean, kMaxMean) << v.name;
        EXPECT_LE(e_host.p99, kMaxP99) << v.name;
        EXPECT_LE(e_module.mean, 0.5) << v.name << ": the host's blend is lc_draw's";
        if (v.in_a)
            EXPECT_GE(e_control.mean, kControlRatio * e_host.mean) << "the control: corridor B's probe alone in A";
    }
}

// Bad input: its error and one line each, and nothing written.
TEST_P(HostBlend, BadProbeListsAreRefusedWithOneLineEach) {
    lc_blend_shader_params params{};
    lc_probe slots[LC_MAX_BLENDED_PROBES];
    const lc_probe twice[2] = {wing_a_, wing_a_}, no_influence[2] = {wing_a_, whole_l_}, stale[1] = {{0xdead}};
    const lc_probe five[5] = {wing_a_, wing_b_, wing_a_, wing_b_, wing_a_};
    const float nan_model[16] = {NAN};
    struct Case {
        const char* what;
        const lc_probe* probes;
        uint32_t count;
        const float* model;
        float roughness;
        lc_result expected;
    } cases[] = {
        {"the same probe twice", twice, 2, nullptr, 0.0f, LC_ERROR_INVALID_ARGUMENT},
        {"a probe with no influence", no_influence, 2, nullptr, 0.0f, LC_ERROR_INVALID_ARGUMENT},
        {"no probe", twice, 0, nullptr, 0.0f, LC_ERROR_INVALID_ARGUMENT},
        {"five probes", five, 5, nullptr, 0.0f, LC_ERROR_INVALID_ARGUMENT},
        {"a NaN model", twice, 1, nan_model, 0.0f, LC_ERROR_INVALID_ARGUMENT},
        {"roughness 2", twice, 1, nullptr, 2.0f, LC_ERROR_INVALID_ARGUMENT},
        {"a stale handle", stale, 1, nullptr, 0.0f, LC_ERROR_INVALID_HANDLE},
    };
    for (const Case& c : cases) {
        log_.clear();
        EXPECT_EQ(lc_blend_get_shader_params(ctx_, c.probes, c.count, c.model, c.roughness, &params, slots), c.expected)
            << c.what;
        EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << c.what << ":\n" << log_.errors();
    }
    EXPECT_EQ(lc_blend_get_shader_params(ctx_, twice, 1, nullptr, 0.0f, &params, nullptr), LC_ERROR_INVALID_ARGUMENT);
}

LC_INSTANTIATE_GL_TEST(BlendTest);
LC_INSTANTIATE_GL_TEST(HostBlend);

}  // namespace
}  // namespace lc_test
