// render_cubemap and the face orientation of OpenGL ES 3.0 table 3.21.
#include <stdexcept>

#include "parallel_rows.h"
#include "reference/reference.h"

namespace lc_ref {

glm::vec3 cube_face_direction(int face, float s, float t) {
    // Table 3.21 maps a direction to (sc, tc, major axis); this is its inverse with |major axis| = 1,
    // so the result is not normalized.
    const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
    switch (face) {
        case 0: return {1.0f, -tc, -sc};   // +X
        case 1: return {-1.0f, -tc, sc};   // -X
        case 2: return {sc, 1.0f, tc};     // +Y
        case 3: return {sc, -1.0f, -tc};   // -Y
        case 4: return {sc, -tc, 1.0f};    // +Z
        case 5: return {-sc, -tc, -1.0f};  // -Z
    }
    throw std::out_of_range("lc_reference: cubemap face must be in [0, 6)");
}

std::vector<std::vector<uint8_t>> render_cubemap(const Scene& environment, glm::vec3 capture, int size,
                                                 int samples_per_axis) {
    if (size <= 0 || samples_per_axis <= 0) {
        throw std::invalid_argument("lc_reference: cubemap size and samples_per_axis must be positive");
    }
    const size_t face_bytes = size_t(size) * size_t(size) * 4;
    std::vector<std::vector<uint8_t>> faces(6, std::vector<uint8_t>(face_bytes));
    const float n = float(size), k = float(samples_per_axis);
    // One "row" per face row, so all six faces share the threads.
    detail::for_each_row(uint32_t(6 * size), [&](uint32_t row) {
        const int face = int(row) / size, y = int(row) % size;
        for (int x = 0; x < size; ++x) {
            // A regular k x k grid over the texel's footprint; row y = 0 is t = 0.
            glm::vec3 sum(0.0f);
            for (int j = 0; j < samples_per_axis; ++j) {
                for (int i = 0; i < samples_per_axis; ++i) {
                    const float s = (float(x) + (float(i) + 0.5f) / k) / n;
                    const float t = (float(y) + (float(j) + 0.5f) / k) / n;
                    sum += environment.color_along(capture, cube_face_direction(face, s, t));
                }
            }
            const glm::vec3 average = sum / (k * k);
            uint8_t* texel = &faces[size_t(face)][(size_t(y) * size_t(size) + size_t(x)) * 4];
            for (int c = 0; c < 3; ++c) texel[c] = detail::to_unorm8(average[c]);
            texel[3] = 255;
        }
    });
    return faces;
}

}  // namespace lc_ref
