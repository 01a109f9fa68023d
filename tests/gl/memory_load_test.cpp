// Loads from memory: lc_cubemap_load_ktx and lc_cubemap_load given a file's
// bytes instead of its path. Each must give the cubemap the path load of the
// same bytes gives, texel for texel, keep nothing of the host's buffer, and
// refuse truncated buffers and bad path/data fields with its documented
// result and one log line, creating nothing and losing nothing.
#include <stb/stb_image_write.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "api/register_cubemap.h"
#include "support/gl_fixture.h"
#include "support/images.h"

namespace lc_test {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

constexpr int kFace = 16;

Bytes read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void append_bytes(void* context, void* data, int size) {
    Bytes& out = *static_cast<Bytes*>(context);
    out.insert(out.end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

Bytes png_bytes(int width, int height, const uint8_t* rgba) {
    Bytes out;
    EXPECT_NE(stbi_write_png_to_func(append_bytes, &out, width, height, 4, rgba, width * 4), 0);
    return out;
}

// The direction faces as an HDR file: values up to 2, so a float path is
// needed to keep them.
Bytes hdr_bytes(int face, int size) {
    const std::vector<Bytes> faces = direction_cubemap_faces(size);
    std::vector<float> rgb(size_t(size) * size * 3);
    for (size_t t = 0; t < rgb.size() / 3; ++t)
        for (int c = 0; c < 3; ++c) rgb[3 * t + c] = 2.0f * faces[size_t(face)][4 * t + c] / 255.0f;
    Bytes out;
    EXPECT_NE(stbi_write_hdr_to_func(append_bytes, &out, size, size, 3, rgb.data()), 0);
    return out;
}

Bytes jpeg_bytes(int width, int height, const uint8_t* rgba) {
    Bytes out;
    EXPECT_NE(stbi_write_jpg_to_func(append_bytes, &out, width, height, 4, rgba, 90), 0);
    return out;
}

// The direction faces in a horizontal cross (4 by 3 cells; the rest black).
Bytes horizontal_cross_rgba(int size) {
    const std::vector<Bytes> faces = direction_cubemap_faces(size);
    const int cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    const int width = 4 * size;
    Bytes image(size_t(width) * 3 * size * 4, 0);
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < size; ++y)
            std::memcpy(&image[(size_t(cells[f][1] * size + y) * width + cells[f][0] * size) * 4],
                        &faces[size_t(f)][size_t(y) * size * 4], size_t(size) * 4);
    return image;
}

class MemoryLoad : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        folder_ = fs::path(LC_TEST_OUTPUT_DIR) / "memory_load" / current_test_file_name();
        fs::remove_all(folder_);
        fs::create_directories(folder_);
        // Something registered before, that no failed load may disturb.
        lc_cubemap_desc desc{};
        const std::vector<Bytes> faces = direction_cubemap_faces(kFace);
        for (int f = 0; f < 6; ++f) desc.faces[f] = lc_image{kFace, kFace, faces[size_t(f)].data()};
        desc.mips = LC_MIPS_GENERATE;
        ASSERT_EQ(lc_cubemap_create(ctx_, &desc, &existing_), LC_OK) << log_.errors();
        log_.clear();
    }

    // Writes `bytes` as the file `name` in this test's folder; its path.
    std::string write(const std::string& name, const Bytes& bytes) {
        const std::string path = (folder_ / name).string();
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        return path;
    }

    // The module's CPU copy of a cubemap: what it uploaded, every level.
    const lc::detail::Cubemap& cpu_copy(lc_cubemap cubemap) const {
        const lc::detail::Cubemap* c = ctx_->cubemaps.get(cubemap.id);
        EXPECT_NE(c, nullptr);
        return *c;
    }

    // Empty when a and b hold the same texels, else what differs.
    std::string difference(lc_cubemap a, lc_cubemap b) const {
        const lc::detail::Cubemap &x = cpu_copy(a), &y = cpu_copy(b);
        if (x.size != y.size || x.format != y.format || x.mip_levels != y.mip_levels) return "size, format or levels";
        for (int f = 0; f < 6; ++f)
            for (uint32_t level = 0; level < x.mip_levels; ++level)
                if (x.faces[f][level] != y.faces[f][level])
                    return "face " + std::to_string(f) + " level " + std::to_string(level);
        return "";
    }

