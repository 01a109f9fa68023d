#include "support/shadow_room.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

namespace lc_test {
namespace {

bool in_window(const ShadowRoom& room, float z, float y) {
    for (const glm::vec4& w : room.windows)
        if (z > w.x && z < w.y && y > w.z && y < w.w) return true;
    return false;
}

// The +x wall as a grid cut at every window edge, without the window cells.
void add_wall_with_windows(const ShadowRoom& room, std::vector<lc_ref::Mesh>* meshes) {
    std::vector<float> zs{room.box_min.z, room.box_max.z}, ys{room.box_min.y, room.box_max.y};
    for (const glm::vec4& w : room.windows) {
        zs.insert(zs.end(), {w.x, w.y});
        ys.insert(ys.end(), {w.z, w.w});
    }
    std::sort(zs.begin(), zs.end());
    std::sort(ys.begin(), ys.end());
    for (size_t i = 0; i + 1 < zs.size(); ++i)
        for (size_t j = 0; j + 1 < ys.size(); ++j) {
            const float z0 = zs[i], z1 = zs[i + 1], y0 = ys[j], y1 = ys[j + 1];
            if (z1 <= z0 || y1 <= y0 || in_window(room, 0.5f * (z0 + z1), 0.5f * (y0 + y1))) continue;
            meshes->push_back(quad({room.box_max.x, y0, z0}, {0, 0, z1 - z0}, {0, y1 - y0, 0}));  // facing -x
        }
}

}  // namespace

std::vector<lc_ref::Mesh> shadow_room_meshes(const ShadowRoom& room) {
    const glm::vec3 lo = room.box_min, hi = room.box_max, e = hi - lo;
    std::vector<lc_ref::Mesh> meshes = {
        quad({lo.x, lo.y, lo.z}, {0, e.y, 0}, {0, 0, e.z}),  // x = min, facing +x
        quad({lo.x, hi.y, lo.z}, {e.x, 0, 0}, {0, 0, e.z}),  // ceiling, facing -y
        quad({lo.x, lo.y, lo.z}, {0, 0, e.z}, {e.x, 0, 0}),  // floor, facing +y
        quad({lo.x, lo.y, hi.z}, {0, e.y, 0}, {e.x, 0, 0}),  // z = max, facing -z
        quad({lo.x, lo.y, lo.z}, {e.x, 0, 0}, {0, e.y, 0}),  // z = min, facing +z
    };
    add_wall_with_windows(room, &meshes);
    return meshes;
}

lc_result bake_room_probe(lc_context* ctx, const ShadowRoom& room, const std::vector<lc_mesh>& meshes, uint32_t size,
                          lc_mip_mode mips, const lc_bake_item& look, uint32_t flags, lc_probe* out) {
    std::vector<lc_bake_item> items;
    for (lc_mesh mesh : meshes) {
        lc_bake_item item = look;
        item.mesh = mesh;
        items.push_back(item);
    }
    lc_bake_desc bake{};
    std::copy_n(glm::value_ptr(room.capture), 3, bake.position);
    bake.size = size;
    bake.mips = mips;
    bake.items = items.data();
    bake.item_count = uint32_t(items.size());
    bake.flags = flags;
    lc_cubemap cubemap{0};
    if (lc_result r = lc_cubemap_bake(ctx, &bake, &cubemap)) return r;
    lc_probe_desc p{};
    p.cubemap = cubemap;
    p.proxy = LC_PROXY_BOX;
    std::copy_n(glm::value_ptr(room.capture), 3, p.position);
    std::copy_n(glm::value_ptr(room.box_min), 3, p.box_min);
    std::copy_n(glm::value_ptr(room.box_max), 3, p.box_max);
    return lc_probe_create(ctx, &p, out);
}

lc_result bake_shadow_room_probe(lc_context* ctx, const ShadowRoom& room, const std::vector<lc_mesh>& meshes,
                                 uint32_t size, lc_mip_mode mips, lc_probe* out) {
    lc_bake_item grey{};
    grey.material.base_color[0] = grey.material.base_color[1] = grey.material.base_color[2] = 0.8f;
    return bake_room_probe(ctx, room, meshes, size, mips, grey, 0, out);
}

std::vector<float> drawn_visibility(const RgbaImage& drawn, const lc_ref::LightImage& truth) {
    const std::vector<uint8_t> mask = erode(truth.mask, truth.width, truth.height);
    std::vector<float> visibility(mask.size(), -1.0f);
    for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i] && truth.n_dot_l[i] > 0.1f) visibility[i] = float(drawn.pixels[i * 4]) / 255.0f / truth.n_dot_l[i];
    return visibility;
}

std::vector<size_t> judged_pixels(const std::vector<float>& visibility, const lc_ref::LightImage& truth) {
    const uint32_t w = truth.width, h = truth.height;
    auto lit = [&](size_t i) { return truth.visibility[i] > 0.5f; };
    std::vector<size_t> judged;
    for (uint32_t y = 1; y + 1 < h; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (visibility[i] < 0.0f) continue;
            if (lit(i - 1) != lit(i) || lit(i + 1) != lit(i) || lit(i - w) != lit(i) || lit(i + w) != lit(i)) continue;
            judged.push_back(i);
        }
    return judged;
}

Agreement classify(const RgbaImage& drawn, const lc_ref::LightImage& truth) {
    const std::vector<float> visibility = drawn_visibility(drawn, truth);
    Agreement a;
    size_t agree = 0, truth_lit = 0;
    for (size_t i : judged_pixels(visibility, truth)) {
        const bool lit = truth.visibility[i] > 0.5f;
        ++a.judged;
        truth_lit += lit;
        agree += (visibility[i] > 0.5f) == lit;
    }
    if (a.judged) {
        a.fraction = double(agree) / double(a.judged);
        a.truth_lit = double(truth_lit) / double(a.judged);
    }
    return a;
}

RgbaImage diffuse_image(const lc_ref::LightImage& truth) {
    return RgbaImage{truth.width, truth.height, truth.diffuse_rgba8()};
}

}  // namespace lc_test
