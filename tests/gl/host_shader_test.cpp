// The correction in a host's own shaders (issue 15 item 1): a host program
// with its own GLSL, vertex array, buffers and uniform buffer draws the box
// room's floor mirror through lc_shader_library_source() and the values
// lc_probe_get_shader_params() fills, and is held to lc_draw's thresholds
// against the Embree truth (RoomTest's: mean <= 1, p99 <= 16, 0-255). The
// control: the same host shader looking the ray up uncorrected is at least
// 5x worse.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/context.h"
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
out vec3 v_normal;
void main() {
    // The shaded point brought into the box once per vertex, as the module does.
    v_probe_point = lc_box_proxy_shaded_point((probe.model_to_probe * vec4(a_position, 1.0)).xyz, probe.proxy);
    v_normal = a_normal;  // the identity model: world normal, and the box is axis-aligned
    gl_Position = u_model_view_projection * vec4(a_position, 1.0);
}
)";
const char* const kFragment = R"(
layout(std140) uniform HostProbe { mat4 model_to_probe; vec4 camera; lc_proxy proxy; } probe;
uniform samplerCube u_room;
uniform int u_corrected;
in vec3 v_probe_point;
in vec3 v_normal;
out vec4 colour;
void main() {
    vec3 ray = reflect(v_probe_point - probe.camera.xyz, normalize(v_normal));
    vec3 direction = u_corrected != 0 ? lc_box_proxy_lookup_direction(v_probe_point, ray, probe.proxy) : ray;
    colour = vec4(texture(u_room, direction).rgb, 1.0);
}
)";

class HostShader : public RoomTest {
protected:
    GLuint stage(GLenum type, const char* body) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const std::string text =
            std::string("#version 300 es\nprecision highp float;\n") + lc_shader_library_source() + "\n" + body;
        const char* source = text.c_str();
        const GLuint shader = gl.CreateShader(type);
        gl.ShaderSource(shader, 1, &source, nullptr);
        gl.CompileShader(shader);
        GLint ok = 0;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        char log[2048] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
        EXPECT_TRUE(ok) << log;
        return shader;
    }

    // The host's whole draw of `surface` from `camera`, corrected or not.
    RgbaImage host_draw(const lc_ref::Mesh& surface, const Camera& camera, bool corrected) {
        const lc::detail::GlApi& gl = ctx_->gl;
        const GLuint program = gl.CreateProgram();
        const GLuint vertex = stage(GL_VERTEX_SHADER, kVertex), fragment = stage(GL_FRAGMENT_SHADER, kFragment);
        gl.AttachShader(program, vertex);
        gl.AttachShader(program, fragment);
        gl.LinkProgram(program);
        GLint linked = 0;
        gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
        EXPECT_TRUE(linked);

        lc_probe_shader_params params{};
        EXPECT_EQ(lc_probe_get_shader_params(ctx_, box_probe_, nullptr, glm::value_ptr(camera.eye), &params), LC_OK)
            << log_.errors();
        GLuint buffers[3], vertex_array = 0;
        gl.GenBuffers(3, buffers);
        gl.BindBuffer(GL_UNIFORM_BUFFER, buffers[0]);
        gl.BufferData(GL_UNIFORM_BUFFER, sizeof params, &params, GL_STATIC_DRAW);
        gl.UniformBlockBinding(program, gl.GetUniformBlockIndex(program, "HostProbe"), 12);  // the host's point
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 12, buffers[0]);

        gl.GenVertexArrays(1, &vertex_array);
        gl.BindVertexArray(vertex_array);
        std::vector<float> vertices;  // interleaved position, normal: the host's own layout
        for (size_t i = 0; i < surface.positions.size(); ++i)
            for (const glm::vec3& v : {surface.positions[i], surface.normals[i]})
                vertices.insert(vertices.end(), {v.x, v.y, v.z});
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers[1]);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(surface.indices.size() * sizeof(uint32_t)),
                      surface.indices.data(), GL_STATIC_DRAW);

        uint32_t room = 0;
        EXPECT_EQ(lc_cubemap_gl_texture(ctx_, cubemap_, &room), LC_OK);
        gl.UseProgram(program);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, room);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_room"), 0);
        gl.Uniform1i(gl.GetUniformLocation(program, "u_corrected"), corrected ? 1 : 0);
        gl.UniformMatrix4fv(gl.GetUniformLocation(program, "u_model_view_projection"), 1, GL_FALSE,
                            glm::value_ptr(camera.view_projection()));
        lc_platform_clear(platform_, 0, 0, 0, 1);
        gl.Enable(GL_DEPTH_TEST);
        gl.DrawElements(GL_TRIANGLES, GLsizei(surface.indices.size()), GL_UNSIGNED_INT, nullptr);
        gl.Disable(GL_DEPTH_TEST);
        RgbaImage image{size_, size_, read_rgba8()};

        gl.BindVertexArray(0);
        gl.UseProgram(0);
        gl.DeleteVertexArrays(1, &vertex_array);
        gl.DeleteBuffers(3, buffers);
        gl.DeleteProgram(program);
        gl.DeleteShader(vertex);
        gl.DeleteShader(fragment);
        EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));
        return image;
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
