// LC_MIPS_FILTERED's chain (generate_filtered_mips) on CPU cubemaps: the
// lobe width per level, seams, normalization, formats and progress. No GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "image/mips.h"
#include "image/pixel_format.h"
#include "math/half.h"

namespace lc::detail {
namespace {

constexpr int kPosX = 0, kPosZ = 4;

// Directions by the OpenGL ES cubemap conventions, written out independently
// of the module's tables.
glm::dvec3 face_direction(int face, double sc, double tc) {
    switch (face) {
        case 0: return {1, -tc, -sc};
        case 1: return {-1, -tc, sc};
        case 2: return {sc, 1, tc};
        case 3: return {sc, -1, -tc};
        case 4: return {sc, -tc, 1};
        default: return {-sc, -tc, -1};
    }
}

glm::dvec3 texel_direction(int face, uint32_t x, uint32_t y, uint32_t n) {
    return glm::normalize(face_direction(face, 2.0 * (x + 0.5) / n - 1.0, 2.0 * (y + 0.5) / n - 1.0));
}

// The solid angle of a texel by midpoint integration of ds dt / (1 + s^2 + t^2)^(3/2).
double texel_solid_angle(uint32_t x, uint32_t y, uint32_t n) {
    constexpr int kSteps = 8;
    const double texel = 2.0 / n, step = texel / kSteps;
    double sum = 0;
    for (int j = 0; j < kSteps; ++j) {
        for (int i = 0; i < kSteps; ++i) {
            const double s = x * texel - 1.0 + (i + 0.5) * step, t = y * texel - 1.0 + (j + 0.5) * step;
            sum += step * step / std::pow(1.0 + s * s + t * t, 1.5);
        }
    }
    return sum;
}

using TexelValue = std::function<glm::vec4(int face, uint32_t x, uint32_t y)>;

CubemapImage make_cubemap(uint32_t size, lc_pixel_format format, const TexelValue& value) {
    CubemapImage c;
    c.size = size;
    c.format = format;
    for (int f = 0; f < 6; ++f) {
        std::vector<uint8_t> bytes(level_bytes(*pixel_format(format), size, 0));
        for (uint32_t y = 0; y < size; ++y) {
            for (uint32_t x = 0; x < size; ++x) {
                const glm::vec4 v = value(f, x, y);
                const size_t i = 4 * (size_t(y) * size + x);
                for (int ch = 0; ch < 4; ++ch) {
                    if (format == LC_FORMAT_RGBA16F) {
                        const uint16_t h = half_bits(v[ch]);
                        std::memcpy(&bytes[2 * (i + ch)], &h, 2);
                    } else {
                        bytes[i + ch] = uint8_t(std::lround(std::clamp(v[ch], 0.0f, 1.0f) * 255.0f));
                    }
                }
            }
        }
        HostBuffer stored;
        EXPECT_TRUE(stored.assign(default_host_allocator(), bytes.data(), bytes.size()));
        c.faces[f].push_back(std::move(stored));
    }
    return c;
}

glm::dvec4 texel(const CubemapImage& c, int face, uint32_t level, uint32_t x, uint32_t y) {
    const size_t i = 4 * (size_t(y) * level_size(c.size, level) + x);
    const HostBuffer& bytes = c.faces[face][level];
    glm::dvec4 v;
    for (int ch = 0; ch < 4; ++ch) {
        if (c.format == LC_FORMAT_RGBA16F) {
            uint16_t h;
            std::memcpy(&h, &bytes[2 * (i + ch)], 2);
            v[ch] = half_to_float(h);
        } else {
            v[ch] = bytes[i + ch] / 255.0;
        }
    }
    return v;
}

// Calls fn(face, x, y, value, direction, solid angle) for every texel of a level.
template <typename Fn>
void for_each_texel(const CubemapImage& c, uint32_t level, Fn fn) {
    const uint32_t n = level_size(c.size, level);
    for (int f = 0; f < 6; ++f)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x)
                fn(f, x, y, texel(c, f, level, x, y), texel_direction(f, x, y, n), texel_solid_angle(x, y, n));
}

// Red x solid angle, summed over one face (or all of them: face = -1).
double energy(const CubemapImage& c, uint32_t level, int face = -1) {
    double sum = 0;
    for_each_texel(c, level, [&](int f, uint32_t, uint32_t, glm::dvec4 v, glm::dvec3, double omega) {
        if (face < 0 || f == face) sum += v.r * omega;
    });
    return sum;
}

// The angular standard deviation of red around `centre`, per axis:
// sqrt(E[angle^2] / 2) weighted by value and solid angle (a 2D Gaussian of
// sigma s has E[angle^2] = 2 s^2).
double angular_sigma(const CubemapImage& c, uint32_t level, glm::dvec3 centre) {
    double moment = 0, mass = 0;
    for_each_texel(c, level, [&](int, uint32_t, uint32_t, glm::dvec4 v, glm::dvec3 dir, double omega) {
        const double angle = std::acos(std::clamp(glm::dot(dir, centre), -1.0, 1.0));
        moment += v.r * omega * angle * angle;
        mass += v.r * omega;
    });
    return std::sqrt(moment / (2.0 * mass));
}

double expected_sigma(uint32_t size, uint32_t level) { return LC_FILTERED_LOD_ANGLE * double(1u << level) / size; }

// A cubemap that is 0 except for `value` in every channel at the listed texels.
struct Spot {
    int face;
    uint32_t x, y;
};
CubemapImage spots(uint32_t size, lc_pixel_format format, std::vector<Spot> list, float value = 1000.0f) {
    return make_cubemap(size, format, [=](int f, uint32_t x, uint32_t y) {
        for (const Spot& s : list)
            if (s.face == f && s.x == x && s.y == y) return glm::vec4(value);
        return glm::vec4(0.0f);
    });
}

// The spec itself, by brute force: level 0 blurred by the sigma_L lobe (cut
// at 3 sigma) at each level-L texel, red only.
std::vector<double> direct_filter(const CubemapImage& c, uint32_t level) {
    struct Source {
        glm::dvec3 dir;
        double weight;  // value x solid angle
        double omega;
    };
    std::vector<Source> sources;
    for_each_texel(c, 0, [&](int, uint32_t, uint32_t, glm::dvec4 v, glm::dvec3 dir, double omega) {
        sources.push_back({dir, v.r * omega, omega});
    });
    const double sigma = expected_sigma(c.size, level), cos_cut = std::cos(std::min(3.0 * sigma, std::acos(-1.0)));
    std::vector<double> out;
    const uint32_t n = level_size(c.size, level);
    for (int f = 0; f < 6; ++f)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const glm::dvec3 d = texel_direction(f, x, y, n);
                double sum = 0, norm = 0;
                for (const Source& s : sources) {
                    const double cosine = glm::dot(d, s.dir);
                    if (cosine < cos_cut) continue;
                    const double angle = std::acos(std::min(cosine, 1.0));
                    const double k = std::exp(-angle * angle / (2 * sigma * sigma));
                    sum += k * s.weight;
                    norm += k * s.omega;
                }
                out.push_back(sum / norm);
            }
    return out;
}

