// LC_MIPS_FILTERED: each level of the chain is level 0 blurred by a Gaussian
// lobe on the sphere, so that a LOD means an angle. The filter works in
// direction space over all six faces, so seams need no special case.
#include <cmath>

#include <algorithm>
#include <utility>

#include <glm/glm.hpp>

#include "image/cube_faces.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"

namespace lc::detail {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kLobeSigmas = 3.0f;  // the lobe is cut off at 3 sigma

// Face f's texel at (sc, tc) looks along n + sc * u + tc * v (cube_faces.h).
struct FaceBasis {
    glm::vec3 n, u, v;
};
FaceBasis face_basis(int f) {
    const CubeFace& face = kCubeFaces[f];
    return {glm::vec3(face.n[0], face.n[1], face.n[2]), glm::vec3(face.u[0], face.u[1], face.u[2]),
            glm::vec3(face.v[0], face.v[1], face.v[2])};
}
const FaceBasis kFaces[6] = {face_basis(0), face_basis(1), face_basis(2), face_basis(3), face_basis(4), face_basis(5)};

// Every texel of one level: xyz its unit direction, w its solid angle.
struct LevelTable {
    uint32_t size = 0;
    HostArray<glm::vec4> faces[6];
};

// The solid angle of the part of a face plane z = 1 between (0, 0) and (x, y).
double corner_solid_angle(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }

// False when `allocator` refuses the table.
bool make_level_table(const HostAllocator& allocator, uint32_t size, LevelTable* out) {
    LevelTable& table = *out;
    table.size = size;
    const double texel = 2.0 / size;
    for (int f = 0; f < 6; ++f) {
        if (!table.faces[f].allocate(allocator, size_t(size) * size)) return false;
        for (uint32_t y = 0; y < size; ++y) {
            const double t0 = y * texel - 1.0, t1 = t0 + texel;
            for (uint32_t x = 0; x < size; ++x) {
                const double s0 = x * texel - 1.0, s1 = s0 + texel;
                const glm::vec3 dir = glm::normalize(kFaces[f].n + float(0.5 * (s0 + s1)) * kFaces[f].u +
                                                     float(0.5 * (t0 + t1)) * kFaces[f].v);
                const double solid_angle = corner_solid_angle(s1, t1) - corner_solid_angle(s0, t1) -
                                           corner_solid_angle(s1, t0) + corner_solid_angle(s0, t0);
                table.faces[f][y * size + x] = glm::vec4(dir, float(solid_angle));
            }
        }
    }
    return true;
}

// exp(-angle^2 / (2 sigma^2)) out to 3 sigma, tabulated against the squared
// chord |a - b|^2 between two unit directions: that is cheaper per texel
// pair than acos and exp, and exact at the table points.
class Lobe {
public:
    explicit Lobe(const FilterStep& step) : radius_(step.radius) {
        const float sigma = step.sigma;
        sin_radius_ = std::sin(radius_);
        // No point of a face is more than acos(1/sqrt(3)) (its corners) from its normal.
        face_reach_cos_ = std::cos(std::min(radius_ + 0.9553166f, kPi));
        max_chord2_ = 2.0f - 2.0f * std::cos(radius_);
        scale_ = kTableSize / max_chord2_;
        for (int i = 0; i <= kTableSize; ++i) {
            const float chord = std::sqrt(std::min(float(i) / scale_, 4.0f));
            const float angle = 2.0f * std::asin(std::min(0.5f * chord, 1.0f));
            table_[i] = std::exp(-angle * angle / (2.0f * sigma * sigma));
        }
        table_[kTableSize + 1] = table_[kTableSize];
    }

    float radius() const { return radius_; }
    float sin_radius() const { return sin_radius_; }
    // The lobe can reach a face only if dot(centre, face normal) >= this.
    float face_reach_cos() const { return face_reach_cos_; }

