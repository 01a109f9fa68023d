// Cubemaps that do not come from memory: files on disk (six faces, a
// horizontal or vertical cross, 8-bit or HDR) through lc_cubemap_load, and
// a GL texture of the host's through lc_cubemap_import. Each must draw the
// mirror sphere exactly as the in-memory cubemap of draw_test.cpp does.
#include <GLES3/gl3.h>
#include <stb/stb_image_write.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "gl/gl_api.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

namespace fs = std::filesystem;
using Faces = std::vector<std::vector<uint8_t>>;
using FacePaths = std::array<std::string, 6>;

constexpr int kFace = 32;  // face size: small files, still a sharp reflection

// The thresholds of draw_test.cpp (InfiniteReflection), in 0-255 units.
constexpr double kMaxMean = 1.0, kMaxP99 = 3.0, kPixelThreshold = 4.0, kMaxFractionOver = 0.002;

bool within_thresholds(const ImageError& e) {
    return e.mean <= kMaxMean && e.p99 <= kMaxP99 && e.fraction_over <= kMaxFractionOver;
}

// The draw_test.cpp check: close to the CPU lookup along the reflected ray,
// and far from the lookup along the unreflected view ray (the control).
void expect_mirror_sphere(const MirrorSphere& scene, const RgbaImage& actual) {
    std::vector<uint8_t> mask, control_mask;
    const RgbaImage expected = expected_mirror_sphere(scene, actual.width, true, &mask);
    const RgbaImage unreflected = expected_mirror_sphere(scene, actual.width, false, &control_mask);
    const ImageError error = compare_rgb(actual, expected, mask, kPixelThreshold);
    const ImageError control = compare_rgb(actual, unreflected, mask, kPixelThreshold);
    std::printf("[ measured ] vs CPU lookup: %s\n", describe(error).c_str());
    ASSERT_GT(error.pixels, actual.width * actual.height / 4) << "the sphere should cover a good part of the view";
    EXPECT_TRUE(within_thresholds(error)) << "against the CPU lookup: " << describe(error) << "; images in "
                                          << write_failure_images(current_test_file_name(), actual, expected);
    EXPECT_GT(control.mean, 10 * kMaxMean) << "control, unreflected ray: " << describe(control);
    EXPECT_GT(control.fraction_over, 0.5) << "control, unreflected ray: " << describe(control);
}

// Draws scene.draw with its environment replaced by a probe of `cubemap`.
RgbaImage draw_reflecting(lc_context* ctx, lc_platform* platform, MirrorSphere scene, lc_cubemap cubemap,
                          const LogCapture& log) {
    lc_probe_desc probe_desc{};
    probe_desc.cubemap = cubemap;
    probe_desc.proxy = LC_PROXY_INFINITE;
    lc_probe probe{0};
    EXPECT_EQ(lc_probe_create(ctx, &probe_desc, &probe), LC_OK) << log.errors();
    scene.draw.material.environment = probe;
    lc_platform_clear(platform, 0, 0, 0, 1);
    EXPECT_EQ(lc_draw(ctx, &scene.draw), LC_OK) << log.errors();
    const uint32_t size = lc_platform_width(platform);
    RgbaImage image{size, size, std::vector<uint8_t>(size_t(size) * size * 4)};
    EXPECT_TRUE(lc_platform_read_rgba8(platform, image.pixels.data()));
    EXPECT_EQ(lc_probe_destroy(ctx, probe), LC_OK);
    return image;
}

// Common set-up of the file and import tests: a context, the mirror sphere
// (whose own cubemap is lc_cubemap_create of direction_cubemap_faces(kFace),
// the in-memory reference) and a fresh folder for this test's files.
class CubemapSourceTest : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_, kFace), LC_OK) << log_.errors();
        faces_ = direction_cubemap_faces(kFace);
        folder_ = fs::path(LC_TEST_OUTPUT_DIR) / "cubemap_files" / current_test_file_name();
        fs::remove_all(folder_);
        fs::create_directories(folder_);
        log_.clear();
    }

    RgbaImage draw_with(lc_cubemap cubemap) { return draw_reflecting(ctx_, platform_, scene_, cubemap, log_); }

    std::string path(const std::string& name) const { return (folder_ / name).string(); }

    // As GlTest's, and nothing was created: out stays {0}.
    void expect_rejected(lc_result result, lc_result expected, const lc_cubemap& out,
                         std::initializer_list<std::string> words) {
        EXPECT_EQ(out.id, 0u) << "out must stay {0} on failure";
        GlTest::expect_rejected(result, expected, words);
    }

    MirrorSphere scene_;
    Faces faces_;
    fs::path folder_;
};

