#include "harness.h"

#include <memory>

#include "support/shadow_room.h"

namespace lc_bench {

void Bench::measure(const std::string& name, std::vector<Config>& group) {
    for (const Row& r : measure_group(name, group, opt.rounds(), 2, opt.repeats())) rows.push_back(r);
}

void clear_rows(Bench& bench) {
    const std::vector<uint32_t> sizes =
        bench.opt.quick ? std::vector<uint32_t>{512, 1024} : std::vector<uint32_t>{256, 512, 1024, 2048};
    std::vector<std::unique_ptr<Target>> targets;
    std::vector<Config> group;
    for (uint32_t s : sizes) {
        targets.push_back(std::make_unique<Target>(s));
        const Target* t = targets.back().get();
        Config c;
        c.effect = "clear";
        c.technique = "clear";
        c.setting = "output=" + std::to_string(s) + " colour+depth";
        c.label = "clear " + std::to_string(s);
        c.baseline = 0;
        c.plot = OnPlot::kNone;
        c.frame = [t]() { t->clear(); };  // not begin(): the clear itself is what is timed
        group.push_back(c);
    }
    bench.measure("colour+depth clear", group);
}

// ---------------------------------------------------------------------------
// Scene helpers

lc_draw_desc camera_draw(const lc_test::Camera& camera) {
    lc_draw_desc d{};
    copy_matrix(camera.view_projection(), d.view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, d.camera_position);
    return d;
}

Truth make_truth(const lc_ref::Image& image, uint32_t size) {
    return Truth{RgbaImage{size, size, image.rgba8()}, lc_test::erode(image.mask, size, size)};
}

Truth light_truth(const lc_ref::LightImage& t) {
    return Truth{lc_test::diffuse_image(t), lc_test::erode(t.mask, t.width, t.height)};
}

lc_cubemap cubemap_from_faces(lc_context* ctx, const std::vector<std::vector<uint8_t>>& faces, int size,
                              lc_mip_mode mips) {
    lc_cubemap_desc d{};
    for (int f = 0; f < 6; ++f) d.faces[f] = {uint32_t(size), uint32_t(size), faces[size_t(f)].data()};
    d.mips = mips;
    lc_cubemap cubemap{0};
    check(lc_cubemap_create(ctx, &d, &cubemap), "lc_cubemap_create");
    return cubemap;
}

Config Bench::draw_config(const std::string& effect, const lc_draw_desc& d, const Target* target,
                          const Truth* truth) const {
    Config c;
    c.effect = effect;
    c.target = target;
    c.truth = truth;
    c.variants.push_back(lc::detail::variant_for(ctx, d));
    lc_context* context = ctx;
    c.frame = [context, d, target]() {
        target->begin();
        check(lc_draw(context, &d), "lc_draw");
    };
    return c;
}

}  // namespace lc_bench
