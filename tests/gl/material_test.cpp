// Material features beyond the mirror: a base texture, geometry the host
// keeps in its own vertex array, and roughness read from the mip chain.
#include <GLES3/gl3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/gl_api.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

// The thresholds of draw_test.cpp (InfiniteReflection), in 0-255 units.
constexpr double kMaxMean = 1.0, kMaxP99 = 3.0, kPixelThreshold = 4.0, kMaxFractionOver = 0.002;

bool within_thresholds(const ImageError& e) {
    return e.mean <= kMaxMean && e.p99 <= kMaxP99 && e.fraction_over <= kMaxFractionOver;
}

class MaterialTest : public GlTest {
protected:
    // Clears, draws `draw` (which must succeed) and reads the image back.
    RgbaImage render(const lc_draw_desc& draw) {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        return RgbaImage{kSize, kSize, read_rgba8()};
    }
};

// ---------------------------------------------------------------------------
// Base texture

// The quad is drawn with an identity view-projection, so object space is
// clip space and it covers a known pixel rectangle: kQuadPixels wide from
// pixel kQuadStart. 44 = 4 x 11 pixels per texel puts every texel centre on
// a pixel centre, so bilinear filtering returns the texel itself.
constexpr int kTexels = 4;
constexpr int kQuadStart = 24, kTexelPixels = 11, kQuadPixels = kTexels * kTexelPixels;

uint8_t texel_channel(int x, int y, int channel) {
    // Distinct in every channel combination: red by column, green by row, blue by both.
    const int values[3] = {30 + 60 * x, 30 + 60 * y, 240 - 14 * (kTexels * y + x)};
    return uint8_t(values[channel]);
}

std::vector<uint8_t> texel_image() {
    std::vector<uint8_t> rgba(kTexels * kTexels * 4);
    for (int y = 0; y < kTexels; ++y)
        for (int x = 0; x < kTexels; ++x) {
            for (int c = 0; c < 3; ++c) rgba[(y * kTexels + x) * 4 + c] = texel_channel(x, y, c);
            rgba[(y * kTexels + x) * 4 + 3] = 255;
        }
    return rgba;
}

class BaseTexture : public MaterialTest {
protected:
    void SetUp() override {
        MaterialTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        const float lo = 2.0f * kQuadStart / kSize - 1.0f, hi = 2.0f * (kQuadStart + kQuadPixels) / kSize - 1.0f;
        // Counter-clockwise on screen, texcoord (0, 0) at the bottom left:
        // texture row 0 (the first uploaded) at the bottom of the quad.
        const float positions[] = {lo, lo, 0, hi, lo, 0, hi, hi, 0, lo, hi, 0};
        const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        const float texcoords[] = {0, 0, 1, 0, 1, 1, 0, 1};
        const uint32_t indices[] = {0, 1, 2, 0, 2, 3};
        lc_mesh_desc mesh{};
        mesh.positions = positions;
        mesh.normals = normals;
        mesh.texcoords = texcoords;
        mesh.vertex_count = 4;
        mesh.indices = indices;
        mesh.index_count = 6;
        mesh.label = "quad";
        ASSERT_EQ(lc_mesh_create(ctx_, &mesh, &quad_), LC_OK) << log_.errors();

        pixels_ = texel_image();
        lc_texture_desc texture{};
        texture.image = lc_image{kTexels, kTexels, pixels_.data()};
        texture.clamp = 1;
        texture.label = "texels";
        ASSERT_EQ(lc_texture_create(ctx_, &texture, &texture_), LC_OK) << log_.errors();

        draw_.mesh = quad_;
        draw_.material.base_texture = texture_;
        std::fill_n(draw_.material.base_color, 3, 1.0f);
        for (int i = 0; i < 4; ++i) draw_.view_projection[i * 5] = 1.0f;
        draw_.camera_position[2] = 2.0f;
    }

    // Pixel (column, row) counted from the bottom left, as GL does; the image is top row first.
    static const uint8_t* pixel(const RgbaImage& image, int column, int row_from_bottom) {
        return &image.pixels[(size_t(kSize - 1 - row_from_bottom) * kSize + column) * 4];
    }

