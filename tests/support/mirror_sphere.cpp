#include "support/mirror_sphere.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace lc_test {

lc_result create_mirror_sphere(lc_context* ctx, MirrorSphere* scene, int face_size) {
    const SphereMesh sphere = make_sphere(48, 96);
    lc_mesh_desc mesh{};
    mesh.positions = sphere.positions.data();
    mesh.normals = sphere.positions.data();
    mesh.vertex_count = uint32_t(sphere.positions.size() / 3);
    mesh.indices = sphere.indices.data();
    mesh.index_count = uint32_t(sphere.indices.size());
    mesh.label = "mirror sphere";
    if (lc_result r = lc_mesh_create(ctx, &mesh, &scene->mesh)) return r;

    const auto faces = direction_cubemap_faces(face_size);
    lc_cubemap_desc cube{};
    for (int f = 0; f < 6; ++f) cube.faces[f] = lc_image{uint32_t(face_size), uint32_t(face_size), faces[f].data()};
    cube.label = "direction cubemap";
    if (lc_result r = lc_cubemap_create(ctx, &cube, &scene->cubemap)) return r;
    lc_probe_desc probe{};
    probe.cubemap = scene->cubemap;
    probe.label = "infinite probe";
    if (lc_result r = lc_probe_create(ctx, &probe, &scene->probe)) return r;

    const glm::mat4 view = glm::lookAt(scene->eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    scene->view_projection = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 20.0f) * view;
    lc_draw_desc& d = scene->draw;
    d = lc_draw_desc{};
    d.mesh = scene->mesh;
    d.material.environment = scene->probe;
    d.material.reflectivity = 1.0f;
    std::copy_n(glm::value_ptr(scene->view_projection), 16, d.view_projection);
    std::copy_n(glm::value_ptr(scene->eye), 3, d.camera_position);
    return LC_OK;
}

RgbaImage expected_mirror_sphere(const MirrorSphere& scene, uint32_t size, bool reflect, std::vector<uint8_t>* mask) {
    RgbaImage image{size, size, std::vector<uint8_t>(size_t(size) * size * 4, 0)};
    mask->assign(size_t(size) * size, 0);
    const glm::mat4 inverse = glm::inverse(scene.view_projection);
    for (uint32_t y = 0; y < size; ++y) {
        for (uint32_t x = 0; x < size; ++x) {
            // Pixel centre to a world-space ray; row 0 is the top of the image.
            const glm::vec2 ndc(2.0f * (float(x) + 0.5f) / float(size) - 1.0f,
                                1.0f - 2.0f * (float(y) + 0.5f) / float(size));
            const glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::vec3 d = glm::normalize(glm::vec3(far) / far.w - scene.eye);
            // Unit sphere at the origin: |eye + t d|^2 = 1.
            const float b = glm::dot(scene.eye, d), c = glm::dot(scene.eye, scene.eye) - 1.0f;
            const float disc = b * b - c;
            if (disc <= 0.0f) continue;
            const glm::vec3 n = scene.eye + (-b - std::sqrt(disc)) * d;
            const glm::vec3 color = direction_color(reflect ? glm::reflect(d, n) : d);
            uint8_t* p = &image.pixels[(size_t(y) * size + x) * 4];
            for (int i = 0; i < 3; ++i) p[i] = uint8_t(std::lround(color[i] * 255.0f));
            p[3] = 255;
            (*mask)[size_t(y) * size + x] = std::abs(glm::dot(n, d)) > 0.3f;
        }
    }
    return image;
}

}  // namespace lc_test