void write_png(const std::string& path, int width, int height, const uint8_t* rgba) {
    ASSERT_NE(stbi_write_png(path.c_str(), width, height, 4, rgba, width * 4), 0) << path;
}

// The faces as <prefix>0.png .. <prefix>5.png, in lc_cube_face order.
FacePaths write_face_pngs(const fs::path& folder, const Faces& faces, int size, const std::string& prefix = "face") {
    FacePaths paths;
    for (int f = 0; f < 6; ++f) {
        paths[f] = (folder / (prefix + std::to_string(f) + ".png")).string();
        write_png(paths[f], size, size, faces[f].data());
    }
    return paths;
}

// Face f of the direction cubemap as float RGB, times `scale`: unquantized,
// so it tests the HDR path rather than 8-bit rounding.
std::vector<float> direction_face_rgb(int f, int size, float scale) {
    std::vector<float> rgb(size_t(size) * size * 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec3 c = scale * direction_color(cube_texel_direction(f, x, y, size));
            for (int i = 0; i < 3; ++i) rgb[(size_t(y) * size + x) * 3 + i] = c[i];
        }
    return rgb;
}

FacePaths write_face_hdrs(const fs::path& folder, int size, float scale) {
    FacePaths paths;
    for (int f = 0; f < 6; ++f) {
        paths[f] = (folder / ("face" + std::to_string(f) + ".hdr")).string();
        const std::vector<float> rgb = direction_face_rgb(f, size, scale);
        EXPECT_NE(stbi_write_hdr(paths[f].c_str(), size, size, 3, rgb.data()), 0) << paths[f];
    }
    return paths;
}

// Where each face sits in a cross, in cells, as localcube.h draws the layouts.
struct Cell {
    int col, row;
    bool rotated;  // turned 180 degrees
};
const Cell kHorizontalCells[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                  {1, 2, false}, {1, 1, false}, {3, 1, false}};
const Cell kVerticalCells[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                {1, 2, false}, {1, 1, false}, {1, 3, true}};

// Pastes the six faces into a cols x rows cross (empty cells black), with
// faces[f] at cells[f].
std::vector<uint8_t> assemble_cross(const Faces& faces, int size, const Cell cells[6], int cols, int rows) {
    const int width = cols * size;
    std::vector<uint8_t> image(size_t(width) * rows * size * 4, 0);
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const int sx = cells[f].rotated ? size - 1 - x : x, sy = cells[f].rotated ? size - 1 - y : y;
                const uint8_t* from = &faces[f][(size_t(sy) * size + sx) * 4];
                uint8_t* to = &image[(size_t(cells[f].row * size + y) * width + cells[f].col * size + x) * 4];
                std::copy(from, from + 4, to);
            }
    return image;
}

lc_result load_six(lc_context* ctx, const FacePaths& paths, lc_cubemap* out) {
    lc_cubemap_file_desc desc{};
    desc.layout = LC_LAYOUT_SIX_FILES;
    for (int f = 0; f < 6; ++f) desc.face_paths[f] = paths[f].c_str();
    return lc_cubemap_load(ctx, &desc, out);
}

lc_result load_cross(lc_context* ctx, lc_cubemap_layout layout, const std::string& path, lc_cubemap* out) {
    lc_cubemap_file_desc desc{};
    desc.layout = layout;
    desc.cross_path = path.c_str();
    return lc_cubemap_load(ctx, &desc, out);
}

class CubemapFiles : public CubemapSourceTest {};