// The chain composes small lobes; the spec defines each level as one wide
// lobe over level 0. On a smooth field, a sharp-edged one and 8-bit noise
// the two agree to 2/255 except at the 1x1 level (sigma 1 rad, where the
// composition on the sphere is loosest).
TEST(FilteredMips, ChainMatchesTheDirectFilter) {
    const char* const kInputs[3] = {"smooth", "edges", "noise"};
    for (int input = 0; input < 3; ++input) {
        uint32_t state = 7;
        CubemapImage c = make_cubemap(32, LC_FORMAT_RGBA16F, [&](int f, uint32_t x, uint32_t y) {
            const glm::dvec3 d = texel_direction(f, x, y, 32);
            state = state * 1664525u + 1013904223u;
            if (input == 0) return glm::vec4(float(0.5 + 0.4 * std::sin(4 * d.x) * std::cos(3 * d.y + d.z)));
            if (input == 1) return glm::vec4(d.z > 0.6 || d.x < -0.9 ? 1.0f : 0.0f);
            return glm::vec4(float(state >> 24) / 255.0f);
        });
        generate_filtered_mips(&c, nullptr, nullptr);
        for (uint32_t level = 1; level < c.mip_levels; ++level) {
            const std::vector<double> direct = direct_filter(c, level);
            double worst = 0;
            size_t i = 0;
            for_each_texel(c, level, [&](int, uint32_t, uint32_t, glm::dvec4 v, glm::dvec3, double) {
                worst = std::max(worst, std::fabs(v.r - direct[i++]));
            });
            std::printf("[ measured ] %s level %u: chain vs direct filter, worst %.2f / 255\n", kInputs[input], level,
                        worst * 255);
            EXPECT_LE(worst, level_size(c.size, level) > 1 ? 2.0 / 255 : 0.06) << kInputs[input] << " level " << level;
        }
    }
}

