#include "support/glass_solids.h"

#include <cmath>

#include "chess_room/queen_profile.h"

namespace lc_test {

glm::mat3 rotation_y_then_x(float y_degrees, float x_degrees) {
    const float y = glm::radians(y_degrees), x = glm::radians(x_degrees);
    // glm matrices are column-major: each glm::vec3 below is a column.
    const glm::mat3 about_y({std::cos(y), 0, -std::sin(y)}, {0, 1, 0}, {std::sin(y), 0, std::cos(y)});
    const glm::mat3 about_x({1, 0, 0}, {0, std::cos(x), std::sin(x)}, {0, -std::sin(x), std::cos(x)});
    return about_x * about_y;
}

lc_ref::Mesh glass_cube(glm::vec3 centre, float half_size, const glm::mat3& rotation) {
    lc_ref::Mesh cube;
    for (int axis = 0; axis < 3; ++axis) {
        for (const float sign : {1.0f, -1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = sign;  // cross(u, v) = n on either side
            const uint32_t first = uint32_t(cube.positions.size());
            const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (const glm::vec2 st : corners) {
                const glm::vec3 local = n + (2.0f * st.x - 1.0f) * u + (2.0f * st.y - 1.0f) * v;
                cube.positions.push_back(centre + rotation * (half_size * local));
                cube.normals.push_back(rotation * n);
                cube.texcoords.push_back(st);
            }
            cube.indices.insert(cube.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
        }
    }
    return cube;
}

lc_ref::Mesh queen(glm::vec3 base_centre, float scale) {
    cr_profile profile{};
    cr_queen_profile(&profile);
    const int count = profile.count, segments = CR_LATHE_SEGMENTS;
    // The outward normal of profile segment i -> i + 1, in (r, y), as the chess room's make_lathe has it.
    std::vector<glm::vec2> segment_normals(size_t(count - 1));
    for (int i = 0; i + 1 < count; ++i) {
        const glm::vec2 along(profile.r[i + 1] - profile.r[i], profile.y[i + 1] - profile.y[i]);
        const float length = glm::length(along);
        segment_normals[size_t(i)] = length > 0.0f ? glm::vec2(along.y, -along.x) / length : glm::vec2(0.0f);
    }
    lc_ref::Mesh mesh;
    auto add_triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
        const glm::vec3 &pa = mesh.positions[a], &pb = mesh.positions[b], &pc = mesh.positions[c];
        if (pa == pb || pb == pc || pc == pa) return;  // collapsed onto the axis
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    uint32_t previous_ring = 0;
    for (int i = 0; i < count; ++i) {
        // One normal per side of the point: two where the profile turns by more than 40 degrees (a crease).
        const glm::vec2 below = segment_normals[size_t(i > 0 ? i - 1 : i)];
        const glm::vec2 above = segment_normals[size_t(i + 1 < count ? i : i - 1)];
        const bool crease = glm::dot(below, above) < std::cos(40.0f * CR_PROFILE_PI / 180.0f);
        const glm::vec2 smooth = below + above;
        const glm::vec2 sides[2] = {
            crease ? below : (glm::length(smooth) > 0.0f ? glm::normalize(smooth) : glm::vec2(0, 1)), above};
        for (int side = 0; side < (crease ? 2 : 1); ++side) {
            const uint32_t ring = uint32_t(mesh.positions.size());
            for (int s = 0; s < segments; ++s) {
                const float phi = 2.0f * CR_PROFILE_PI * float(s) / float(segments);
                const float c = std::cos(phi), sn = std::sin(phi);
                mesh.positions.push_back(base_centre +
                                         scale * glm::vec3(profile.r[i] * sn, profile.y[i], profile.r[i] * c));
                mesh.normals.push_back(glm::vec3(sides[side].x * sn, sides[side].y, sides[side].x * c));
            }
            // Counter-clockwise seen from outside (phi grows toward +x at +z); the crease's second ring
            // starts the next band at the same points.
            if (i > 0 && side == 0) {
                for (int s = 0; s < segments; ++s) {
                    const uint32_t next = uint32_t((s + 1) % segments);
                    const uint32_t a = previous_ring + uint32_t(s), b = previous_ring + next;
                    const uint32_t c = ring + next, d = ring + uint32_t(s);
                    add_triangle(a, b, c);
                    add_triangle(a, c, d);
                }
            }
            previous_ring = ring;
        }
    }
    return mesh;
}

lc_material solid_glass(lc_solid solid, float thickness, float dispersion) {
    lc_material m{};
    m.reflectivity = 1.0f;
    m.ior = 1.5f;
    m.fresnel = LC_FRESNEL_NONE;
    m.solid = solid;
    m.thickness = thickness;
    m.dispersion = dispersion;
    return m;
}

}  // namespace lc_test
