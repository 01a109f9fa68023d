// A probe kept up to date at runtime: a sphere moves through the box room and
// the probe is re-baked a face a frame (lc_cubemap_update_begin/step). Until
// the sixth step every draw shows the sphere where it was; after it, the
// floor's reflection is as close to the Embree truth of that moment as a
// static bake's is; a probe left stale is not.
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "support/module_room.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

class RealtimeProbe : public RoomTest {
protected:
    // 256^2 faces: at 128^2 a texel of the sphere's edge spans two or three
    // pixels of this narrow view and its steps show (measured: static mean
    // 4.28 there, 2.82 at 256^2); a bake is still quick on llvmpipe.
    static constexpr uint32_t kFaces = 256;
    static constexpr float kRadius = 0.18f;
    // Where the sphere starts (A) and where it moves (B): both hang just
    // under the ceiling, near the box, where the local correction, exact on
    // the walls only, is close for the sphere too. B sits on the line from
    // the floor point the camera looks at through the capture point, so the
    // probe sees it from about the direction the floor's reflection does.
    const glm::vec3 kAtA{0.6f, 2.3f, -1.25f}, kAtB{0.2f, 2.3f, -1.3f};
    const glm::vec3 kColor{0.15f, 0.1f, 0.4f};  // a deep violet, like none of the walls
    // Down at that floor point, narrow, so both spheres fill a good part of the view.
    const Camera kCamera{{1.54f, 1.0f, 0.57f}, {1.14f, 0.02f, 0.015f}, 20.0f};

    // Thresholds for the floor against the truth, from the static bake's
    // figures with a margin of about 1.4 (measured: mean 2.82, 1.63% of the
    // pixels over kPixelThreshold, on both backends). They are looser than
    // RoomTest's because the sphere is not on the box: the probe sees it
    // from the capture point, 1.2 m under it, the floor from 2.3 m, so its
    // image comes out a little large and a ring at its edge is wrong
    // (measured: away from the sphere the same draw has mean 0.80, p99 10).
    // That ring is over 1% of the pixels, so p99 falls on it and is not a
    // threshold here; the fraction over kPixelThreshold is.
    static constexpr double kMaxMovingMean = 4.0, kMaxMovingFraction = 0.025;
    // The stale probe (the sphere still at A) must be this much worse on
    // both (measured: mean 16.36, 12.56% over).
    static constexpr double kStaleRatio = 3.0;

    void SetUp() override {
        RoomTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        register_room(ctx_, room_, &room_items_);
        ASSERT_EQ(create_module_mesh(ctx_, sphere(glm::vec3(0.0f), kRadius), &sphere_mesh_), LC_OK) << log_.errors();
        lc_bake_item item{};
        item.mesh = sphere_mesh_;
        std::copy_n(glm::value_ptr(kColor), 3, item.material.base_color);
        room_items_.items.push_back(item);
    }

    // The bake of the room with the sphere moved to `centre` (its model
    // matrix): on the GPU, box mips. It points at the fixture's items, so it
    // holds until the sphere is moved again.
    lc_bake_desc bake_with_sphere_at(glm::vec3 centre) {
        const glm::mat4 model = glm::translate(glm::mat4(1.0f), centre);
        std::copy_n(glm::value_ptr(model), 16, room_items_.items.back().model);
        lc_bake_desc d{};
        std::copy_n(glm::value_ptr(room_.capture), 3, d.position);
        d.size = kFaces;
        d.mips = LC_MIPS_GENERATE;
        d.flags = LC_BAKE_ON_GPU;
        d.items = room_items_.items.data();
        d.item_count = uint32_t(room_items_.items.size());
        d.label = "room with a sphere";
        return d;
    }

    // The floor's mirror image drawn from the box probe of `cubemap`.
    RgbaImage floor_from(lc_cubemap cubemap) {
        use_cubemap(cubemap);
        lc_material mirror{};
        mirror.reflectivity = 1.0f;
        return draw(floor_mirror(room_), mirror, true, kCamera);
    }

