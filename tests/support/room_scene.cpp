#include "support/room_scene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lc_test {

// A 128x128 wall texture: the wall's own hue, a 16-texel checker, a
// gradient and dark grid lines every 32 texels, so a wrong lookup shows.
lc_ref::Texture wall_texture(int wall) {
    static const glm::vec3 hues[6] = {{0.85f, 0.30f, 0.25f}, {0.25f, 0.70f, 0.35f}, {0.90f, 0.88f, 0.80f},
                                      {0.45f, 0.33f, 0.22f}, {0.30f, 0.40f, 0.90f}, {0.90f, 0.75f, 0.25f}};
    lc_ref::Texture t;
    t.width = t.height = 128;
    t.rgba8.resize(128 * 128 * 4);
    for (int y = 0; y < 128; ++y) {
        for (int x = 0; x < 128; ++x) {
            const bool checker = ((x / 16) + (y / 16)) % 2;
            const bool line = (x % 32) < 2 || (y % 32) < 2;
            glm::vec3 c =
                hues[wall] * (checker ? 1.0f : 0.6f) + glm::vec3(0.15f * x / 127.0f, 0.0f, 0.15f * y / 127.0f);
            if (line) c *= 0.25f;
            for (int i = 0; i < 3; ++i)
                t.rgba8[(y * 128 + x) * 4 + i] = uint8_t(std::lround(glm::clamp(c[i], 0.0f, 1.0f) * 255.0f));
            t.rgba8[(y * 128 + x) * 4 + 3] = 255;
        }
    }
    return t;
}

lc_ref::Mesh quad(glm::vec3 origin, glm::vec3 u, glm::vec3 v) {
    lc_ref::Mesh m;
    m.positions = {origin, origin + u, origin + u + v, origin + v};
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    m.normals = {n, n, n, n};
    m.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

std::vector<lc_ref::Mesh> room_walls(const Room& room) {
    const glm::vec3 lo = room.box_min, hi = room.box_max, e = hi - lo;
    // Inward-facing walls in face order +X, -X, +Y, -Y, +Z, -Z.
    return {
        quad({hi.x, lo.y, lo.z}, {0, 0, e.z}, {0, e.y, 0}),  // x = max, facing -x
        quad({lo.x, lo.y, lo.z}, {0, e.y, 0}, {0, 0, e.z}),  // x = min, facing +x
        quad({lo.x, hi.y, lo.z}, {e.x, 0, 0}, {0, 0, e.z}),  // ceiling, facing -y
        quad({lo.x, lo.y, lo.z}, {0, 0, e.z}, {e.x, 0, 0}),  // floor, facing +y
        quad({lo.x, lo.y, hi.z}, {0, e.y, 0}, {e.x, 0, 0}),  // z = max, facing -z
        quad({lo.x, lo.y, lo.z}, {e.x, 0, 0}, {0, e.y, 0}),  // z = min, facing +z
    };
}

void add_room_walls(const Room& room, lc_ref::Scene* environment, const std::vector<lc_ref::Mesh>& contents) {
    const std::vector<lc_ref::Mesh> walls = room_walls(room);
    for (int w = 0; w < 6; ++w) {
        lc_ref::Mesh wall = walls[size_t(w)];
        wall.texture = environment->add_texture(wall_texture(w));
        wall.wrap = lc_ref::Wrap::kClampToEdge;
        environment->add_mesh(wall);
    }
    for (const lc_ref::Mesh& mesh : contents) environment->add_mesh(mesh);
    environment->commit();
}

void add_dome_walls(const Dome& dome, lc_ref::Scene* environment) {
    const float pi = 3.14159265358979f;
    const int rings = 32, segments = 96;  // per patch: 96 x 192 over the whole sphere
    for (int patch = 0; patch < 6; ++patch) {
        const int band = patch / 2, half = patch % 2;
        lc_ref::Mesh m;
        for (int r = 0; r <= rings; ++r) {
            const float theta = pi * (float(band) + float(r) / float(rings)) / 3.0f;
            for (int s = 0; s <= segments; ++s) {
                const float phi = pi * (float(half) + float(s) / float(segments));
                const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
                const glm::vec3 arm = dome.radius * n;
                m.positions.push_back(dome.centre + arm);
                m.normals.push_back(-n);  // facing in
                // About the box room's texel density (128 texels per 5 m):
                // the caps mapped from above, the middle band around its
                // circumference, so no texture bunches up at the poles.
                m.texcoords.push_back(band == 1 ? glm::vec2(phi * dome.radius, arm.y) / 5.0f
                                                : glm::vec2(arm.x, arm.z) / 5.0f);
            }
        }
        // Counter-clockwise seen from inside (the sphere mesh's winding reversed).
        for (int r = 0; r < rings; ++r) {
            for (int s = 0; s < segments; ++s) {
                const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments) + 1;
                m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
            }
        }
        m.texture = environment->add_texture(wall_texture(patch));
        m.wrap = lc_ref::Wrap::kRepeat;
        environment->add_mesh(m);
    }
    environment->commit();
}