TEST(FilteredMips, DeltaSpreadsBySigmaOfItsLevel) {
    constexpr uint32_t kSize = 64;
    CubemapImage c = spots(kSize, LC_FORMAT_RGBA16F, {{kPosZ, 32, 32}});
    generate_filtered_mips(&c, nullptr, nullptr);
    ASSERT_EQ(c.mip_levels, 7u);
    const glm::dvec3 centre = texel_direction(kPosZ, 32, 32, kSize);
    for (uint32_t level = 1; level < c.mip_levels; ++level) {
        const double measured = angular_sigma(c, level, centre), expected = expected_sigma(kSize, level);
        std::printf("[ measured ] level %u: sigma %.4f vs %.4f rad (%+.1f%%)\n", level, measured, expected,
                    100.0 * (measured / expected - 1.0));
        EXPECT_NEAR(measured / expected, 1.0, 0.15) << "level " << level;
    }
}

// Energy is conserved within 2% while a level's faces are 16 texels or more.
// Coarser, a lobe of sigma half a texel is too few texels wide for sums over
// texels to hold its energy: the direct filter (the spec by brute force,
// printed alongside) misses by up to 11% there too, so those levels only
// get a 20% bound.
TEST(FilteredMips, DeltaEnergyIsConservedAndAlphaIsFilteredLikeColour) {
    CubemapImage c = spots(64, LC_FORMAT_RGBA16F, {{kPosZ, 32, 32}});
    generate_filtered_mips(&c, nullptr, nullptr);
    const double e0 = energy(c, 0);
    for (uint32_t level = 1; level < c.mip_levels; ++level) {
        const double ratio = energy(c, level) / e0;
        if (level_size(c.size, level) >= 16) {
            std::printf("[ measured ] level %u: energy %.4f of level 0\n", level, ratio);
            EXPECT_NEAR(ratio, 1.0, 0.02) << "level " << level;
        } else {
            const std::vector<double> direct = direct_filter(c, level);
            double direct_energy = 0;
            size_t i = 0;
            for_each_texel(c, level, [&](int, uint32_t, uint32_t, glm::dvec4, glm::dvec3, double omega) {
                direct_energy += direct[i++] * omega;
            });
            std::printf("[ measured ] level %u: energy %.4f of level 0 (direct filter %.4f)\n", level, ratio,
                        direct_energy / e0);
            EXPECT_NEAR(ratio, 1.0, 0.20) << "level " << level;
        }
        for_each_texel(c, level, [&](int f, uint32_t x, uint32_t y, glm::dvec4 v, glm::dvec3, double) {
            ASSERT_EQ(v.a, v.r) << "level " << level << " face " << f << " (" << x << ", " << y << ")";
        });
    }
}

