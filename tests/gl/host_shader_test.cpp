// The correction in a host's own shaders (issue 15 item 1): a host program
// with its own GLSL, vertex array, buffers and uniform buffer draws through
// lc_shader_library_source() and the values lc_probe_get_shader_params()
// fills: the box room's floor mirror, and the refraction tests' water plane
// (from above, and from below with total internal reflection), each held to
// lc_draw's thresholds against the Embree truth (RoomTest's: mean <= 1, p99
// <= 16, 0-255). The control: the same host shader looking the ray up
// uncorrected is at least 5x worse. (The host's cubemap shadows are in
// shadow_test.cpp, beside lc_draw's.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
#include "support/host_program.h"
#include "support/room_test.h"

namespace lc_test {
namespace {

// The host's stages: its own block layout (the params struct as it is), its own names.
const char* const kVertex = R"(
layout(std140) uniform HostProbe { mat4 model_to_probe; vec4 camera; lc_proxy proxy; } probe;
uniform mat4 u_model_view_projection;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_probe_point;
out vec3 v_view;
out vec3 v_normal;
void main() {
    vec3 p = (probe.model_to_probe * vec4(a_position, 1.0)).xyz;
    v_view = p - probe.camera.xyz;  // camera -> vertex, probe space (world orientation: the box is not turned)
    // The shaded point brought into the box once per vertex, as the module does.
    v_probe_point = lc_box_proxy_shaded_point(p, probe.proxy);
    v_normal = a_normal;  // the identity model: world normal
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
)";
// A mirror (u_ior 0) or a refracting surface seen from either side, its ray
// looked up corrected or (the control) as it is.
const char* const kFragment = R"(
layout(std140) uniform HostProbe { mat4 model_to_probe; vec4 camera; lc_proxy proxy; } probe;
uniform samplerCube u_room;
uniform int u_corrected;
uniform float u_ior;
in vec3 v_probe_point;
in vec3 v_view;
in vec3 v_normal;
out vec4 colour;
void main() {
    vec3 d = normalize(v_view);
    vec3 n = normalize(v_normal);
    bool front = gl_FrontFacing;
    if (!front) n = -n;
    vec3 ray = reflect(d, n);
    if (u_ior > 0.0) {
        vec3 leaving;  // refracted, or on total internal reflection the reflection
        lc_transmitted_ray(d, n, ray, u_ior, front, leaving);
        ray = leaving;
    }
    vec3 direction = u_corrected != 0 ? lc_box_proxy_lookup_direction(v_probe_point, ray, probe.proxy) : ray;
    colour = vec4(texture(u_room, direction).rgb, 1.0);
}
)";

class HostShader : public RoomTest {
protected:
    // The host's whole draw of `surface` from `camera` (ior 0: a mirror),
    // corrected or not.
    RgbaImage host_draw(const lc_ref::Mesh& surface, const Camera& camera, bool corrected, float ior = 0.0f) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const GLuint program = host_program(gl, kVertex, kFragment);
        lc_probe_shader_params params{};
        EXPECT_EQ(lc_probe_get_shader_params(ctx_, box_probe_, nullptr, glm::value_ptr(camera.eye), &params), LC_OK)
            << log_.errors();
        GLuint block = 0;
        gl.GenBuffers(1, &block);
        gl.BindBuffer(GL_UNIFORM_BUFFER, block);
        gl.BufferData(GL_UNIFORM_BUFFER, sizeof params, &params, GL_STATIC_DRAW);
        gl.UniformBlockBinding(program, gl.GetUniformBlockIndex(program, "HostProbe"), 12);  // the host's point
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 12, block);
        HostMesh mesh(gl, surface);

        uint32_t room = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, cubemap_, &room), LC_OK);
        gl.UseProgram(program);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, room);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_room"), 0);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_corrected"), corrected ? 1 : 0);
        gl.Uniform1f(gl.GetUniformLocation(program, "u_ior"), ior);
        gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_model_view_projection"), 1, GL_FALSE,
                            glm::value_ptr(camera.view_projection()));
        lc_platform_clear(platform_, 0, 0, 0, 1);
        gl.Enable(GL_DEPTH_TEST);
        mesh.draw(gl);
        gl.Disable(GL_DEPTH_TEST);
        RgbaImage image{size_, size_, read_rgba8()};

        gl.UseProgram(0);
        mesh.destroy(gl);
        gl.DeleteBuffers(1, &block);
        gl.DeleteProgram(program);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        return image;
    }

    // The host's corrected draw against the truth of `ray`, with lc_draw's
    // thresholds, and its uncorrected control kControlRatio times worse.
    void expect_host_matches(const char* view, const lc_ref::Mesh& surface, const lc_ref::SecondaryRay& ray,
                             const Camera& camera, float ior) {
        const Expected truth = trace(surface, ray, camera);
        const RgbaImage corrected = host_draw(surface, camera, true, ior);
        const ImageError host = compare_rgb(corrected, truth.image, truth.mask, kPixelThreshold);
        const ImageError plain =
            compare_rgb(host_draw(surface, camera, false, ior), truth.image, truth.mask, kPixelThreshold);
        std::printf("[ measured ] %-24s host shader %s\n[ measured ] %-24s uncorrected %s\n", view,
                    describe(host).c_str(), view, describe(plain).c_str());
        ASSERT_GT(host.pixels, size_t(size_) * size_ / 20) << view;
        EXPECT_LE(host.mean, kMaxMean) << view << ": images in "
                                       << write_failure_images(current_test_file_name() + "." + view, corrected,
                                                               truth.image);
        EXPECT_LE(host.p99, kMaxP99) << view;
        EXPECT_GE(plain.mean, kControlRatio * host.mean) << view << ": the control, the ray uncorrected";
    }
};