lc_ref::Mesh dome_floor_mirror(const Dome& dome) {
    const glm::vec3 corner = dome.centre + glm::vec3(-1.8f, -1.3f, 1.8f);
    return subdivided(quad(corner, {3.6f, 0, 0}, {0, 0, -3.6f}), 16);
}

lc_ref::Mesh floor_mirror(const Room& room) {
    const glm::vec3 lo = room.box_min, e = room.box_max - room.box_min;
    return quad({lo.x + 0.1f * e.x, lo.y + 0.02f, lo.z + 0.9f * e.z}, {0.8f * e.x, 0, 0}, {0, 0, -0.8f * e.z});
}

lc_ref::Mesh wall_mirror(const Room& room) {
    const glm::vec3 lo = room.box_min, hi = room.box_max, e = hi - lo;
    return quad({hi.x - 0.02f, lo.y + 0.15f * e.y, lo.z + 0.15f * e.z}, {0, 0, 0.7f * e.z}, {0, 0.7f * e.y, 0});
}

lc_ref::Mesh water_plane(const Room& room, float height) {
    const glm::vec3 lo = room.box_min, e = room.box_max - room.box_min;
    return quad({lo.x + 0.01f, height, lo.z + e.z - 0.01f}, {e.x - 0.02f, 0, 0}, {0, 0, -(e.z - 0.02f)});
}

lc_ref::Mesh subdivided(const lc_ref::Mesh& quad, int n) {
    lc_ref::Mesh grid = quad;
    grid.positions.clear();
    grid.normals.clear();
    grid.texcoords.clear();
    grid.indices.clear();
    const glm::vec3* c = quad.positions.data();  // corners 0, 1, 2, 3 counter-clockwise
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float u = float(i) / float(n), v = float(j) / float(n);
            grid.positions.push_back(glm::mix(glm::mix(c[0], c[1], u), glm::mix(c[3], c[2], u), v));
            grid.normals.push_back(quad.normals[0]);
            grid.texcoords.push_back({u, v});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, d = a + uint32_t(n + 1), e = d + 1;
            grid.indices.insert(grid.indices.end(), {a, b, e, a, e, d});
        }
    return grid;
}

lc_ref::Mesh sphere(glm::vec3 centre, float radius, int rings, int segments) {
    lc_ref::Mesh m;
    const float pi = 3.14159265358979f;
    for (int r = 0; r <= rings; ++r) {
        const float theta = pi * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * pi * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            m.positions.push_back(centre + radius * n);
            m.normals.push_back(n);
            m.texcoords.emplace_back(float(s) / float(segments), float(r) / float(rings));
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

lc_result create_module_mesh(lc_context* ctx, const lc_ref::Mesh& mesh, lc_mesh* out) {
    lc_mesh_desc d{};
    d.positions = &mesh.positions[0].x;
    d.normals = &mesh.normals[0].x;
    d.texcoords = mesh.texcoords.empty() ? nullptr : &mesh.texcoords[0].x;
    d.vertex_count = uint32_t(mesh.positions.size());
    d.indices = mesh.indices.data();
    d.index_count = uint32_t(mesh.indices.size());
    return lc_mesh_create(ctx, &d, out);
}

lc_result create_module_cubemap(lc_context* ctx, const std::vector<std::vector<uint8_t>>& faces, int size,
                                lc_cubemap* out) {
    lc_cubemap_desc d{};
    for (int f = 0; f < 6; ++f) d.faces[f] = lc_image{uint32_t(size), uint32_t(size), faces[size_t(f)].data()};
    d.label = "room (traced)";
    return lc_cubemap_create(ctx, &d, out);
}

lc_probe_desc room_probe_desc(const Room& room, lc_cubemap cubemap, bool local) {
    lc_probe_desc d{};
    d.cubemap = cubemap;
    d.proxy = local ? LC_PROXY_BOX : LC_PROXY_INFINITE;
    for (int i = 0; i < 3; ++i) {
        d.position[i] = room.capture[i];
        d.box_min[i] = room.box_min[i];
        d.box_max[i] = room.box_max[i];
    }
    d.label = local ? "room (box)" : "room (infinite)";
    return d;
}

lc_result create_room_probe(lc_context* ctx, const Room& room, lc_cubemap cubemap, bool local, lc_probe* out) {
    const lc_probe_desc d = room_probe_desc(room, cubemap, local);
    return lc_probe_create(ctx, &d, out);
}

glm::mat4 Camera::view_projection() const {
    return glm::perspective(glm::radians(fov_degrees), 1.0f, 0.05f, 50.0f) *
           glm::lookAt(eye, target, glm::vec3(0, 1, 0));
}

void aim(const Camera& camera, lc_draw_desc* draw) {
    const glm::mat4 vp = camera.view_projection();
    std::copy_n(glm::value_ptr(vp), 16, draw->view_projection);
    std::copy_n(glm::value_ptr(camera.eye), 3, draw->camera_position);
}

lc_ref::View reference_view(const Camera& camera, uint32_t size) {
    lc_ref::View v;
    v.view_projection = camera.view_projection();
    v.eye = camera.eye;
    v.width = v.height = size;
    return v;
}

}  // namespace lc_test