    // The pixel whose centre samples the centre of texel (x, y).
    static const uint8_t* texel_on_screen(const RgbaImage& image, int x, int y) {
        return pixel(image, texel_centre_pixel(x), texel_centre_pixel(y));
    }
    static int texel_centre_pixel(int texel) { return kQuadStart + texel * kTexelPixels + kTexelPixels / 2; }

    // Every texel centre shows texel colour x `scale` (per channel), within 2.
    void expect_texels(const RgbaImage& image, const float scale[3]) {
        for (int y = 0; y < kTexels; ++y)
            for (int x = 0; x < kTexels; ++x)
                for (int c = 0; c < 3; ++c) {
                    const float want = float(texel_channel(x, y, c)) * scale[c];
                    EXPECT_NEAR(texel_on_screen(image, x, y)[c], want, 2.0)
                        << "texel (" << x << ", " << y << ") channel " << c;
                }
    }

    lc_mesh quad_{0};
    lc_texture texture_{0};
    std::vector<uint8_t> pixels_;
    lc_draw_desc draw_{};
};

TEST_P(BaseTexture, TexelsShowAtTheirCellsTimesBaseColor) {
    const RgbaImage image = render(draw_);
    const float white[3] = {1, 1, 1};
    expect_texels(image, white);
    // clamp = 1: the quad's outermost pixel columns sample outside the edge
    // texels' centres; clamped they show those texels, where GL_REPEAT would
    // blend in the opposite edge (red 30 and 210 about half and half).
    for (int y = 0; y < kTexels; ++y) {
        EXPECT_NEAR(pixel(image, kQuadStart, texel_centre_pixel(y))[0], texel_channel(0, y, 0), 2.0) << "row " << y;
        EXPECT_NEAR(pixel(image, kQuadStart + kQuadPixels - 1, texel_centre_pixel(y))[0],
                    texel_channel(kTexels - 1, y, 0), 2.0)
            << "row " << y;
    }
    // Control: outside the quad the clear colour is untouched.
    EXPECT_EQ(image.pixels[0] + image.pixels[1] + image.pixels[2], 0) << "the quad should fill only part of the view";

    draw_.material.base_color[0] = 0.5f;
    const float half_red[3] = {0.5f, 1, 1};
    expect_texels(render(draw_), half_red);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(BaseTexture, BadTexturesAreRejected) {
    lc_texture_desc desc{};
    desc.image = lc_image{kTexels, kTexels, nullptr};
    lc_texture out{777};
    log_.clear();
    expect_rejected(lc_texture_create(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, "without pixels");
    EXPECT_EQ(out.id, 0u);
    desc.image = lc_image{0, kTexels, pixels_.data()};
    out = {777};
    expect_rejected(lc_texture_create(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, "is 0x4");
    EXPECT_EQ(out.id, 0u);

    ASSERT_EQ(lc_texture_destroy(ctx_, texture_), LC_OK);
    expect_rejected(lc_draw(ctx_, &draw_), LC_ERROR_INVALID_HANDLE, "material.base_texture");
}

TEST_P(BaseTexture, DrawsTheSameAfterContextLoss) {
    const RgbaImage before = render(draw_);
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    const RgbaImage after = render(draw_);
    EXPECT_EQ(differing_pixels(after, before), 0u) << "the texture must be rebuilt from its CPU copy";
    const float white[3] = {1, 1, 1};
    expect_texels(after, white);  // control: not the same blank image twice
}

LC_INSTANTIATE_GL_TEST(BaseTexture);

// ---------------------------------------------------------------------------
// Host geometry

// The mirror sphere's triangles in a vertex array the test owns, the way a
// host with its own geometry would build it: one interleaved buffer of
// position + normal, optionally 16-bit indices.
class HostGeometry : public MaterialTest {
protected:
    void SetUp() override {
        MaterialTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        const char* missing = nullptr;
        ASSERT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl_, &missing)) << missing;
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_, 32), LC_OK) << log_.errors();
    }

    void TearDown() override {
        if (ctx_ && gl_.DeleteVertexArrays) {
            gl_.DeleteVertexArrays(GLsizei(vertex_arrays_.size()), vertex_arrays_.data());
            gl_.DeleteBuffers(GLsizei(buffers_.size()), buffers_.data());
        }
        MaterialTest::TearDown();
    }

    // A VAO with `vertices` (6 floats each) at LC_ATTRIB_POSITION/NORMAL and,
    // if given, `indices` in its element buffer. Leaves nothing bound.
    GLuint make_vertex_array(const std::vector<float>& vertices, const std::vector<uint16_t>& indices) {
        GLuint vao = 0, buffers[2] = {0, 0};
        gl_.GenVertexArrays(1, &vao);
        gl_.GenBuffers(2, buffers);
        vertex_arrays_.push_back(vao);
        buffers_.insert(buffers_.end(), buffers, buffers + 2);
        gl_.BindVertexArray(vao);
        gl_.BindBuffer(GL_ARRAY_BUFFER, buffers[0]);
        gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STATIC_DRAW);
        const GLsizei stride = 6 * sizeof(float);
        gl_.EnableVertexAttribArray(LC_ATTRIB_POSITION);
        gl_.VertexAttribPointer(LC_ATTRIB_POSITION, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
        gl_.EnableVertexAttribArray(LC_ATTRIB_NORMAL);
        gl_.VertexAttribPointer(LC_ATTRIB_NORMAL, 3, GL_FLOAT, GL_FALSE, stride,
                                reinterpret_cast<const void*>(3 * sizeof(float)));
        if (!indices.empty()) {
            gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
            gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint16_t)), indices.data(),
                           GL_STATIC_DRAW);
        }
        gl_.BindVertexArray(0);
        gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
        EXPECT_EQ(gl_.GetError(), GLenum(GL_NO_ERROR));
        return vao;
    }

    // The same sphere as create_mirror_sphere registers (normals = positions).
    static std::vector<float> interleave(const std::vector<float>& positions) {
        std::vector<float> vertices;
        for (size_t i = 0; i < positions.size(); i += 3)
            vertices.insert(vertices.end(), {positions[i], positions[i + 1], positions[i + 2], positions[i],
                                             positions[i + 1], positions[i + 2]});
        return vertices;
    }

    lc_draw_desc host_draw(GLuint vao, uint32_t count, lc_index_type type) const {
        lc_draw_desc draw = scene_.draw;
        draw.mesh = lc_mesh{0};
        draw.host_geometry = lc_host_geometry{vao, count, type};
        return draw;
    }

    GLint bound_vertex_array() const {
        GLint binding = -1;
        gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &binding);
        return binding;
    }

    lc::detail::GlApi gl_;
    MirrorSphere scene_;
    std::vector<GLuint> vertex_arrays_, buffers_;
};