    float weight(float chord2) const {
        if (chord2 > max_chord2_) return 0.0f;
        const float t = chord2 * scale_;
        const int i = int(t);
        return table_[i] + (t - float(i)) * (table_[i + 1] - table_[i]);
    }

private:
    static constexpr int kTableSize = 1024;
    float radius_, sin_radius_, face_reach_cos_, max_chord2_, scale_;
    float table_[kTableSize + 2];
};

// The range [*lo, *hi] within [-1, 1] of x/z over the directions within
// `radius` (< pi/2) of a, given a's components `ax`, `az` along one face axis
// and the face normal. The directions whose x/z is tan(phi) fill a plane
// through the other face axis, which the cone meets where
// |sin(phi - phi_a)| * rho <= sin(radius). False when the range misses the face.
bool cone_extent(float ax, float az, float sin_radius, float* lo, float* hi) {
    constexpr float kQuarter = 0.25f * kPi;  // x/z = +-1: the face edges
    const float rho = std::sqrt(ax * ax + az * az);
    if (sin_radius >= rho) {  // the cone holds the other axis: every x/z
        *lo = -1.0f;
        *hi = 1.0f;
        return true;
    }
    const float centre = std::atan2(ax, az), half = std::asin(sin_radius / rho);
    const float phi0 = centre - half, phi1 = centre + half;
    if (phi1 < -kQuarter || phi0 > kQuarter) return false;  // wrapped parts lie beyond +-pi/2
    *lo = phi0 <= -kQuarter ? -1.0f : std::tan(phi0);
    *hi = phi1 >= kQuarter ? 1.0f : std::tan(phi1);
    return true;
}

// Texels [x0, x1] x [y0, y1] of a face.
struct Rect {
    int x0, x1, y0, y1;
};

// The texels of face f of an N x N level whose centres can lie within the
// lobe around `dir`. False when the lobe misses the face.
bool lobe_rect(const glm::vec3& dir, const Lobe& lobe, int f, uint32_t size, Rect* rect) {
    const int n = int(size);
    if (lobe.radius() >= 0.5f * kPi) {  // cone_extent needs a cone within a hemisphere
        *rect = {0, n - 1, 0, n - 1};
        return true;
    }
    const FaceBasis& b = kFaces[f];
    const float an = glm::dot(dir, b.n);
    if (an < lobe.face_reach_cos()) return false;
    float s0, s1, t0, t1;
    if (!cone_extent(glm::dot(dir, b.u), an, lobe.sin_radius(), &s0, &s1)) return false;
    if (!cone_extent(glm::dot(dir, b.v), an, lobe.sin_radius(), &t0, &t1)) return false;
    // Texel i's centre is at 2 (i + 0.5) / N - 1. A little slack keeps
    // centres on the boundary, which the weight then judges exactly.
    constexpr float kSlack = 1e-4f;
    const auto first = [&](float c) { return std::max(int(std::ceil((c - kSlack + 1.0f) * 0.5f * n - 0.5f)), 0); };
    const auto last = [&](float c) { return std::min(int(std::floor((c + kSlack + 1.0f) * 0.5f * n - 0.5f)), n - 1); };
    *rect = {first(s0), last(s1), first(t0), last(t1)};
    return rect->x0 <= rect->x1 && rect->y0 <= rect->y1;
}

// The lobe-weighted mean of a source level around `dir`: sum w * value / sum
// w with w = lobe(angle) * solid angle. `fetch(face, index)` reads a source texel.
template <typename Fetch>
glm::vec4 gather(const glm::vec3& dir, const LevelTable& source, const Lobe& lobe, const Fetch& fetch) {
    glm::vec4 sum(0.0f);
    float weight_sum = 0.0f;
    for (int f = 0; f < 6; ++f) {
        Rect r;
        if (!lobe_rect(dir, lobe, f, source.size, &r)) continue;
        const glm::vec4* texels = source.faces[f].data();
        for (int y = r.y0; y <= r.y1; ++y) {
            for (int x = r.x0; x <= r.x1; ++x) {
                const uint32_t i = uint32_t(y) * source.size + uint32_t(x);
                const glm::vec3 d = dir - glm::vec3(texels[i]);
                const float w = lobe.weight(glm::dot(d, d)) * texels[i].w;  // 0 outside the lobe
                sum += w * fetch(f, i);
                weight_sum += w;
            }
        }
    }
    // The nearest source texels are well inside the lobe, so weight_sum > 0.
    return weight_sum > 0.0f ? sum / weight_sum : sum;
}

// Fills face f of `target` from `source`; false when `out` cannot be allocated.
template <typename Fetch>
bool filter_face(const LevelTable& source, const LevelTable& target, int f, const Lobe& lobe, const Fetch& fetch,
                 HostArray<glm::vec4>* out) {
    if (!out->allocate(target.faces[f].allocator(), target.faces[f].size())) return false;
    for (size_t i = 0; i < out->size(); ++i) (*out)[i] = gather(glm::vec3(target.faces[f][i]), source, lobe, fetch);
    return true;
}

// Level 0 as stored, read through a table from component bits to float.
template <typename Component>
struct StoredLevel {
    const Component* faces[6] = {};
    HostArray<float> decode;
    glm::vec4 operator()(int f, uint32_t i) const {
        const Component* c = faces[f] + 4 * size_t(i);
        return {decode[c[0]], decode[c[1]], decode[c[2]], decode[c[3]]};
    }
};

// False when the decode table cannot be allocated.
bool stored_rgba8(const CubemapImage& cubemap, StoredLevel<uint8_t>* level) {
    for (int f = 0; f < 6; ++f) level->faces[f] = cubemap.faces[f][0].data();
    if (!level->decode.allocate(*cubemap.allocator, 256)) return false;
    for (int i = 0; i < 256; ++i) level->decode[i] = float(i) / 255.0f;
    return true;
}

bool stored_rgba16f(const CubemapImage& cubemap, StoredLevel<uint16_t>* level) {
    for (int f = 0; f < 6; ++f) level->faces[f] = reinterpret_cast<const uint16_t*>(cubemap.faces[f][0].data());
    if (!level->decode.allocate(*cubemap.allocator, 65536)) return false;
    for (uint32_t i = 0; i < 65536; ++i) level->decode[i] = half_to_float(uint16_t(i));
    return true;
}

// The texels in `format`'s bytes; false when `bytes` cannot be allocated.
bool encode(const HostArray<glm::vec4>& texels, lc_pixel_format format, HostBuffer* encoded) {
    if (!encoded->allocate(texels.allocator(), texels.size() * pixel_format(format)->bytes_per_pixel)) return false;
    HostBuffer& bytes = *encoded;
    if (format == LC_FORMAT_RGBA16F) {
        uint16_t* out = reinterpret_cast<uint16_t*>(bytes.data());
        for (size_t i = 0; i < texels.size(); ++i)
            for (int c = 0; c < 4; ++c) out[4 * i + c] = half_bits(texels[i][c]);
    } else {
        for (size_t i = 0; i < texels.size(); ++i)
            for (int c = 0; c < 4; ++c)
                bytes[4 * i + c] = uint8_t(std::clamp(texels[i][c], 0.0f, 1.0f) * 255.0f + 0.5f);
    }
    return true;
}

}  // namespace