    lc_result load_ktx_data(const Bytes& bytes, size_t size, lc_cubemap* out) {
        lc_ktx_load_desc desc{};
        desc.data = bytes.data();
        desc.size = size;
        return lc_cubemap_load_ktx(ctx_, &desc, out);
    }

    // `result` must be `expected` with one log line holding `words`, out
    // {0}, no cubemap created, and the one made in SetUp intact.
    void expect_refused(lc_result result, lc_result expected, const lc_cubemap& out,
                        std::initializer_list<std::string> words) {
        EXPECT_EQ(out.id, 0u) << "out must be {0} on failure";
        EXPECT_EQ(ctx_->cubemaps.live_count(), 1u) << "nothing may be created, nothing lost";
        EXPECT_EQ(cpu_copy(existing_).mip_levels, 5u);
        expect_rejected(result, expected, words);
    }

    lc_cubemap existing_{0};
    fs::path folder_;
};

// A KTX file with a full chain, saved by the module: its bytes and its path.
TEST_P(MemoryLoad, KtxFromMemoryEqualsThePathLoadOfTheSameBytes) {
    const std::string path = (folder_ / "probe.ktx").string();
    lc_ktx_save_desc save{};
    save.path = path.c_str();
    ASSERT_EQ(lc_cubemap_save_ktx(ctx_, existing_, &save), LC_OK) << log_.errors();
    Bytes bytes = read_file(path);
    ASSERT_GT(bytes.size(), 64u);

    lc_cubemap from_path{0}, from_data{0};
    lc_ktx_load_desc desc{};
    desc.path = path.c_str();
    ASSERT_EQ(lc_cubemap_load_ktx(ctx_, &desc, &from_path), LC_OK) << log_.errors();
    ASSERT_EQ(load_ktx_data(bytes, bytes.size(), &from_data), LC_OK) << log_.errors();
    // The buffer is the host's again once the call returns: nothing of it is kept.
    std::fill(bytes.begin(), bytes.end(), uint8_t(0xEE));
    EXPECT_EQ(difference(from_data, from_path), "") << "the memory load must equal the path load";
    EXPECT_EQ(cpu_copy(from_data).mip_levels, 5u);
    EXPECT_EQ(cpu_copy(from_data).label, "KTX data");

    // Control: one texel changed in the buffer, and the comparison sees it.
    Bytes changed = read_file(path);
    changed[64 + 4 + 40] ^= 0x40;  // level 0, +X, texel 10
    lc_cubemap from_changed{0};
    ASSERT_EQ(load_ktx_data(changed, changed.size(), &from_changed), LC_OK) << log_.errors();
    EXPECT_EQ(difference(from_changed, from_path), "face 0 level 0") << "control: a changed texel";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(MemoryLoad, TruncatedKtxBuffersAreRefused) {
    const std::string path = (folder_ / "probe.ktx").string();
    lc_ktx_save_desc save{};
    save.path = path.c_str();
    ASSERT_EQ(lc_cubemap_save_ktx(ctx_, existing_, &save), LC_OK) << log_.errors();
    const Bytes bytes = read_file(path);
    // Inside the header, at its end, inside level 0's imageSize, mid-level, one byte short.
    for (size_t length : {size_t(1), size_t(40), size_t(64), size_t(66), bytes.size() / 2, bytes.size() - 1}) {
        SCOPED_TRACE(length);
        lc_cubemap out{777};
        expect_refused(load_ktx_data(bytes, length, &out), LC_ERROR_IO, out,
                       {"lc_cubemap_load_ktx", "data (" + std::to_string(length) + " bytes)", "truncated"});
    }
    lc_cubemap out{0};
    EXPECT_EQ(load_ktx_data(bytes, bytes.size(), &out), LC_OK) << "the whole buffer loads: " << log_.errors();
}

TEST_P(MemoryLoad, KtxPathAndDataFieldsAreChecked) {
    const Bytes bytes(100, 0);
    const std::string path = write("any.ktx", bytes);
    lc_cubemap out{777};
    lc_ktx_load_desc desc{};
    desc.path = path.c_str();
    desc.data = bytes.data();
    desc.size = bytes.size();
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"desc->path and desc->data are both set"});
    desc = {};
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"desc->path is NULL and so is desc->data"});
    desc.data = bytes.data();
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"desc->data is set but desc->size is 0"});
    desc.data = nullptr;
    desc.path = path.c_str();
    desc.size = 5;
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"desc->size is 5 but desc->data is NULL"});
    // Bytes that are not KTX: what the path load says of the same file.
    desc = {};
    desc.data = bytes.data();
    desc.size = bytes.size();
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"data (100 bytes)", "not a KTX 1.1 file"});
    desc = {};
    desc.path = path.c_str();
    expect_refused(lc_cubemap_load_ktx(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {path, "not a KTX 1.1 file"});
}