TEST_P(HostGeometry, HostVertexArraysDrawLikeTheRegisteredMesh) {
    const SphereMesh sphere = make_sphere(48, 96);
    ASSERT_LT(sphere.positions.size() / 3, 65536u) << "must fit 16-bit indices";
    const std::vector<float> vertices = interleave(sphere.positions);
    const std::vector<uint16_t> indices(sphere.indices.begin(), sphere.indices.end());
    const GLuint indexed = make_vertex_array(vertices, indices);
    std::vector<float> unrolled;
    for (uint32_t i : sphere.indices) unrolled.insert(unrolled.end(), &vertices[i * 6], &vertices[i * 6 + 6]);
    const GLuint unindexed = make_vertex_array(unrolled, {});
    const uint32_t count = uint32_t(indices.size());

    const RgbaImage registered = render(scene_.draw);
    const RgbaImage from_indexed = render(host_draw(indexed, count, LC_INDEX_UINT16));
    EXPECT_EQ(differing_pixels(from_indexed, registered), 0u) << "uint16-indexed host geometry";
    EXPECT_LE(largest_difference(render(host_draw(unindexed, count, LC_INDEX_NONE)), registered), 1)
        << "non-indexed host geometry";

    // Control: the count is honoured (half the triangles leave half a sphere).
    const RgbaImage half = render(host_draw(indexed, count / 2, LC_INDEX_UINT16));
    EXPECT_GT(differing_pixels(half, registered), size_t(kSize * kSize / 8)) << "control: half the indices";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(HostGeometry, HostVertexArrayBindingIsRestored) {
    const SphereMesh sphere = make_sphere(48, 96);
    const GLuint vao = make_vertex_array(interleave(sphere.positions),
                                         std::vector<uint16_t>(sphere.indices.begin(), sphere.indices.end()));
    const GLuint hosts_own = make_vertex_array({0, 0, 0, 0, 0, 1}, {});
    gl_.BindVertexArray(hosts_own);
    render(host_draw(vao, uint32_t(sphere.indices.size()), LC_INDEX_UINT16));
    EXPECT_EQ(bound_vertex_array(), GLint(hosts_own)) << "after drawing host geometry";
    render(scene_.draw);
    EXPECT_EQ(bound_vertex_array(), GLint(hosts_own)) << "after drawing a registered mesh";
    gl_.BindVertexArray(0);
}

TEST_P(HostGeometry, BadHostGeometryIsRejected) {
    const GLuint vao = make_vertex_array({0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1}, {});
    log_.clear();
    lc_draw_desc draw = host_draw(vao, 4, LC_INDEX_NONE);
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "not a positive multiple of 3");
    draw = host_draw(vao, 3, LC_INDEX_NONE);
    draw.mesh = scene_.mesh;
    expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "exactly one of mesh and host_geometry");
    draw.mesh = lc_mesh{0};
    EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << "the corrected desc is accepted: " << log_.errors();
}