FilterStep filtered_mip_step(uint32_t size, uint32_t level) {
    const auto sigma = [&](uint32_t l) { return l ? LC_FILTERED_LOD_ANGLE * float(1u << l) / float(size) : 0.0f; };
    const float step = std::sqrt(sigma(level) * sigma(level) - sigma(level - 1) * sigma(level - 1));
    return {step, std::min(kLobeSigmas * step, kPi)};
}

bool generate_filtered_mips(CubemapImage* cubemap, lc_progress_fn progress, void* progress_user) {
    const uint32_t levels = full_mip_levels(cubemap->size);
    const uint32_t total = 6 * (levels - 1);  // units: faces x levels
    const HostAllocator& allocator = *cubemap->allocator;
    cubemap->mip_levels = 1;
    for (auto& face : cubemap->faces) face.resize(1);
    const auto refused = [&] {
        for (auto& face : cubemap->faces) face.resize(1);  // level 0 alone, as before the call
        return false;
    };
    if (progress) progress("filter", 0, total, progress_user);

    const bool half_float = cubemap->format == LC_FORMAT_RGBA16F;
    StoredLevel<uint8_t> level0_rgba8;
    StoredLevel<uint16_t> level0_rgba16f;
    if (!(half_float ? stored_rgba16f(*cubemap, &level0_rgba16f) : stored_rgba8(*cubemap, &level0_rgba8)))
        return refused();

    // Level L is filtered from level L - 1's float result (not its rounded
    // bytes, so RGBA8 rounds once per texel): blurring a sigma_{L-1} lobe by
    // one of sqrt(sigma_L^2 - sigma_{L-1}^2) gives sigma_L, as Gaussians
    // compose exactly in the plane. On the sphere that is an approximation
    // for small angles; the tests find it within 2/255 of filtering level 0
    // directly down to the 2x2 level. The step's lobe is one or two source
    // texels wide, so each level costs its texels times a small kernel.
    LevelTable source;
    if (!make_level_table(allocator, cubemap->size, &source)) return refused();
    HostArray<glm::vec4> previous[6], current[6];
    uint32_t done = 0;
    for (uint32_t level = 1; level < levels; ++level) {
        LevelTable target;
        if (!make_level_table(allocator, level_size(cubemap->size, level), &target)) return refused();
        const Lobe lobe(filtered_mip_step(cubemap->size, level));
        for (int f = 0; f < 6; ++f) {
            bool filtered;
            if (level > 1)
                filtered = filter_face(
                    source, target, f, lobe, [&](int g, uint32_t j) { return previous[g][j]; }, &current[f]);
            else if (half_float)
                filtered = filter_face(source, target, f, lobe, level0_rgba16f, &current[f]);
            else
                filtered = filter_face(source, target, f, lobe, level0_rgba8, &current[f]);
            HostBuffer bytes;
            if (!filtered || !encode(current[f], cubemap->format, &bytes)) return refused();
            cubemap->faces[f].push_back(std::move(bytes));
            if (progress) progress("filter", ++done, total, progress_user);
        }
        std::swap(previous, current);
        source = std::move(target);
    }
    cubemap->mip_levels = levels;
    return true;
}

}  // namespace lc::detail