// Six faces in three encodings and a cross: each from memory equals the
// path load of the same file, and faces may mix paths and data.
TEST_P(MemoryLoad, ImagesFromMemoryEqualThePathLoadOfTheSameBytes) {
    const std::vector<Bytes> faces = direction_cubemap_faces(kFace);
    struct Encoding {
        const char* name;
        std::vector<Bytes> files;
        lc_pixel_format format;
    } encodings[3] = {{"png", {}, LC_FORMAT_RGBA8}, {"jpg", {}, LC_FORMAT_RGBA8}, {"hdr", {}, LC_FORMAT_RGBA16F}};
    for (int f = 0; f < 6; ++f) {
        encodings[0].files.push_back(png_bytes(kFace, kFace, faces[size_t(f)].data()));
        encodings[1].files.push_back(jpeg_bytes(kFace, kFace, faces[size_t(f)].data()));
        encodings[2].files.push_back(hdr_bytes(f, kFace));
    }
    for (const Encoding& e : encodings) {
        SCOPED_TRACE(e.name);
        std::string paths[6];
        lc_cubemap_file_desc by_path{}, by_data{}, mixed{};
        for (int f = 0; f < 6; ++f) {
            paths[f] = write("face" + std::to_string(f) + "." + e.name, e.files[size_t(f)]);
            by_path.face_paths[f] = paths[f].c_str();
            by_data.face_data[f] = e.files[size_t(f)].data();
            by_data.face_sizes[f] = e.files[size_t(f)].size();
            if (f % 2) {
                mixed.face_paths[f] = paths[f].c_str();
            } else {
                mixed.face_data[f] = by_data.face_data[f];
                mixed.face_sizes[f] = by_data.face_sizes[f];
            }
        }
        lc_cubemap from_path{0}, from_data{0}, from_mixed{0};
        ASSERT_EQ(lc_cubemap_load(ctx_, &by_path, &from_path), LC_OK) << log_.errors();
        ASSERT_EQ(lc_cubemap_load(ctx_, &by_data, &from_data), LC_OK) << log_.errors();
        ASSERT_EQ(lc_cubemap_load(ctx_, &mixed, &from_mixed), LC_OK) << log_.errors();
        EXPECT_EQ(cpu_copy(from_data).format, e.format);
        EXPECT_EQ(difference(from_data, from_path), "");
        EXPECT_EQ(difference(from_mixed, from_path), "");
        EXPECT_EQ(cpu_copy(from_data).label, "cubemap");
    }

    // A horizontal cross, then the control: the same cross with one texel
    // changed must not compare equal.
    Bytes cross = horizontal_cross_rgba(kFace);
    const Bytes cross_png = png_bytes(4 * kFace, 3 * kFace, cross.data());
    const std::string cross_path = write("cross.png", cross_png);
    lc_cubemap_file_desc desc{};
    desc.layout = LC_LAYOUT_HORIZONTAL_CROSS;
    desc.cross_path = cross_path.c_str();
    lc_cubemap from_path{0}, from_data{0}, from_changed{0};
    ASSERT_EQ(lc_cubemap_load(ctx_, &desc, &from_path), LC_OK) << log_.errors();
    desc.cross_path = nullptr;
    desc.cross_data = cross_png.data();
    desc.cross_size = cross_png.size();
    ASSERT_EQ(lc_cubemap_load(ctx_, &desc, &from_data), LC_OK) << log_.errors();
    EXPECT_EQ(difference(from_data, from_path), "");
    cross[(size_t(kFace) * 4 * kFace + 2 * kFace) * 4] ^= 0x40;  // +X's first texel
    const Bytes changed_png = png_bytes(4 * kFace, 3 * kFace, cross.data());
    desc.cross_data = changed_png.data();
    desc.cross_size = changed_png.size();
    ASSERT_EQ(lc_cubemap_load(ctx_, &desc, &from_changed), LC_OK) << log_.errors();
    EXPECT_EQ(difference(from_changed, from_path), "face 0 level 0") << "control: a changed texel";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

TEST_P(MemoryLoad, TruncatedImageBuffersAreRefused) {
    const std::vector<Bytes> faces = direction_cubemap_faces(kFace);
    const Bytes png = png_bytes(kFace, kFace, faces[2].data());
    lc_cubemap_file_desc desc{};
    for (int f = 0; f < 6; ++f) {
        desc.face_data[f] = png.data();
        desc.face_sizes[f] = png.size();
    }
    // The signature, inside IHDR, just after it, inside the pixel data, without IEND.
    for (size_t length : {size_t(4), size_t(20), size_t(33), png.size() / 2, png.size() - 12}) {
        SCOPED_TRACE(length);
        desc.face_sizes[2] = length;
        lc_cubemap out{777};
        expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_IO, out,
                       {"face +Y face_data[2] (" + std::to_string(length) + " bytes)", "not a readable image"});
    }
    desc.face_sizes[2] = png.size();
    lc_cubemap out{0};
    EXPECT_EQ(lc_cubemap_load(ctx_, &desc, &out), LC_OK) << "the whole buffer loads: " << log_.errors();
}

