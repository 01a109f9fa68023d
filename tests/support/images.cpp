#include "support/images.h"

#include <localcube/platform.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace lc_test {

std::string describe(const ImageError& e) {
    char text[160];
    std::snprintf(text, sizeof text, "mean %.2f, p99 %.1f, max %.0f, %.2f%% over threshold, %zu pixels", e.mean, e.p99,
                  e.max, 100.0 * e.fraction_over, e.pixels);
    return text;
}

int largest_difference(const RgbaImage& a, const RgbaImage& b) {
    int worst = a.pixels.size() == b.pixels.size() ? 0 : 255;
    for (size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i)
        if (i % 4 != 3) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

size_t differing_pixels(const RgbaImage& a, const RgbaImage& b) {
    size_t n = 0;
    for (size_t i = 0; i + 3 < std::min(a.pixels.size(), b.pixels.size()); i += 4)
        n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
    return n;
}

std::vector<uint8_t> away_from_edges(const RgbaImage& truth, const std::vector<uint8_t>& mask, int step) {
    const uint32_t w = truth.width, h = truth.height;
    auto differs = [&](size_t a, size_t b) {
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(truth.pixels[a * 4 + c]) - int(truth.pixels[b * 4 + c])) > step) return true;
        return false;
    };
    std::vector<uint8_t> kept(mask.size(), 0);
    for (uint32_t y = 1; y + 1 < h; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            const size_t i = size_t(y) * w + x;
            kept[i] = mask[i] && !differs(i, i - 1) && !differs(i, i + 1) && !differs(i, i - w) && !differs(i, i + w);
        }
    return kept;
}

std::string write_failure_images(const std::string& test_name, const RgbaImage& actual, const RgbaImage& expected) {
    std::string name = test_name;
    for (char& c : name)
        if (c == '/') c = '_';
    const std::filesystem::path folder = LC_TEST_OUTPUT_DIR;
    std::filesystem::create_directories(folder);
    RgbaImage diff = actual;
    for (size_t i = 0; i < diff.pixels.size(); i += 4) {
        for (int c = 0; c < 3; ++c) {
            const int d = std::abs(int(actual.pixels[i + c]) - int(expected.pixels[i + c])) * 4;
            diff.pixels[i + c] = uint8_t(std::min(d, 255));
        }
        diff.pixels[i + 3] = 255;
    }
    const std::string base = (folder / name).string();
    lc_platform_write_png((base + ".actual.png").c_str(), actual.width, actual.height, actual.pixels.data());
    lc_platform_write_png((base + ".expected.png").c_str(), expected.width, expected.height, expected.pixels.data());
    lc_platform_write_png((base + ".diff.png").c_str(), diff.width, diff.height, diff.pixels.data());
    return base + ".{actual,expected,diff}.png";
}

glm::vec3 cube_texel_direction(int face, int x, int y, int size) {
    const float sc = 2.0f * (float(x) + 0.5f) / float(size) - 1.0f;
    const float tc = 2.0f * (float(y) + 0.5f) / float(size) - 1.0f;
    // OpenGL ES 3.0 table 3.21, solved for the direction.
    switch (face) {
        case 0: return {1.0f, -tc, -sc};
        case 1: return {-1.0f, -tc, sc};
        case 2: return {sc, 1.0f, tc};
        case 3: return {sc, -1.0f, -tc};
        case 4: return {sc, -tc, 1.0f};
        default: return {-sc, -tc, -1.0f};
    }
}

glm::vec3 direction_color(glm::vec3 d) { return 0.5f + 0.5f * glm::normalize(d); }

std::vector<std::vector<uint8_t>> direction_cubemap_faces(int size) {
    std::vector<std::vector<uint8_t>> faces(6, std::vector<uint8_t>(size_t(size) * size * 4));
    for (int f = 0; f < 6; ++f) {
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const glm::vec3 c = direction_color(cube_texel_direction(f, x, y, size));
                uint8_t* t = &faces[f][(size_t(y) * size + x) * 4];
                for (int i = 0; i < 3; ++i) t[i] = uint8_t(std::lround(c[i] * 255.0f));
                t[3] = 255;
            }
        }
    }
    return faces;
}

SphereMesh make_sphere(int rings, int segments) {
    SphereMesh m;
    const float pi = 3.14159265358979f;
    for (int r = 0; r <= rings; ++r) {
        const float theta = pi * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * pi * float(s) / float(segments);
            m.positions.insert(m.positions.end(),
                               {std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)});
        }
    }
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments) + 1;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    return m;
}

}  // namespace lc_test