    // Every level of `cubemap`'s texture, read back.
    std::vector<uint8_t> texels_of(lc_cubemap cubemap) {
        uint32_t texture = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, cubemap, &texture), LC_OK);
        return read_texture(ctx_->gl, texture, kFaces, ctx_->cubemaps.get(cubemap.id)->mip_levels);
    }

    // The truth of the floor's reflection with the sphere at `centre`.
    Expected truth_with_sphere_at(glm::vec3 centre) {
        lc_ref::Mesh ball = sphere(centre, kRadius);
        ball.color = kColor;
        lc_ref::Scene room_and_sphere;
        add_room_walls(room_, &room_and_sphere, {ball});
        return trace(room_and_sphere, floor_mirror(room_),
                     lc_ref::SecondaryRay{lc_ref::SecondaryRay::Kind::kReflection}, kCamera);
    }

    ModuleRoom room_items_;
    lc_mesh sphere_mesh_{0};
};

TEST_P(RealtimeProbe, AfterAFullCycleTheMovedSphereReflectsAsInAStaticBake) {
    // The probe baked with the sphere at A, and what the floor shows of it:
    // the image of the probe left stale once the sphere has moved.
    const lc_bake_desc at_a = bake_with_sphere_at(kAtA);
    lc_cubemap probe;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &at_a, &probe), LC_OK) << log_.errors();
    const RgbaImage stale = floor_from(probe);

    // The sphere moves to B; the probe is re-baked a face a frame. Until
    // the last face the floor shows the probe as it was, pixel for pixel.
    const lc_bake_desc at_b = bake_with_sphere_at(kAtB);
    ASSERT_EQ(lc_cubemap_update_begin(ctx_, probe, &at_b), LC_OK) << log_.errors();
    const lc_update_budget one_face{1, 0};
    int complete = 0, frames = 0;
    while (!complete && frames < 10) {
        ASSERT_EQ(lc_cubemap_update_step(ctx_, probe, &one_face, &complete), LC_OK) << log_.errors();
        ++frames;
        if (!complete)
            EXPECT_EQ(differing_pixels(floor_from(probe), stale), 0u) << "frame " << frames << " shows the update";
    }
    EXPECT_EQ(frames, 6) << "one face a frame";
    const RgbaImage updated = floor_from(probe);

    // The static bake of the same moment, in one call: the update makes the
    // same texture (measured: every byte of every level alike).
    lc_cubemap fresh;
    ASSERT_EQ(lc_cubemap_bake(ctx_, &at_b, &fresh), LC_OK) << log_.errors();
    const RgbaImage baked = floor_from(fresh);
    const std::vector<uint8_t> updated_texels = texels_of(probe), baked_texels = texels_of(fresh);
    ASSERT_EQ(updated_texels.size(), baked_texels.size());
    size_t differing_bytes = 0;
    for (size_t i = 0; i < baked_texels.size(); ++i) differing_bytes += updated_texels[i] != baked_texels[i];
    std::printf("[ measured ] updated vs static bake: %zu of %zu texel bytes differ, %zu pixels of the floor\n",
                differing_bytes, baked_texels.size(), differing_pixels(updated, baked));
    EXPECT_EQ(differing_bytes, 0u);

    // All three against the truth of the moment: the room with the sphere at B.
    const Expected truth = truth_with_sphere_at(kAtB);
    const ImageError e_updated = compare_rgb(updated, truth.image, truth.mask, kPixelThreshold);
    const ImageError e_baked = compare_rgb(baked, truth.image, truth.mask, kPixelThreshold);
    const ImageError e_stale = compare_rgb(stale, truth.image, truth.mask, kPixelThreshold);
    std::printf(
        "[ measured ] moving sphere, updated probe %s\n[ measured ] moving sphere, static bake   %s\n"
        "[ measured ] moving sphere, stale probe   %s\n",
        describe(e_updated).c_str(), describe(e_baked).c_str(), describe(e_stale).c_str());
    if (std::getenv("LC_TEST_WRITE_IMAGES")) {  // to look at passing comparisons too
        write_failure_images(current_test_file_name() + ".updated", updated, truth.image);
        write_failure_images(current_test_file_name() + ".static", baked, truth.image);
        write_failure_images(current_test_file_name() + ".stale", stale, truth.image);
    }
    ASSERT_GT(e_updated.pixels, size_t(size_) * size_ / 2) << "the floor should fill the view";
    auto meets = [](const ImageError& e) { return e.mean <= kMaxMovingMean && e.fraction_over <= kMaxMovingFraction; };
    EXPECT_TRUE(meets(e_baked)) << "static bake vs ground truth: " << describe(e_baked) << "; images in "
                                << write_failure_images(current_test_file_name() + ".static", baked, truth.image);
    EXPECT_TRUE(meets(e_updated)) << "updated probe vs ground truth: " << describe(e_updated) << "; images in "
                                  << write_failure_images(current_test_file_name() + ".updated", updated, truth.image);
    // Control: the probe left stale for the cycle fails both by far.
    EXPECT_GE(e_stale.mean, kStaleRatio * kMaxMovingMean) << "stale probe " << describe(e_stale);
    EXPECT_GE(e_stale.fraction_over, kStaleRatio * kMaxMovingFraction) << "stale probe " << describe(e_stale);
}