TEST(FilteredMips, DeltaOnASeamSpreadsIntoBothFacesAlike) {
    // The +Z texel at the +X edge and its neighbour across the seam on +X:
    // together they sit on the seam.
    constexpr uint32_t kSize = 64;
    CubemapImage c = spots(kSize, LC_FORMAT_RGBA16F, {{kPosZ, kSize - 1, 32}, {kPosX, 0, 32}});
    generate_filtered_mips(&c, nullptr, nullptr);
    const double on_z = energy(c, 2, kPosZ), on_x = energy(c, 2, kPosX);
    std::printf("[ measured ] level 2: +Z %.4g, +X %.4g (%.1f%% apart)\n", on_z, on_x,
                100.0 * std::fabs(on_z - on_x) / std::max(on_z, on_x));
    EXPECT_LE(std::fabs(on_z - on_x), 0.10 * std::max(on_z, on_x));
}

TEST(FilteredMips, BoxChainKeepsASeamDeltaOnItsFaceButTheFilterCrosses) {
    // Control: one texel at +Z's +X edge. The box chain never leaves the
    // face; the lobe, centred half a texel from the seam, puts nearly half
    // across it (about 45% at level 2, where sigma is 4 texels there).
    constexpr uint32_t kSize = 64;
    CubemapImage box = spots(kSize, LC_FORMAT_RGBA16F, {{kPosZ, kSize - 1, 32}});
    CubemapImage filtered = spots(kSize, LC_FORMAT_RGBA16F, {{kPosZ, kSize - 1, 32}});
    generate_box_mips(&box);
    generate_filtered_mips(&filtered, nullptr, nullptr);
    const double box_share = energy(box, 2, kPosX) / energy(box, 2);
    const double filtered_share = energy(filtered, 2, kPosX) / energy(filtered, 2);
    std::printf("[ measured ] level 2 share on +X: box %.4f, filtered %.4f\n", box_share, filtered_share);
    EXPECT_LT(box_share, 0.01) << "the box chain is expected to keep the energy on +Z";
    EXPECT_GT(filtered_share, 0.35);
    EXPECT_LT(filtered_share, 0.50);
}

TEST(FilteredMips, ConstantCubemapStaysConstant) {
    const glm::vec4 colour(200 / 255.0f, 100 / 255.0f, 50 / 255.0f, 1.0f);
    for (lc_pixel_format format : {LC_FORMAT_RGBA8, LC_FORMAT_RGBA16F}) {
        CubemapImage c = make_cubemap(32, format, [&](int, uint32_t, uint32_t) { return colour; });
        generate_filtered_mips(&c, nullptr, nullptr);
        double worst = 0;
        for (uint32_t level = 1; level < c.mip_levels; ++level)
            for_each_texel(c, level, [&](int, uint32_t, uint32_t, glm::dvec4 v, glm::dvec3, double) {
                for (int ch = 0; ch < 4; ++ch) worst = std::max(worst, std::fabs(v[ch] - double(colour[ch])));
            });
        std::printf("[ measured ] %s: worst deviation %.2g (in 1/255: %.3f)\n", pixel_format(format)->name, worst,
                    worst * 255);
        EXPECT_LE(worst, 1.0 / 255) << pixel_format(format)->name;
    }
}