TEST_P(HostShader, AHostsOwnShaderCorrectsAsLcDrawDoes) {
    const lc_ref::Mesh floor = subdivided(floor_mirror(room_), 8);
    for (const Camera& camera :
         {Camera{{0.5f, 1.6f, 1.5f}, {0.3f, 0.0f, -1.0f}}, Camera{{-1.5f, 2.0f, -2.5f}, {1.0f, 0.0f, 0.5f}}}) {
        const Expected truth = trace(floor, {lc_ref::SecondaryRay::Kind::kReflection}, camera);
        const ImageError host = compare_rgb(host_draw(floor, camera, true), truth.image, truth.mask, kPixelThreshold);
        const ImageError plain = compare_rgb(host_draw(floor, camera, false), truth.image, truth.mask, kPixelThreshold);
        lc_material mirror{};
        mirror.reflectivity = 1.0f;
        const ImageError module =
            compare_rgb(draw(floor, mirror, true, camera), truth.image, truth.mask, kPixelThreshold);
        std::printf("[ measured ] host shader %s\n[ measured ] uncorrected %s\n[ measured ] lc_draw     %s\n",
                    describe(host).c_str(), describe(plain).c_str(), describe(module).c_str());
        ASSERT_GT(host.pixels, size_t(size_) * size_ / 20);
        EXPECT_LE(host.mean, kMaxMean);
        EXPECT_LE(host.p99, kMaxP99);
        EXPECT_GE(plain.mean, kControlRatio * host.mean) << "the control: the ray uncorrected";
    }
}

// Refraction in the host's shader (lc_transmitted_ray, then the box's
// lookup): the refraction tests' water plane and views, from above at two
// indices and from below, where total internal reflection turns every ray
// into the reflection.
TEST_P(HostShader, AHostsOwnShaderRefractsAsLcDrawDoes) {
    const lc_ref::Mesh water = water_plane(room_, 0.8f);
    const Camera above{{0.2f, 2.0f, 1.5f}, {0.0f, 0.0f, -1.0f}};
    expect_host_matches("water/ior1.33", water, {lc_ref::SecondaryRay::Kind::kRefraction, 1.33f}, above, 1.33f);
    expect_host_matches("water/ior1.50", water, {lc_ref::SecondaryRay::Kind::kRefraction, 1.5f}, above, 1.5f);
    const glm::vec3 eye(0.5f, 0.3f, 1.5f);
    const Camera under{eye, eye + glm::vec3(0.0f, std::tan(glm::radians(20.0f)), -1.0f), 36.0f};
    expect_host_matches("water/from-below-tir", water, {lc_ref::SecondaryRay::Kind::kReflection}, under, 1.33f);
}

TEST_P(HostShader, ParamsAreCheckedAndTheLibraryIsTheModulesOwnText) {
    lc_probe_shader_params params{};
    const float camera[3] = {0, 1, 0}, bad[3] = {0, NAN, 0};
    expect_rejected(lc_probe_get_shader_params(ctx_, lc_probe{777}, nullptr, camera, &params), LC_ERROR_INVALID_HANDLE,
                    "lc_probe_get_shader_params");
    expect_rejected(lc_probe_get_shader_params(ctx_, box_probe_, nullptr, bad, &params), LC_ERROR_INVALID_ARGUMENT,
                    "NaN or inf");
    expect_rejected(lc_probe_get_shader_params(ctx_, box_probe_, nullptr, camera, nullptr), LC_ERROR_INVALID_ARGUMENT,
                    "out is NULL");
    // One source: the library is the text the module's own surface stages include.
    const std::string library = lc_shader_library_source();
    for (const char* file : lc::detail::kHostLibraryFiles)
        EXPECT_NE(library.find(lc::detail::embedded_shader(file)), std::string::npos) << file;
    auto in_comment = [&](size_t at) {
        const size_t newline = library.rfind('\n', at);
        const size_t line = newline == std::string::npos ? 0 : newline + 1;
        return library.substr(line, at - line).find("//") != std::string::npos;
    };
    for (const char* declaration : {"uniform ", "precision ", "#version", "layout("})
        for (size_t at = library.find(declaration); at != std::string::npos; at = library.find(declaration, at + 1))
            EXPECT_TRUE(in_comment(at)) << "'" << declaration << "' outside a comment: the library declares "
                                        << "nothing of the host's";
}