TEST_P(CubemapFiles, SixPngFacesDrawLikeTheSameFacesFromMemory) {
    lc_cubemap loaded{0};
    ASSERT_EQ(load_six(ctx_, write_face_pngs(folder_, faces_, kFace), &loaded), LC_OK) << log_.errors();
    const RgbaImage from_files = draw_with(loaded);
    expect_mirror_sphere(scene_, from_files);
    const RgbaImage from_memory = draw_with(scene_.cubemap);
    EXPECT_EQ(differing_pixels(from_files, from_memory), 0u) << "the loaded cubemap must equal lc_cubemap_create's";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(CubemapFiles, CrossLayoutsDrawLikeSixFiles) {
    lc_cubemap six{0}, horizontal{0}, vertical{0}, swapped{0};
    ASSERT_EQ(load_six(ctx_, write_face_pngs(folder_, faces_, kFace), &six), LC_OK) << log_.errors();
    const RgbaImage reference = draw_with(six);

    const std::string horizontal_path = path("horizontal.png"), vertical_path = path("vertical.png");
    write_png(horizontal_path, 4 * kFace, 3 * kFace, assemble_cross(faces_, kFace, kHorizontalCells, 4, 3).data());
    write_png(vertical_path, 3 * kFace, 4 * kFace, assemble_cross(faces_, kFace, kVerticalCells, 3, 4).data());
    ASSERT_EQ(load_cross(ctx_, LC_LAYOUT_HORIZONTAL_CROSS, horizontal_path, &horizontal), LC_OK) << log_.errors();
    ASSERT_EQ(load_cross(ctx_, LC_LAYOUT_VERTICAL_CROSS, vertical_path, &vertical), LC_OK) << log_.errors();
    EXPECT_EQ(differing_pixels(draw_with(horizontal), reference), 0u) << "horizontal cross";
    EXPECT_EQ(differing_pixels(draw_with(vertical), reference), 0u) << "vertical cross (-Z turned 180 degrees)";

    // Control: +X and -X in each other's cells. A loader that ignored the
    // cell positions would pass the checks above; this must not.
    Cell swapped_cells[6];
    std::copy(kHorizontalCells, kHorizontalCells + 6, swapped_cells);
    std::swap(swapped_cells[LC_FACE_POSITIVE_X], swapped_cells[LC_FACE_NEGATIVE_X]);
    const std::string swapped_path = path("swapped.png");
    write_png(swapped_path, 4 * kFace, 3 * kFace, assemble_cross(faces_, kFace, swapped_cells, 4, 3).data());
    ASSERT_EQ(load_cross(ctx_, LC_LAYOUT_HORIZONTAL_CROSS, swapped_path, &swapped), LC_OK) << log_.errors();
    const RgbaImage wrong = draw_with(swapped);
    EXPECT_GT(differing_pixels(wrong, reference), reference.pixels.size() / 4 / 10) << "control: swapped cells";
    std::vector<uint8_t> mask;
    const ImageError control =
        compare_rgb(wrong, expected_mirror_sphere(scene_, kSize, true, &mask), mask, kPixelThreshold);
    std::printf("[ measured ] control, +X and -X swapped: %s\n", describe(control).c_str());
    EXPECT_GT(control.mean, 5 * kMaxMean) << "control: " << describe(control);
    EXPECT_GT(control.fraction_over, 0.2) << "control: " << describe(control);
}

TEST_P(CubemapFiles, HdrFacesLoadAsHalfFloatKeepingValuesAboveOne) {
    // Texels hold twice the direction colour (up to 2.0) and the material
    // takes half of the reflection: only a float cubemap gives back the
    // direction colours; an 8-bit one would clamp everything above 1.
    lc_cubemap loaded{0};
    ASSERT_EQ(load_six(ctx_, write_face_hdrs(folder_, kFace, 2.0f), &loaded), LC_OK) << log_.errors();
    scene_.draw.material.reflectivity = 0.5f;
    expect_mirror_sphere(scene_, draw_with(loaded));
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(CubemapFiles, BadFilesAreRejectedNamingTheFileAndTheFault) {
    const FacePaths good = write_face_pngs(folder_, faces_, kFace);
    lc_cubemap out{777};

    FacePaths paths = good;
    paths[1] = path("missing.png");
    expect_rejected(load_six(ctx_, paths, &out), LC_ERROR_IO, out, {paths[1], "cannot open"});

    paths = good;
    paths[2] = path("x.png");
    std::ofstream(paths[2]) << "this is text, not a PNG\n";
    out = {777};
    expect_rejected(load_six(ctx_, paths, &out), LC_ERROR_IO, out, {paths[2], "not a readable image"});

    paths = good;
    paths[3] = path("wide.png");
    const std::vector<uint8_t> wide(size_t(kFace) * (kFace / 2) * 4, 200);
    write_png(paths[3], kFace, kFace / 2, wide.data());
    out = {777};
    expect_rejected(load_six(ctx_, paths, &out), LC_ERROR_INVALID_ARGUMENT, out, {paths[3], "32x16", "must be square"});

    paths = good;
    paths[4] = write_face_pngs(folder_, direction_cubemap_faces(kFace / 2), kFace / 2, "small")[4];
    out = {777};
    expect_rejected(load_six(ctx_, paths, &out), LC_ERROR_INVALID_ARGUMENT, out,
                    {paths[4], "16x16", "match the first in size"});

    paths = good;
    paths[5] = write_face_hdrs(folder_, kFace, 1.0f)[5];
    out = {777};
    expect_rejected(load_six(ctx_, paths, &out), LC_ERROR_INVALID_ARGUMENT, out, {paths[5], "HDR", "kind"});

    lc_cubemap_file_desc desc{};
    for (int f = 0; f < 6; ++f) desc.face_paths[f] = good[f].c_str();
    desc.face_paths[3] = nullptr;
    out = {777};
    expect_rejected(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out, {"face_paths[3]", "is NULL"});

    // A square image is 4x4 cells: neither cross.
    const std::string square_path = path("square.png");
    const std::vector<uint8_t> square(size_t(4 * kFace) * 4 * kFace * 4, 90);
    write_png(square_path, 4 * kFace, 4 * kFace, square.data());
    out = {777};
    expect_rejected(load_cross(ctx_, LC_LAYOUT_HORIZONTAL_CROSS, square_path, &out), LC_ERROR_INVALID_ARGUMENT, out,
                    {square_path, "128x128", "4 by 3"});
    out = {777};
    expect_rejected(load_cross(ctx_, LC_LAYOUT_VERTICAL_CROSS, square_path, &out), LC_ERROR_INVALID_ARGUMENT, out,
                    {square_path, "3 by 4"});

    out = {777};
    expect_rejected(lc_cubemap_load(ctx_, nullptr, &out), LC_ERROR_INVALID_ARGUMENT, out, {"desc is NULL"});

    // None of it disturbed what was there, and the good files still load.
    ASSERT_EQ(load_six(ctx_, good, &out), LC_OK) << log_.errors();
    expect_mirror_sphere(scene_, draw_with(out));
}

LC_INSTANTIATE_GL_TEST(CubemapFiles);

// A host cubemap texture made with the test's own GL calls.
class CubemapImport : public CubemapSourceTest {
protected:
    void SetUp() override {
        CubemapSourceTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        load_gl();
    }

    void load_gl() {
        const char* missing = nullptr;
        ASSERT_TRUE(lc::detail::load_gl_api(lc_platform_get_proc_address, platform_, &gl_, &missing)) << missing;
    }

    // A complete, single-level cubemap holding faces_, as a host would make it.
    GLuint make_host_cubemap() {
        GLuint texture = 0;
        gl_.GenTextures(1, &texture);
        gl_.ActiveTexture(GL_TEXTURE0);
        gl_.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
        for (int f = 0; f < 6; ++f)
            gl_.TexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, GL_RGBA8, kFace, kFace, 0, GL_RGBA,
                           GL_UNSIGNED_BYTE, faces_[f].data());
        // The default minification filter wants mips; one level needs LINEAR.
        gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            gl_.TexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
        gl_.BindTexture(GL_TEXTURE_CUBE_MAP, 0);
        EXPECT_EQ(gl_.GetError(), GLenum(GL_NO_ERROR));
        return texture;
    }

    lc_result import(GLuint texture, lc_cubemap* out) {
        lc_cubemap_import_desc desc{};
        desc.gl_texture = texture;
        desc.size = kFace;
        desc.label = "host cubemap";
        return lc_cubemap_import(ctx_, &desc, out);
    }

    lc::detail::GlApi gl_;
};

TEST_P(CubemapImport, HostTextureDrawsAndOutlivesItsHandle) {
    const GLuint texture = make_host_cubemap();
    lc_cubemap imported{0};
    ASSERT_EQ(import(texture, &imported), LC_OK) << log_.errors();
    uint32_t name = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, imported, &name), LC_OK);
    EXPECT_EQ(name, texture);
    const RgbaImage first = draw_with(imported);
    expect_mirror_sphere(scene_, first);
    EXPECT_EQ(differing_pixels(first, draw_with(scene_.cubemap)), 0u) << "same faces as the in-memory cubemap";

    // The module never deletes a host texture: a new import of the same name
    // after destroying the handle still draws the faces (a deleted name
    // would be an empty texture, sampling black).
    ASSERT_EQ(lc_cubemap_destroy(ctx_, imported), LC_OK);
    lc_cubemap again{0};
    ASSERT_EQ(import(texture, &again), LC_OK) << log_.errors();
    EXPECT_EQ(differing_pixels(draw_with(again), first), 0u) << "the host's texture was deleted or changed";
    EXPECT_EQ(lc_cubemap_destroy(ctx_, again), LC_OK);
    gl_.DeleteTextures(1, &texture);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(CubemapImport, BadImportsAreRejected) {
    const GLuint texture = make_host_cubemap();
    lc_cubemap_import_desc desc{};
    desc.gl_texture = texture;
    desc.size = kFace;
    lc_cubemap out{777};

    desc.gl_texture = 0;
    expect_rejected(lc_cubemap_import(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out, {"texture 0"});
    desc.gl_texture = texture;
    desc.size = 0;
    out = {777};
    expect_rejected(lc_cubemap_import(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out, {"size 0"});
    // 32 has levels 32, 16, 8, 4, 2, 1: six, not seven.
    desc.size = kFace;
    desc.mip_levels = 7;
    out = {777};
    expect_rejected(lc_cubemap_import(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out, {"7 levels"});
    desc.mip_levels = 6;
    ASSERT_EQ(lc_cubemap_import(ctx_, &desc, &out), LC_OK) << "a full chain is allowed: " << log_.errors();

    // The module's own cubemap cannot be pointed at a host texture.
    EXPECT_EQ(lc_cubemap_set_import(ctx_, scene_.cubemap, texture), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
    EXPECT_NE(log_.errors().find("not imported"), std::string::npos) << log_.errors();
    log_.clear();
    EXPECT_EQ(lc_cubemap_set_import(ctx_, out, 0), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_NE(log_.errors().find("gl_texture is 0"), std::string::npos) << log_.errors();
    gl_.DeleteTextures(1, &texture);
}

TEST_P(CubemapImport, AfterContextLossDrawsFailUntilTheHostSetsTheTextureAgain) {
    lc_cubemap imported{0};
    ASSERT_EQ(import(make_host_cubemap(), &imported), LC_OK) << log_.errors();
    const RgbaImage before = draw_with(imported);

    // The GL context really goes, taking the host's texture with it.
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    ASSERT_TRUE(replace_platform());
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    uint32_t name = 1;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, imported, &name), LC_OK);
    EXPECT_EQ(name, 0u) << "an imported cubemap has no texture until the host sets one";

    // Drawing with it fails and says what to do; the module's own objects are back.
    lc_probe_desc probe_desc{};
    probe_desc.cubemap = imported;
    lc_probe probe{0};
    ASSERT_EQ(lc_probe_create(ctx_, &probe_desc, &probe), LC_OK) << log_.errors();
    lc_draw_desc draw = scene_.draw;
    draw.material.environment = probe;
    log_.clear();
    EXPECT_EQ(lc_draw(ctx_, &draw), LC_ERROR_CONTEXT_LOST);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
    EXPECT_NE(log_.errors().find("lc_cubemap_set_import"), std::string::npos) << log_.errors();
    log_.clear();
    expect_mirror_sphere(scene_, draw_with(scene_.cubemap));

    load_gl();  // the new context's entry points
    const GLuint recreated = make_host_cubemap();
    ASSERT_EQ(lc_cubemap_set_import(ctx_, imported, recreated), LC_OK) << log_.errors();
    const RgbaImage after = draw_with(imported);
    expect_mirror_sphere(scene_, after);
    EXPECT_EQ(differing_pixels(after, before), 0u) << "the same faces must draw the same after the loss";
    EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
    gl_.DeleteTextures(1, &recreated);
}

LC_INSTANTIATE_GL_TEST(CubemapImport);

}  // namespace
}  // namespace lc_test