TEST(FilteredMips, Rgba16fMatchesRgba8OnTheSameInput) {
    uint32_t state = 12345;
    std::vector<glm::vec4> values;
    for (int i = 0; i < 6 * 32 * 32; ++i) {
        glm::vec4 v;
        for (int ch = 0; ch < 4; ++ch) {
            state = state * 1664525u + 1013904223u;
            v[ch] = float(state >> 24) / 255.0f;  // 8-bit representable
        }
        values.push_back(v);
    }
    const TexelValue value = [&](int f, uint32_t x, uint32_t y) { return values[(f * 32 + y) * 32 + x]; };
    CubemapImage rgba8 = make_cubemap(32, LC_FORMAT_RGBA8, value), rgba16f = make_cubemap(32, LC_FORMAT_RGBA16F, value);
    generate_filtered_mips(&rgba8, nullptr, nullptr);
    generate_filtered_mips(&rgba16f, nullptr, nullptr);
    ASSERT_EQ(rgba8.mip_levels, rgba16f.mip_levels);
    double worst = 0;
    for (uint32_t level = 0; level < rgba8.mip_levels; ++level) {
        const uint32_t n = level_size(32, level);
        for (int f = 0; f < 6; ++f)
            for (uint32_t y = 0; y < n; ++y)
                for (uint32_t x = 0; x < n; ++x) {
                    const glm::dvec4 d = texel(rgba8, f, level, x, y) - texel(rgba16f, f, level, x, y);
                    for (int ch = 0; ch < 4; ++ch) worst = std::max(worst, std::fabs(d[ch]));
                }
    }
    std::printf("[ measured ] RGBA8 vs RGBA16F: worst difference %.3f / 255\n", worst * 255);
    EXPECT_LE(worst, 1.0 / 255);
}

TEST(FilteredMips, ChainHasEveryLevelAndKeepsLevelZero) {
    for (uint32_t size : {1u, 2u, 20u, 64u}) {
        CubemapImage c = make_cubemap(size, LC_FORMAT_RGBA8, [](int f, uint32_t x, uint32_t y) {
            return glm::vec4(float(f) / 5.0f, float(x % 7) / 6.0f, float(y % 5) / 4.0f, 0.5f);
        });
        const std::vector<uint8_t> level0(c.faces[3][0].begin(), c.faces[3][0].end());
        ASSERT_TRUE(generate_filtered_mips(&c, nullptr, nullptr));
        ASSERT_EQ(c.mip_levels, full_mip_levels(size)) << size;
        EXPECT_EQ(std::vector<uint8_t>(c.faces[3][0].begin(), c.faces[3][0].end()), level0) << size;
        for (int f = 0; f < 6; ++f) {
            ASSERT_EQ(c.faces[f].size(), c.mip_levels) << size;
            for (uint32_t level = 0; level < c.mip_levels; ++level)
                EXPECT_EQ(c.faces[f][level].size(), level_bytes(*pixel_format(c.format), size, level)) << size;
        }
    }
}

struct ProgressLog {
    std::vector<std::string> stages;
    std::vector<uint32_t> done, total;
};

void record_progress(const char* stage, uint32_t done, uint32_t total, void* user) {
    ProgressLog* log = static_cast<ProgressLog*>(user);
    log->stages.push_back(stage);
    log->done.push_back(done);
    log->total.push_back(total);
}

TEST(FilteredMips, ReportsProgressEndingWithDoneEqualTotal) {
    for (uint32_t size : {16u, 1u}) {
        CubemapImage c = make_cubemap(size, LC_FORMAT_RGBA8, [](int, uint32_t, uint32_t) { return glm::vec4(0.5f); });
        ProgressLog log;
        generate_filtered_mips(&c, record_progress, &log);
        ASSERT_FALSE(log.done.empty()) << size;
        for (size_t i = 0; i < log.done.size(); ++i) {
            EXPECT_EQ(log.stages[i], "filter");
            EXPECT_EQ(log.total[i], log.total[0]);
            if (i) EXPECT_GE(log.done[i], log.done[i - 1]);
        }
        EXPECT_EQ(log.done.back(), log.total.back()) << size;
        EXPECT_EQ(log.total.back(), 6 * (c.mip_levels - 1)) << "units: faces x levels";
    }
}

}  // namespace
}  // namespace lc::detail