// lc_light_get_shader_params: a light's cubemap-shadow values in host
// memory, with no GL call (the context's GL table is emptied around it: a
// call would crash the test), in the probe space lc_probe_get_shader_params
// uses for the same box probe; its bad input is one line each.
TEST_P(HostShader, LightParamsAreTheShadowProbesSpaceAndTouchNoGl) {
    lc_light_desc desc{};
    const glm::vec3 outside(5.0f, 3.5f, 0.5f);
    std::copy_n(glm::value_ptr(outside), 3, desc.position);
    desc.shadow_probe = box_probe_;
    desc.softness = 1.5f;
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &desc, &light), LC_OK) << log_.errors();
    const glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, -0.25f));
    const float camera[3] = {0, 1, 0};
    lc_probe_shader_params probe{};
    ASSERT_EQ(lc_probe_get_shader_params(ctx_, box_probe_, glm::value_ptr(model), camera, &probe), LC_OK);

    lc_light_shader_params params{};
    const lc::detail::GlApi gl = ctx_->gl;
    ctx_->gl = lc::detail::GlApi{};
    const lc_result result = lc_light_get_shader_params(ctx_, light, glm::value_ptr(model), &params);
    ctx_->gl = gl;
    ASSERT_EQ(result, LC_OK) << log_.errors();
    EXPECT_EQ(std::memcmp(params.model_to_shadow_probe, probe.model_to_probe, sizeof probe.model_to_probe), 0);
    EXPECT_EQ(std::memcmp(&params.proxy, &probe.proxy, sizeof probe.proxy), 0);
    // The light through the same space: the object's origin maps as the model translates it.
    const glm::mat4 to_probe = glm::make_mat4(probe.model_to_probe) * glm::inverse(model);
    const glm::vec3 light_in_probe = glm::vec3(to_probe * glm::vec4(outside, 1.0f));
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(params.light[axis], light_in_probe[axis], 1e-5f);
    EXPECT_EQ(params.softness, 1.5f);
    EXPECT_EQ(params.light_radius, 0.0f);
    EXPECT_EQ(params.lod_scale, float(kCubemapSize) / (2.0f * LC_FILTERED_LOD_ANGLE));
    EXPECT_EQ(params.weight, 1.0f) << "the light is outside the box";
    EXPECT_EQ(params.nearest_level, 0.0f);

    // Inside the box the technique does not apply; the area-light radius in half-extents.
    std::copy_n(camera, 3, desc.position);
    desc.radius = 0.5f;
    desc.shadow_lod = LC_SHADOW_LOD_NEAREST_LEVEL;
    ASSERT_EQ(lc_light_update(ctx_, light, &desc), LC_OK) << log_.errors();
    ASSERT_EQ(lc_light_get_shader_params(ctx_, light, nullptr, &params), LC_OK) << log_.errors();
    EXPECT_EQ(params.weight, 0.0f);
    EXPECT_EQ(params.nearest_level, 1.0f);
    EXPECT_GT(params.light_radius, 0.0f);

    const float bad_model[16] = {NAN};
    expect_rejected(lc_light_get_shader_params(ctx_, light, nullptr, nullptr), LC_ERROR_INVALID_ARGUMENT,
                    "out is NULL");
    expect_rejected(lc_light_get_shader_params(ctx_, lc_light{777}, nullptr, &params), LC_ERROR_INVALID_HANDLE,
                    "lc_light_get_shader_params");
    expect_rejected(lc_light_get_shader_params(ctx_, light, bad_model, &params), LC_ERROR_INVALID_ARGUMENT,
                    "NaN or inf");
    lc_light_desc unshadowed{};
    lc_light plain{0};
    ASSERT_EQ(lc_light_create(ctx_, &unshadowed, &plain), LC_OK);
    expect_rejected(lc_light_get_shader_params(ctx_, plain, nullptr, &params), LC_ERROR_INVALID_ARGUMENT,
                    "no shadow_probe");
    // The shadow probe gone: the light is still there, its params not.
    ASSERT_EQ(lc_probe_destroy(ctx_, box_probe_), LC_OK);
    expect_rejected(lc_light_get_shader_params(ctx_, light, nullptr, &params), LC_ERROR_INVALID_HANDLE, "shadow_probe");
    EXPECT_EQ(lc_light_set_position(ctx_, light, camera), LC_OK) << "the light is still registered";
    box_probe_ = lc_probe{0};
}

LC_INSTANTIATE_GL_TEST(HostShader);

}  // namespace
}  // namespace lc_test