LC_INSTANTIATE_GL_TEST(HostGeometry);

// Host normals the module cannot repair: zero on every vertex. Read back as
// floats, so a NaN shows as one (RGBA8 would turn it black).
class HostGeometryZeroNormals : public HostGeometry {
protected:
    HostGeometryZeroNormals() { color_format_ = LC_PLATFORM_COLOR_RGBA32F; }

    // Clears, draws and reads back the floats.
    std::vector<float> render_floats(const lc_draw_desc& draw) {
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        return read_rgba32f();
    }
};

// The shaders' fallback is a normal toward the camera: the mirror then shows
// what lies behind the camera (the direction cubemap's colour of -view),
// and a light beside the camera lights every pixel.
TEST_P(HostGeometryZeroNormals, DrawsFacingTheCameraAndWritesNoNaN) {
    const SphereMesh sphere = make_sphere(48, 96);
    std::vector<float> vertices = interleave(sphere.positions);
    for (size_t i = 0; i < vertices.size(); i += 6) std::fill_n(&vertices[i + 3], 3, 0.0f);
    const GLuint zero =
        make_vertex_array(vertices, std::vector<uint16_t>(sphere.indices.begin(), sphere.indices.end()));
    const uint32_t count = uint32_t(sphere.indices.size());
    std::vector<uint8_t> mask;
    const RgbaImage view_ray = expected_mirror_sphere(scene_, kSize, false, &mask);
    auto non_finite = [](const std::vector<float>& v) {
        return size_t(std::count_if(v.begin(), v.end(), [](float x) { return !std::isfinite(x); }));
    };

    // Mirror (the variant that reflects about the normal as it is).
    const std::vector<float> mirror = render_floats(host_draw(zero, count, LC_INDEX_UINT16));
    EXPECT_EQ(non_finite(mirror), 0u) << "mirror: NaN or inf values written";
    RgbaImage actual{kSize, kSize, std::vector<uint8_t>(mirror.size())}, expected = view_ray;
    for (size_t i = 0; i < mirror.size(); ++i) {
        actual.pixels[i] = uint8_t(std::lround(std::clamp(mirror[i], 0.0f, 1.0f) * 255.0f));
        if (i % 4 != 3) expected.pixels[i] = uint8_t(255 - view_ray.pixels[i]);  // direction_color(-d)
    }
    const ImageError error = compare_rgb(actual, expected, mask, kPixelThreshold);
    std::printf("[ measured ] zero host normals, mirror vs the lookup toward the camera: %s\n",
                describe(error).c_str());
    ASSERT_GT(error.pixels, size_t(kSize * kSize / 4)) << "the sphere should cover a good part of the view";
    EXPECT_TRUE(within_thresholds(error))
        << describe(error) << "; images in " << write_failure_images(current_test_file_name(), actual, expected);

    // Lit (the variant that normalises it), light beside the camera: every covered pixel lit, none black.
    lc_light_desc in_front{};
    in_front.position[0] = 1.0f;  // beside the camera (0.4, 0.7, 3)
    in_front.position[1] = 2.0f;
    in_front.position[2] = 6.0f;
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &in_front, &light), LC_OK) << log_.errors();
    lc_draw_desc lit = host_draw(zero, count, LC_INDEX_UINT16);
    lit.light = light;
    lit.material.reflectivity = 0.0f;
    lit.material.base_color[0] = lit.material.base_color[1] = lit.material.base_color[2] = 0.8f;
    lit.ambient[0] = lit.ambient[1] = lit.ambient[2] = 0.1f;
    const std::vector<float> lit_floats = render_floats(lit);
    EXPECT_EQ(non_finite(lit_floats), 0u) << "lit: NaN or inf values written";
    size_t unlit = 0;
    for (size_t p = 0; p < mask.size(); ++p)
        unlit += mask[p] && !(lit_floats[p * 4] > 0.8f * 0.1f + 0.1f);  // more than ambient alone, NaN counted
    EXPECT_EQ(unlit, 0u) << "lit: covered pixels no brighter than the ambient term";

    // Per-vertex correction judges the normal in the vertex stage: finite there too.
    lc_probe_desc box{};
    box.cubemap = scene_.cubemap;
    box.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        box.box_min[i] = -4.0f;
        box.box_max[i] = 4.0f;
    }
    lc_probe probe{0};
    ASSERT_EQ(lc_probe_create(ctx_, &box, &probe), LC_OK) << log_.errors();
    lit.material.environment = probe;
    lit.material.reflectivity = 0.5f;
    lit.material.correction = LC_CORRECTION_PER_VERTEX;
    EXPECT_EQ(non_finite(render_floats(lit)), 0u) << "per vertex: NaN or inf values written";
    EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
    EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
}