TEST_P(MemoryLoad, ImagePathAndDataFieldsAreChecked) {
    const std::vector<Bytes> faces = direction_cubemap_faces(kFace);
    const Bytes png = png_bytes(kFace, kFace, faces[0].data());
    const std::string path = write("face.png", png);
    lc_cubemap_file_desc good{};
    for (int f = 0; f < 6; ++f) {
        good.face_data[f] = png.data();
        good.face_sizes[f] = png.size();
    }
    lc_cubemap out{777};

    lc_cubemap_file_desc desc = good;
    desc.face_paths[2] = path.c_str();
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"face_paths[2] and face_data[2] are both set"});
    desc = good;
    desc.face_data[3] = nullptr;
    desc.face_sizes[3] = 0;
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"face_paths[3] (-Y) is NULL and so is face_data[3]"});
    desc = good;
    desc.face_sizes[1] = 0;
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"face_data[1] is set but face_sizes[1] is 0"});
    desc = good;
    desc.face_data[5] = nullptr;
    desc.face_paths[5] = path.c_str();
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"face_sizes[5] is " + std::to_string(png.size()) + " but face_data[5] is NULL"});

    lc_cubemap_file_desc cross{};
    cross.layout = LC_LAYOUT_VERTICAL_CROSS;
    expect_refused(lc_cubemap_load(ctx_, &cross, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"cross_path (the cross) is NULL and so is cross_data"});
    cross.cross_path = path.c_str();
    cross.cross_data = png.data();
    cross.cross_size = png.size();
    expect_refused(lc_cubemap_load(ctx_, &cross, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"cross_path and cross_data are both set"});
    cross.cross_path = nullptr;
    cross.cross_size = 0;
    expect_refused(lc_cubemap_load(ctx_, &cross, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"cross_data is set but cross_size is 0"});

    // Bytes that are not an image: LC_ERROR_IO with stb_image's reason, as
    // the path load of the same bytes.
    const Bytes text = {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
    desc = good;
    desc.face_data[4] = text.data();
    desc.face_sizes[4] = text.size();
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_IO, out,
                   {"face +Z face_data[4] (12 bytes)", "not a readable image (unknown image type)"});
    const std::string text_path = write("text.png", text);
    desc = good;
    desc.face_data[4] = nullptr;
    desc.face_sizes[4] = 0;
    desc.face_paths[4] = text_path.c_str();
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_IO, out,
                   {text_path, "not a readable image (unknown image type)"});

    // A PNG whose header claims 20000x16 pixels: refused from the header,
    // before stb_image would allocate for it.
    Bytes wide = png;
    const uint8_t big_endian_20000[4] = {0, 0, 0x4E, 0x20};
    std::memcpy(&wide[16], big_endian_20000, 4);  // IHDR width
    desc = good;
    desc.face_data[0] = wide.data();
    expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_INVALID_ARGUMENT, out,
                   {"face_data[0]", "20000x16", "over the 16384x16384"});

    // Every fault above was the only one: the good desc still loads.
    ASSERT_EQ(lc_cubemap_load(ctx_, &good, &out), LC_OK) << log_.errors();
}

