// LC_MIPS_GENERATE: the chain by 2x2 box filtering, face by face.
#include <algorithm>

#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"

namespace lc::detail {

namespace {

// One 2x2 box step of one face: `src` is `size` wide, the result
// level_size(size, 1); odd sizes reuse their last row and column.
template <typename Texel, typename Average>
bool halve(const HostBuffer& src, uint32_t size, Average average, HostBuffer* dst) {
    const uint32_t half = level_size(size, 1);
    if (!dst->allocate(src.allocator(), size_t(half) * half * sizeof(Texel))) return false;
    const Texel* in = reinterpret_cast<const Texel*>(src.data());
    Texel* out = reinterpret_cast<Texel*>(dst->data());
    for (uint32_t y = 0; y < half; ++y) {
        for (uint32_t x = 0; x < half; ++x) {
            const uint32_t x0 = std::min(2 * x, size - 1), x1 = std::min(2 * x + 1, size - 1);
            const uint32_t y0 = std::min(2 * y, size - 1), y1 = std::min(2 * y + 1, size - 1);
            out[y * half + x] = average(in[y0 * size + x0], in[y0 * size + x1], in[y1 * size + x0], in[y1 * size + x1]);
        }
    }
    return true;
}

struct Rgba8 {
    uint8_t c[4];
};
struct Rgba16f {
    uint16_t c[4];
};

Rgba8 average_rgba8(Rgba8 a, Rgba8 b, Rgba8 c, Rgba8 d) {
    Rgba8 r;
    for (int i = 0; i < 4; ++i) r.c[i] = uint8_t((a.c[i] + b.c[i] + c.c[i] + d.c[i] + 2) / 4);
    return r;
}

Rgba16f average_rgba16f(Rgba16f a, Rgba16f b, Rgba16f c, Rgba16f d) {
    Rgba16f r;
    for (int i = 0; i < 4; ++i)
        r.c[i] = half_bits(
            0.25f * (half_to_float(a.c[i]) + half_to_float(b.c[i]) + half_to_float(c.c[i]) + half_to_float(d.c[i])));
    return r;
}

}  // namespace

bool generate_box_mips(CubemapImage* image) {
    const uint32_t levels = full_mip_levels(image->size);
    for (auto& face : image->faces) {
        face.resize(1);
        for (uint32_t level = 1; level < levels; ++level) {
            const uint32_t size = level_size(image->size, level - 1);
            HostBuffer next;
            const bool made = image->format == LC_FORMAT_RGBA16F
                                  ? halve<Rgba16f>(face.back(), size, average_rgba16f, &next)
                                  : halve<Rgba8>(face.back(), size, average_rgba8, &next);
            if (!made) {
                for (auto& f : image->faces) f.resize(1);  // level 0 alone, as before the call
                image->mip_levels = 1;
                return false;
            }
            face.push_back(std::move(next));
        }
    }
    image->mip_levels = levels;
    return true;
}

}  // namespace lc::detail