LC_INSTANTIATE_GL_TEST(HostGeometryZeroNormals);

// ---------------------------------------------------------------------------
// Roughness

constexpr int kRoughFace = 64;  // levels 64 .. 1: seven

// The cube face a direction hits (largest component; GL face order).
int major_face(glm::vec3 d) {
    const glm::vec3 a = glm::abs(d);
    const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    return 2 * axis + (d[axis] < 0.0f);
}

// A seamless bilinear lookup in a cubemap whose faces are one texel each,
// holding `face_colors`: what the last mip level gives. The face hit is
// blended towards the faces across its nearer s and t edges; the corner
// texel, which no face has, is the mean of the three (as Mesa does).
glm::vec3 one_texel_cube_lookup(glm::vec3 d, const std::array<glm::vec3, 6>& face_colors) {
    const int face = major_face(d);
    // cube_texel_direction is linear in (s, t): with size 2, texels 0 and 1
    // are s = -1/2 and +1/2 apart, so their difference is the face's s axis.
    const glm::vec3 s_axis = cube_texel_direction(face, 1, 0, 2) - cube_texel_direction(face, 0, 0, 2);
    const glm::vec3 t_axis = cube_texel_direction(face, 0, 1, 2) - cube_texel_direction(face, 0, 0, 2);
    const glm::vec3 on_face = d / glm::abs(d)[face / 2];
    // Offsets from the texel centre in texels: -1/2 .. 1/2.
    const float u = 0.5f * glm::dot(on_face, s_axis), v = 0.5f * glm::dot(on_face, t_axis);
    const int s_neighbour = major_face(u >= 0.0f ? s_axis : -s_axis);
    const int t_neighbour = major_face(v >= 0.0f ? t_axis : -t_axis);
    const float au = std::abs(u), av = std::abs(v), corner = au * av / 3.0f;
    return ((1 - au) * (1 - av) + corner) * face_colors[face] + (au * (1 - av) + corner) * face_colors[s_neighbour] +
           ((1 - au) * av + corner) * face_colors[t_neighbour];
}

class Roughness : public MaterialTest {
protected:
    void SetUp() override {
        MaterialTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_, kRoughFace), LC_OK) << log_.errors();
        faces_ = direction_cubemap_faces(kRoughFace);
        lc_cubemap_desc cube{};
        for (int f = 0; f < 6; ++f) cube.faces[f] = lc_image{kRoughFace, kRoughFace, faces_[f].data()};
        cube.mips = LC_MIPS_GENERATE;
        cube.label = "mipmapped direction cubemap";
        ASSERT_EQ(lc_cubemap_create(ctx_, &cube, &cubemap_), LC_OK) << log_.errors();
        lc_probe_desc probe{};
        probe.cubemap = cubemap_;
        ASSERT_EQ(lc_probe_create(ctx_, &probe, &probe_), LC_OK) << log_.errors();
        scene_.draw.material.environment = probe_;
        sharp_ = expected_mirror_sphere(scene_, kSize, true, &mask_);
    }

    RgbaImage render_rough(float roughness) {
        lc_draw_desc draw = scene_.draw;
        draw.material.roughness = roughness;
        return render(draw);
    }

    MirrorSphere scene_;
    std::vector<std::vector<uint8_t>> faces_;
    lc_cubemap cubemap_{0};
    lc_probe probe_{0};
    RgbaImage sharp_;  // the mirror's expected image
    std::vector<uint8_t> mask_;
};