// Three faults of stb_image 2.27 (Debian 12's) the image fuzzer found, each
// refused before stb_image runs: on the old code the JPEG wrote past its
// Huffman table, the HDR files hung, the PNG allocated 2 GiB.
TEST_P(MemoryLoad, FilesThatBreakStbImageAreRefusedFirst) {
    // A DHT segment of one table whose 16 code counts add up to 257.
    const Bytes jpeg = {0xFF, 0xD8, 0xFF, 0xC4, 0x00, 0x13, 0x00, 0xFF, 0x02, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    // Run-length scanlines of width 8 whose first count is 0.
    const std::string hdr_text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 8\n";
    Bytes hdr(hdr_text.begin(), hdr_text.end());
    hdr.insert(hdr.end(), {0x02, 0x02, 0x00, 0x08, 0x00});
    // The same, its header ended by a line that starts with a NUL (stb_image's
    // empty line too; the image fuzzer found it).
    Bytes hdr_nul_line(hdr.begin(), hdr.begin() + 34);
    hdr_nul_line.insert(hdr_nul_line.end(), {0x00, 'x', '\n'});
    hdr_nul_line.insert(hdr_nul_line.end(), hdr.begin() + 35, hdr.end());
    // A 4x4 PNG whose IDAT claims 0x7FFFFFF0 bytes and holds 4.
    const std::vector<Bytes> faces = direction_cubemap_faces(4);
    Bytes png = png_bytes(4, 4, faces[0].data());
    png.resize(33);  // signature and IHDR
    png.insert(png.end(), {0x7F, 0xFF, 0xFF, 0xF0, 'I', 'D', 'A', 'T', 1, 2, 3, 4});
    // A 16-bit PGM, a format stb_image decodes (past its buffer, in 2.27)
    // but the module does not take.
    const std::string pgm_text = "P5\n1 1\n65535\n";
    Bytes pgm(pgm_text.begin(), pgm_text.end());
    pgm.insert(pgm.end(), {0x12, 0x34});
    const struct {
        const Bytes& bytes;
        const char* why;
    } cases[] = {{jpeg, "a JPEG Huffman table of 257 codes"},
                 {pgm, "unknown image type"},
                 {hdr, "HDR run-length data with a count of 0"},
                 {hdr_nul_line, "HDR run-length data with a count of 0"},
                 {png, "a PNG chunk of 2147483632 bytes runs past the end"}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.why);
        lc_cubemap_file_desc desc{};
        desc.layout = LC_LAYOUT_HORIZONTAL_CROSS;
        desc.cross_data = c.bytes.data();
        desc.cross_size = c.bytes.size();
        lc_cubemap out{777};
        expect_refused(lc_cubemap_load(ctx_, &desc, &out), LC_ERROR_IO, out,
                       {"cross_data", "not a readable image", c.why});
    }
}

LC_INSTANTIATE_GL_TEST(MemoryLoad);

}  // namespace
}  // namespace lc_test