// LC_BAKE_DEFERRED: the bake draws nothing and the cubemap is pending until
// its first update completes. Meanwhile what reads it leaves it out, never
// black: the floor draws as with no environment at all, a light casts no
// cubemap shadows from it (weight 0) and a host's blend leaves its probe
// out; once complete, the floor is what a one-call bake gives.
TEST_P(RealtimeProbe, ADeferredBakeIsLeftOutUntilItsFirstUpdateCompletes) {
    lc_bake_desc d = bake_with_sphere_at(kAtB);
    d.flags = LC_BAKE_ON_GPU | LC_BAKE_DEFERRED;
    int faces_drawn = 0;
    d.draw_user = &faces_drawn;
    d.draw_face = [](lc_cube_face, const float*, const float*, void* user) { ++*static_cast<int*>(user); };
    lc_cubemap pending{0};
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &pending), LC_OK) << log_.errors();
    EXPECT_EQ(faces_drawn, 0) << "the bake itself draws nothing";
    uint32_t texture = 1;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, pending, &texture), LC_OK);
    EXPECT_EQ(texture, 0u);

    // A coloured floor, half reflective: a black environment would darken it.
    lc_material half{};
    half.base_color[0] = 0.6f, half.base_color[1] = 0.5f, half.base_color[2] = 0.4f;
    half.reflectivity = 0.5f;
    const lc_ref::Mesh floor = floor_mirror(room_);
    const RgbaImage no_environment = draw_with(floor, half, lc_probe{0}, kCamera);
    use_cubemap(pending);
    auto floor_now = [&] { return draw(floor, half, true, kCamera); };

    // A light whose shadow probe reads it, and a host's blend of it.
    lc_light_desc light_desc{};
    light_desc.position[1] = 5.0f;
    light_desc.shadow_probe = box_probe_;
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors();
    lc_probe_desc with_influence = room_probe_desc(room_, pending, true);
    with_influence.influence.shape = LC_INFLUENCE_BOX;
    std::copy_n(glm::value_ptr(room_.box_min), 3, with_influence.influence.box_min);
    std::copy_n(glm::value_ptr(room_.box_max), 3, with_influence.influence.box_max);
    lc_probe blended{0};
    ASSERT_EQ(lc_probe_create(ctx_, &with_influence, &blended), LC_OK) << log_.errors();
    auto shadow_weight = [&] {
        lc_light_shader_params params{};
        EXPECT_EQ(lc_light_get_shader_params(ctx_, light, nullptr, &params), LC_OK) << log_.errors();
        return params.weight;
    };
    auto blend_slot = [&] {
        lc_blend_shader_params params{};
        lc_probe slots[LC_MAX_BLENDED_PROBES] = {};
        EXPECT_EQ(lc_blend_get_shader_params(ctx_, &blended, 1, nullptr, 0.0f, &params, slots), LC_OK) << log_.errors();
        return slots[0].id;
    };

    // lc_draw's own blend and lit draws: the pending probe leaves its weight
    // to the fallback (an infinite probe of the fixture's traced cubemap),
    // and the light casts no cubemap shadows yet.
    lc_probe fallback{0};
    ASSERT_EQ(create_room_probe(ctx_, room_, cubemap_, false, &fallback), LC_OK) << log_.errors();
    lc_mesh floor_mesh{0};
    ASSERT_EQ(create_module_mesh(ctx_, floor, &floor_mesh), LC_OK) << log_.errors();
    auto floor_drawn = [&](lc_material material, lc_light by, uint32_t shadows) {
        lc_draw_desc draw{};
        draw.mesh = floor_mesh;
        draw.material = material;
        if (material.blending == LC_BLENDING_INFLUENCES) draw.blend_probes[0] = blended;
        draw.light = by;
        draw.shadows = shadows;
        aim(kCamera, &draw);
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        return RgbaImage{size_, size_, read_rgba8()};
    };
    lc_material blending = half;
    blending.blending = LC_BLENDING_INFLUENCES;
    blending.environment = fallback;
    lc_material fallback_alone = half;
    fallback_alone.environment = fallback;
    lc_material lit_floor{};
    lit_floor.base_color[0] = lit_floor.base_color[1] = lit_floor.base_color[2] = 1.0f;
    auto expect_pending_draws = [&](bool pending) {
        const size_t blend_differs =
            differing_pixels(floor_drawn(blending, lc_light{0}, 0), floor_drawn(fallback_alone, lc_light{0}, 0));
        const size_t shadows_differ =
            differing_pixels(floor_drawn(lit_floor, light, 0), floor_drawn(lit_floor, light, LC_SHADOWS_NO_CUBEMAP));
        if (pending) {
            EXPECT_EQ(blend_differs, 0u) << "a pending probe's weight goes to the fallback";
            EXPECT_EQ(shadows_differ, 0u) << "no cubemap shadows from a pending probe";
        } else {  // the controls: once baked, both show
            EXPECT_GT(blend_differs, size_t(size_) * size_ / 2);
            EXPECT_GT(shadows_differ, size_t(size_) * size_ / 2) << "the light above the ceiling is shut out";
        }
    };
    expect_pending_draws(true);
    // lc_prepare builds the variant the probe's draws will need once it is
    // baked, not the one drawn while it is pending.
    lc_draw_desc reflecting{};
    reflecting.mesh = floor_mesh;
    reflecting.material = half;
    reflecting.material.environment = box_probe_;
    aim(kCamera, &reflecting);
    ASSERT_EQ(lc_prepare(ctx_, &reflecting, 1), LC_OK) << log_.errors();
    auto programs_linked = [&] {
        lc_context_stats stats{};
        EXPECT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
        return stats.programs_linked;
    };
    const uint32_t prepared = programs_linked();

    // Pending, through the steps: two faces a frame.
    const lc_update_budget two_faces{2, 0};
    int complete = 0, frames = 0;
    for (; !complete && frames < 10; ++frames) {
        EXPECT_EQ(differing_pixels(floor_now(), no_environment), 0u) << "frame " << frames;
        EXPECT_EQ(shadow_weight(), 0.0f) << "frame " << frames;
        EXPECT_EQ(blend_slot(), 0u) << "frame " << frames;
        ASSERT_EQ(lc_cubemap_update_step(ctx_, pending, &two_faces, &complete), LC_OK) << log_.errors();
    }
    EXPECT_EQ(frames, 3);
    EXPECT_EQ(faces_drawn, 6);

    // Complete: the one-call bake's image, and the control: it is not the floor without its environment.
    const uint32_t before_draw = programs_linked();
    const RgbaImage done = floor_now();
    EXPECT_EQ(programs_linked(), before_draw) << "lc_prepare built its variant while the probe was pending";
    EXPECT_GT(prepared, 0u);
    EXPECT_EQ(shadow_weight(), 1.0f);
    EXPECT_EQ(blend_slot(), blended.id);
    expect_pending_draws(false);
    d.flags = LC_BAKE_ON_GPU;
    lc_cubemap fresh{0};
    ASSERT_EQ(lc_cubemap_bake(ctx_, &d, &fresh), LC_OK) << log_.errors();
    use_cubemap(fresh);
    EXPECT_EQ(differing_pixels(done, floor_now()), 0u);
    const size_t changed = differing_pixels(done, no_environment);
    std::printf("[ measured ] deferred bake: %zu of %u pixels change when it completes\n", changed, size_ * size_);
    EXPECT_GT(changed, size_t(size_) * size_ / 2);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

// LC_BAKE_DEFERRED is for a GPU bake that is updated: refused otherwise,
// with one line each.
TEST_P(RealtimeProbe, DeferredBakeMisuseIsRefused) {
    lc_bake_desc d = bake_with_sphere_at(kAtA);
    lc_cubemap out{3};
    for (uint32_t flags :
         {uint32_t(LC_BAKE_DEFERRED), uint32_t(LC_BAKE_ON_GPU | LC_BAKE_DEFERRED | LC_BAKE_KEEP_CPU_COPY)}) {
        d.flags = flags;
        expect_rejected(lc_cubemap_bake(ctx_, &d, &out), LC_ERROR_INVALID_ARGUMENT, "LC_BAKE_DEFERRED");
        EXPECT_EQ(out.id, 0u);
    }
}

LC_INSTANTIATE_GL_TEST(RealtimeProbe);

}  // namespace
}  // namespace lc_test