TEST_P(Roughness, ZeroIsTheMirrorOneIsTheLastMipLevelHalfIsBetween) {
    const RgbaImage mirror = render_rough(0.0f), half = render_rough(0.5f), full = render_rough(1.0f);
    const ImageError mirror_error = compare_rgb(mirror, sharp_, mask_, kPixelThreshold);
    const ImageError half_error = compare_rgb(half, sharp_, mask_, kPixelThreshold);
    const ImageError full_error = compare_rgb(full, sharp_, mask_, kPixelThreshold);
    std::printf(
        "[ measured ] vs the mirror: roughness 0 %s\n[ measured ] roughness 0.5 %s\n[ measured ] roughness 1 %s\n",
        describe(mirror_error).c_str(), describe(half_error).c_str(), describe(full_error).c_str());
    ASSERT_GT(mirror_error.pixels, kSize * kSize / 4) << "the sphere should cover a good part of the view";
    EXPECT_TRUE(within_thresholds(mirror_error))
        << "roughness 0 must be the mirror: " << describe(mirror_error) << "; images in "
        << write_failure_images(current_test_file_name(), mirror, sharp_);
    // Control: the blurred lookup is nowhere near the mirror.
    EXPECT_GT(full_error.mean, 10 * kMaxMean) << describe(full_error);
    EXPECT_GT(full_error.fraction_over, 0.5) << describe(full_error);
    EXPECT_GT(half_error.mean, mirror_error.mean) << "roughness 0.5 should blur more than 0";
    EXPECT_LT(half_error.mean, full_error.mean) << "roughness 0.5 should blur less than 1";

    // Roughness 1 reads LOD 5.83 of this 7-level chain (GGX's lobe, sigma
    // 0.889 rad): mostly the 1x1 level of each face, that face's average
    // colour blended across edges by the seamless filter (measured largest
    // error 8 with the 17% of the 2x2 level mixed in).
    std::array<glm::vec3, 6> averages{};
    for (int f = 0; f < 6; ++f) {
        for (size_t i = 0; i < faces_[f].size(); i += 4)
            averages[f] += glm::vec3(faces_[f][i], faces_[f][i + 1], faces_[f][i + 2]);
        averages[f] /= float(kRoughFace * kRoughFace);
    }
    int worst = 0;
    size_t worst_pixel = 0;
    for (size_t p = 0; p < mask_.size(); ++p) {
        if (!mask_[p]) continue;
        // The expected mirror image encodes the reflected ray: colour = 0.5 + 0.5 R.
        const glm::vec3 reflected =
            glm::vec3(sharp_.pixels[p * 4], sharp_.pixels[p * 4 + 1], sharp_.pixels[p * 4 + 2]) / 127.5f - 1.0f;
        const glm::vec3 want = one_texel_cube_lookup(reflected, averages);
        for (int c = 0; c < 3; ++c) {
            const int error = int(std::lround(std::abs(float(full.pixels[p * 4 + c]) - want[c])));
            if (error > worst) {
                worst = error;
                worst_pixel = p;
            }
        }
    }
    std::printf("[ measured ] roughness 1 vs the 1x1 level of face averages: largest error %d\n", worst);
    EXPECT_LE(worst, 12) << "at pixel (" << worst_pixel % kSize << ", " << worst_pixel / kSize << ")";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(Roughness, OutOfRangeRoughnessIsRejected) {
    for (float roughness : {1.5f, -0.1f}) {
        lc_draw_desc draw = scene_.draw;
        draw.material.roughness = roughness;
        log_.clear();
        expect_rejected(lc_draw(ctx_, &draw), LC_ERROR_INVALID_ARGUMENT, "roughness is outside [0, 1]");
    }
}

LC_INSTANTIATE_GL_TEST(Roughness);

}  // namespace
}  // namespace lc_test
