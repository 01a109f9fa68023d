// KTX 1.1 files and PNG faces: lc_cubemap_save_ktx, lc_cubemap_load_ktx and
// lc_cubemap_save_png_faces. Round trips must be bit-exact and draw the
// same; ASTC must keep a measured quality per mip level; every malformed
// file must be refused with its documented result and one log line naming
// the file and the fault, creating nothing.
#include <astcenc.h>
#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "api/register_cubemap.h"
#include "math/half.h"
#include "support/gl_fixture.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<uint8_t>;

// Header field offsets (KTX 1.1: a 12-byte identifier, then uint32 fields).
constexpr size_t kEndiannessField = 12, kGlTypeField = 16, kGlInternalFormatField = 28, kPixelWidthField = 36,
                 kPixelHeightField = 40, kPixelDepthField = 44, kArrayElementsField = 48, kFacesField = 52,
                 kLevelsField = 56, kKeyValueField = 60, kHeaderBytes = 64;

uint32_t get_u32(const Bytes& bytes, size_t offset) {
    uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | bytes.at(offset + i);
    return v;
}

void put_u32(Bytes* bytes, size_t offset, uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes->at(offset + i) = uint8_t(value >> (8 * i));
}

Bytes read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_file(const fs::path& path, const Bytes& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

uint32_t mip_count(uint32_t size) {
    uint32_t n = 1;
    for (; size > 1; size >>= 1) ++n;
    return n;
}

// A file's length, worked out from the spec rather than from the writer:
// header, then per level a uint32 imageSize and six faces.
size_t expected_ktx_bytes(uint32_t size, uint32_t levels, uint32_t bytes_per_texel, uint32_t block) {
    size_t total = kHeaderBytes;
    for (uint32_t level = 0; level < levels; ++level) {
        const size_t s = std::max(1u, size >> level);
        const size_t face =
            block ? ((s + block - 1) / block) * ((s + block - 1) / block) * 16 : s * s * bytes_per_texel;
        total += 4 + 6 * face;
    }
    return total;
}

// Six RGBA16F faces: the direction colours at half precision, each texel
// nudged by its own small offset so nearly every bit pattern is distinct.
std::vector<Bytes> direction_faces_half(int size) {
    std::vector<Bytes> faces(6, Bytes(size_t(size) * size * 8));
    for (int f = 0; f < 6; ++f)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const glm::vec3 c = direction_color(cube_texel_direction(f, x, y, size));
                const float texel[4] = {c.x, c.y, c.z, 1.0f - 0.001f * float((x * 7 + y * 3 + f) % 11)};
                for (int i = 0; i < 4; ++i) {
                    const uint16_t h = lc::detail::half_bits(0.95f * texel[i]);
                    std::memcpy(&faces[f][(size_t(y) * size + x) * 8 + 2 * i], &h, 2);
                }
            }
    return faces;
}

// Progress calls, in order.
struct ProgressLog {
    struct Call {
        std::string stage;
        uint32_t done, total;
    };
    std::vector<Call> calls;
    static void callback(const char* stage, uint32_t done, uint32_t total, void* user) {
        static_cast<ProgressLog*>(user)->calls.push_back({stage, done, total});
    }
    std::vector<std::string> stages() const {
        std::vector<std::string> names;
        for (const Call& c : calls)
            if (names.empty() || names.back() != c.stage) names.push_back(c.stage);
        return names;
    }
};

double psnr_rgb(const uint8_t* a, const uint8_t* b, size_t texels) {
    double squared = 0;
    for (size_t t = 0; t < texels; ++t)
        for (int c = 0; c < 3; ++c) {
            const double d = double(a[4 * t + c]) - double(b[4 * t + c]);
            squared += d * d;
        }
    const double mse = squared / double(3 * texels);
    return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

// ASTC blocks back to RGBA8 texels, with astcenc's reference decoder.
class AstcDecoder {
public:
    explicit AstcDecoder(uint32_t block) {
        astcenc_config config;
        EXPECT_EQ(astcenc_config_init(ASTCENC_PRF_LDR, block, block, 1, ASTCENC_PRE_FASTEST,
                                      ASTCENC_FLG_DECOMPRESS_ONLY, &config),
                  ASTCENC_SUCCESS);
        EXPECT_EQ(astcenc_context_alloc(&config, 1, &context_), ASTCENC_SUCCESS);
    }
    ~AstcDecoder() {
        if (context_) astcenc_context_free(context_);
    }
    Bytes decode(const lc::detail::HostBuffer& blocks, uint32_t size) {
        Bytes texels(size_t(size) * size * 4);
        void* slices[1] = {texels.data()};
        astcenc_image image{size, size, 1, ASTCENC_TYPE_U8, slices};
        const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
        EXPECT_EQ(astcenc_decompress_image(context_, blocks.data(), blocks.size(), &image, &identity, 0),
                  ASTCENC_SUCCESS);
        astcenc_decompress_reset(context_);
        return texels;
    }

private:
    astcenc_context* context_ = nullptr;
};

class Ktx : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        ASSERT_EQ(create_mirror_sphere(ctx_, &scene_, 16), LC_OK) << log_.errors();
        folder_ = fs::path(LC_TEST_OUTPUT_DIR) / "ktx" / current_test_file_name();
        fs::remove_all(folder_);
        fs::create_directories(folder_);
        log_.clear();
    }

    std::string path(const std::string& name) const { return (folder_ / name).string(); }

    lc_cubemap create(const std::vector<Bytes>& faces, uint32_t size, lc_pixel_format format, lc_mip_mode mips) {
        lc_cubemap_desc desc{};
        for (int f = 0; f < 6; ++f) desc.faces[f] = lc_image{size, size, faces[f].data()};
        desc.format = format;
        desc.mips = mips;
        desc.label = "source";
        lc_cubemap cubemap{0};
        EXPECT_EQ(lc_cubemap_create(ctx_, &desc, &cubemap), LC_OK) << log_.errors();
        return cubemap;
    }

    lc_cubemap create_direction_rgba8(uint32_t size, lc_mip_mode mips) {
        return create(direction_cubemap_faces(int(size)), size, LC_FORMAT_RGBA8, mips);
    }

    lc_result save(lc_cubemap cubemap, const std::string& file, lc_ktx_encoding encoding = LC_KTX_AS_IS,
                   ProgressLog* progress = nullptr) {
        lc_ktx_save_desc desc{};
        desc.path = file.c_str();
        desc.encoding = encoding;
        if (progress) {
            desc.progress = ProgressLog::callback;
            desc.progress_user = progress;
        }
        return lc_cubemap_save_ktx(ctx_, cubemap, &desc);
    }

    lc_result load(const std::string& file, lc_cubemap* out) {
        lc_ktx_load_desc desc{};
        desc.path = file.c_str();
        return lc_cubemap_load_ktx(ctx_, &desc, out);
    }

    // The module's CPU copy of a cubemap (what it uploaded and would save).
    const lc::detail::Cubemap& cpu_copy(lc_cubemap cubemap) const {
        const lc::detail::Cubemap* c = ctx_->cubemaps.get(cubemap.id);
        EXPECT_NE(c, nullptr);
        return *c;
    }

    // The mirror sphere reflecting `cubemap`, read at the LOD its roughness maps to.
    RgbaImage draw_with(lc_cubemap cubemap, float roughness) {
        lc_probe_desc probe_desc{};
        probe_desc.cubemap = cubemap;
        lc_probe probe{0};
        EXPECT_EQ(lc_probe_create(ctx_, &probe_desc, &probe), LC_OK) << log_.errors();
        lc_draw_desc draw = scene_.draw;
        draw.material.environment = probe;
        draw.material.roughness = roughness;
        lc_platform_clear(platform_, 0, 0, 0, 1);
        EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        EXPECT_EQ(lc_probe_destroy(ctx_, probe), LC_OK);
        return RgbaImage{kSize, kSize, read_rgba8()};
    }

    // `result` must be `expected`, with exactly one error line holding every
    // one of `words`.

    // Loading `bytes` written as `name` fails so, creating no cubemap.
    void expect_file_rejected(const std::string& name, const Bytes& bytes, lc_result expected,
                              std::initializer_list<std::string> words) {
        SCOPED_TRACE(name);
        const std::string file = path(name);
        write_file(file, bytes);
        const uint32_t live = ctx_->cubemaps.live_count();
        lc_cubemap out{777};
        std::vector<std::string> all{file};
        all.insert(all.end(), words);
        const lc_result result = load(file, &out);
        EXPECT_EQ(out.id, 0u) << "out must be {0} on failure";
        EXPECT_EQ(ctx_->cubemaps.live_count(), live) << "nothing may be created";
        EXPECT_EQ(result, expected) << lc_result_string(result) << " instead of " << lc_result_string(expected);
        EXPECT_EQ(log_.count(LC_LOG_ERROR), 1) << log_.errors();
        for (const std::string& word : all)
            EXPECT_NE(log_.errors().find(word), std::string::npos) << "wanted '" << word << "' in: " << log_.errors();
        log_.clear();
    }

    // Save, load, save again: the files must be byte-identical and of the
    // spec's length, and the loaded cubemap must draw exactly as the source.
    void expect_bit_exact_round_trip(lc_cubemap source, uint32_t size, uint32_t levels, uint32_t bytes_per_texel) {
        const std::string first = path("first.ktx"), second = path("second.ktx");
        ASSERT_EQ(save(source, first), LC_OK) << log_.errors();
        const Bytes saved = read_file(first);
        EXPECT_EQ(saved.size(), expected_ktx_bytes(size, levels, bytes_per_texel, 0));
        EXPECT_EQ(get_u32(saved, kLevelsField), levels);
        EXPECT_EQ(get_u32(saved, kFacesField), 6u);
        EXPECT_FALSE(fs::exists(first + ".tmp")) << "the temporary file must be gone";

        lc_cubemap loaded{0};
        ASSERT_EQ(load(first, &loaded), LC_OK) << log_.errors();
        ASSERT_EQ(save(loaded, second), LC_OK) << log_.errors();
        EXPECT_TRUE(read_file(second) == saved) << "save -> load -> save must give the same bytes";

        // With a chain, roughness reads between levels, so every level counts.
        for (float roughness : {0.0f, 0.35f, 0.7f}) {
            if (levels == 1 && roughness > 0) continue;
            EXPECT_TRUE(draw_with(loaded, roughness).pixels == draw_with(source, roughness).pixels)
                << "the loaded cubemap draws differently at roughness " << roughness;
        }
        EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
        EXPECT_EQ(lc_cubemap_destroy(ctx_, loaded), LC_OK);
    }

    MirrorSphere scene_;
    fs::path folder_;
};

TEST_P(Ktx, Rgba8RoundTripIsBitExact) {
    constexpr uint32_t kFace = 32;
    {
        SCOPED_TRACE("one level");
        expect_bit_exact_round_trip(create_direction_rgba8(kFace, LC_MIPS_NONE), kFace, 1, 4);
    }
    {
        SCOPED_TRACE("full chain");
        expect_bit_exact_round_trip(create_direction_rgba8(kFace, LC_MIPS_GENERATE), kFace, mip_count(kFace), 4);
    }
}

TEST_P(Ktx, Rgba16fRoundTripIsBitExact) {
    constexpr uint32_t kFace = 32;
    const std::vector<Bytes> faces = direction_faces_half(kFace);
    {
        SCOPED_TRACE("one level");
        expect_bit_exact_round_trip(create(faces, kFace, LC_FORMAT_RGBA16F, LC_MIPS_NONE), kFace, 1, 8);
    }
    {
        SCOPED_TRACE("full chain");
        expect_bit_exact_round_trip(create(faces, kFace, LC_FORMAT_RGBA16F, LC_MIPS_GENERATE), kFace, mip_count(kFace),
                                    8);
    }
}

TEST_P(Ktx, ZeroMipLevelsInAFileMeansBuildTheChain) {
    // KTX 1.1: numberOfMipmapLevels 0 asks the reader to generate the chain.
    constexpr uint32_t kFace = 16;
    const std::string one_level = path("one_level.ktx"), with_chain = path("chain.ktx");
    ASSERT_EQ(save(create_direction_rgba8(kFace, LC_MIPS_NONE), one_level), LC_OK) << log_.errors();
    ASSERT_EQ(save(create_direction_rgba8(kFace, LC_MIPS_GENERATE), with_chain), LC_OK) << log_.errors();
    Bytes bytes = read_file(one_level);
    put_u32(&bytes, kLevelsField, 0);
    write_file(one_level, bytes);
    lc_cubemap loaded{0};
    ASSERT_EQ(load(one_level, &loaded), LC_OK) << log_.errors();
    const std::string resaved = path("resaved.ktx");
    ASSERT_EQ(save(loaded, resaved), LC_OK) << log_.errors();
    EXPECT_TRUE(read_file(resaved) == read_file(with_chain)) << "the chain must be the one LC_MIPS_GENERATE builds";
}

TEST_P(Ktx, KeyValueDataIsSkipped) {
    // Tools write key/value pairs (KTXorientation, KTXwriter); the reader
    // skips them whole: a uint32 length, key and value, padding to 4.
    const std::string plain = path("plain.ktx"), with_pairs = path("pairs.ktx"), resaved = path("resaved.ktx");
    ASSERT_EQ(save(create_direction_rgba8(8, LC_MIPS_GENERATE), plain), LC_OK) << log_.errors();
    const Bytes original = read_file(plain);
    const std::string pair("KTXwriter\0localcube test\0", 25);
    Bytes data(4 + 28, 0);
    put_u32(&data, 0, uint32_t(pair.size()));
    std::copy(pair.begin(), pair.end(), data.begin() + 4);
    Bytes bytes(original.begin(), original.begin() + kHeaderBytes);
    put_u32(&bytes, kKeyValueField, uint32_t(data.size()));
    bytes.insert(bytes.end(), data.begin(), data.end());
    bytes.insert(bytes.end(), original.begin() + kHeaderBytes, original.end());
    write_file(with_pairs, bytes);
    lc_cubemap loaded{0};
    ASSERT_EQ(load(with_pairs, &loaded), LC_OK) << log_.errors();
    ASSERT_EQ(save(loaded, resaved), LC_OK) << log_.errors();
    EXPECT_TRUE(read_file(resaved) == original) << "the same cubemap, written without the pairs";

    put_u32(&bytes, kKeyValueField, uint32_t(data.size()) - 2);
    expect_file_rejected("unaligned.ktx", bytes, LC_ERROR_INVALID_ARGUMENT,
                         {"bytesOfKeyValueData 30", "multiple of 4"});
}

TEST_P(Ktx, AstcKeepsMeasuredQualityAtEveryMipLevel) {
    constexpr uint32_t kFace = 64;
    const lc_cubemap source = create_direction_rgba8(kFace, LC_MIPS_GENERATE);
    const uint32_t levels = mip_count(kFace);
    const std::string rgba8_path = path("rgba8.ktx");
    ASSERT_EQ(save(source, rgba8_path), LC_OK) << log_.errors();
    const size_t rgba8_bytes = read_file(rgba8_path).size();
    std::printf("[ measured ] %ux%u RGBA8 cubemap, %u levels: %zu bytes\n", kFace, kFace, levels, rgba8_bytes);
    std::vector<uint8_t> mask;
    expected_mirror_sphere(scene_, kSize, true, &mask);

    // Worst face's PSNR (RGB) per level, dB: astcenc 4.2's medium preset
    // measured 49.8 46.1 39.0 32.4 31.0 49.9 exact (4x4) and 37.6 36.7 31.2
    // 29.9 24.1 37.1 exact (8x8), less 2 dB. The 8x8 and 4x4 levels are worst:
    // one block then spans a whole face's colour gradient, which a single
    // endpoint line cannot follow.
    struct Case {
        lc_ktx_encoding encoding;
        uint32_t block;
        double min_psnr[7];
    };
    const Case cases[] = {{LC_KTX_ASTC_4x4, 4, {47.5, 44, 37, 30, 29, 47.5, 60}},
                          {LC_KTX_ASTC_8x8, 8, {35.5, 34.5, 29, 27.5, 22, 35, 60}}};
    for (const Case& c : cases) {
        SCOPED_TRACE("ASTC " + std::to_string(c.block) + "x" + std::to_string(c.block));
        const std::string file = path("astc" + std::to_string(c.block) + ".ktx");
        ASSERT_EQ(save(source, file, c.encoding), LC_OK) << log_.errors();
        const Bytes saved = read_file(file);
        EXPECT_EQ(saved.size(), expected_ktx_bytes(kFace, levels, 0, c.block));
        std::printf("[ measured ] ASTC %ux%u: %zu bytes (%.1f%% of RGBA8)\n", c.block, c.block, saved.size(),
                    100.0 * double(saved.size()) / double(rgba8_bytes));

        lc_cubemap loaded{0};
        ASSERT_EQ(load(file, &loaded), LC_OK) << log_.errors();
        const lc::detail::Cubemap& compressed = cpu_copy(loaded);
        const lc::detail::Cubemap& original = cpu_copy(source);
        ASSERT_EQ(compressed.mip_levels, levels);
        AstcDecoder decoder(c.block);
        auto decoded = lc::detail::host_new<lc::detail::Cubemap>(lc::detail::default_host_allocator());
        ASSERT_TRUE(decoded && decoded->label.assign("decoded"));
        decoded->size = kFace;
        decoded->mip_levels = levels;
        for (uint32_t level = 0; level < levels; ++level) {
            const uint32_t s = std::max(1u, kFace >> level);
            double worst = 99.0;
            for (int f = 0; f < 6; ++f) {
                const Bytes texels = decoder.decode(compressed.faces[f][level], s);
                lc::detail::HostBuffer stored;
                ASSERT_TRUE(stored.assign(lc::detail::default_host_allocator(), texels.data(), texels.size()));
                decoded->faces[f].push_back(std::move(stored));
                worst = std::min(
                    worst, psnr_rgb(decoded->faces[f].back().data(), original.faces[f][level].data(), size_t(s) * s));
            }
            std::printf("[ measured ] ASTC %ux%u level %u (%ux%u): worst face PSNR %.1f dB\n", c.block, c.block, level,
                        s, s, worst);
            EXPECT_GE(worst, c.min_psnr[level]) << "level " << level;
        }
        // Control: the measure tells faces apart (+X decoded against -X).
        const double control =
            psnr_rgb(decoded->faces[0][0].data(), original.faces[1][0].data(), size_t(kFace) * kFace);
        EXPECT_LT(control, 20.0) << "control: +X against -X";

        // GL samples the blocks as astcenc decodes them: drawing the ASTC
        // cubemap matches drawing an RGBA8 one of the decoded texels.
        lc_cubemap reference{0};
        ASSERT_EQ(lc::detail::register_cubemap(ctx_, std::move(decoded), "test", &reference), LC_OK) << log_.errors();
        for (float roughness : {0.0f, 0.5f}) {
            // Measured: max 1 (filtering rounds a little differently), mean 0.2.
            const ImageError e = compare_rgb(draw_with(loaded, roughness), draw_with(reference, roughness), mask, 2.0);
            std::printf("[ measured ] ASTC %ux%u drawn by GL at roughness %.1f vs astcenc's decoding: %s\n", c.block,
                        c.block, double(roughness), describe(e).c_str());
            EXPECT_LE(e.max, 2.0) << describe(e);
            EXPECT_LE(e.mean, 0.5) << describe(e);
        }

        // Saving the loaded ASTC cubemap as it is gives back the same file.
        const std::string again = path("again" + std::to_string(c.block) + ".ktx");
        ASSERT_EQ(save(loaded, again), LC_OK) << log_.errors();
        EXPECT_TRUE(read_file(again) == saved) << "ASTC save -> load -> save must give the same bytes";
        EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    }
}

TEST_P(Ktx, CorruptFilesAreRejectedNamingTheFault) {
    // A valid 8x8 RGBA8 file with 4 levels (8, 4, 2, 1), then one fault at a time.
    const std::string good_path = path("good.ktx");
    ASSERT_EQ(save(create_direction_rgba8(8, LC_MIPS_GENERATE), good_path), LC_OK) << log_.errors();
    const Bytes good = read_file(good_path);
    ASSERT_EQ(good.size(), expected_ktx_bytes(8, 4, 4, 0));
    log_.clear();
    auto with_field = [&](size_t offset, uint32_t value) {
        Bytes b = good;
        put_u32(&b, offset, value);
        return b;
    };

    Bytes bad = good;
    bad[1] = 'Q';
    expect_file_rejected("magic.ktx", bad, LC_ERROR_INVALID_ARGUMENT, {"identifier"});
    expect_file_rejected("big_endian.ktx", with_field(kEndiannessField, 0x01020304), LC_ERROR_INVALID_ARGUMENT,
                         {"big-endian KTX is not supported"});
    expect_file_rejected("endianness.ktx", with_field(kEndiannessField, 0x12345678), LC_ERROR_INVALID_ARGUMENT,
                         {"endianness"});
    expect_file_rejected("short_header.ktx", Bytes(good.begin(), good.begin() + 40), LC_ERROR_IO,
                         {"truncated", "header"});
    expect_file_rejected("empty.ktx", Bytes(), LC_ERROR_IO, {"truncated"});
    expect_file_rejected("short_data.ktx", Bytes(good.begin(), good.end() - 10), LC_ERROR_IO, {"truncated"});
    bad = good;
    bad.insert(bad.end(), {0, 0, 0, 0});
    expect_file_rejected("trailing.ktx", bad, LC_ERROR_INVALID_ARGUMENT, {"4 bytes after the last mip level"});
    // Level 1's imageSize sits after level 0's field and six 256-byte faces.
    const size_t level1_image_size = kHeaderBytes + 4 + 6 * 256;
    ASSERT_EQ(get_u32(good, level1_image_size), 64u);
    expect_file_rejected("image_size.ktx", with_field(level1_image_size, 60), LC_ERROR_INVALID_ARGUMENT,
                         {"level 1", "imageSize is 60", "64 bytes"});
    Bytes huge = with_field(kPixelWidthField, 1u << 30);
    put_u32(&huge, kPixelHeightField, 1u << 30);
    expect_file_rejected("huge.ktx", huge, LC_ERROR_INVALID_ARGUMENT, {"pixelWidth 1073741824"});
    expect_file_rejected("zero.ktx", with_field(kPixelWidthField, 0), LC_ERROR_INVALID_ARGUMENT, {"pixelWidth 0"});
    expect_file_rejected("non_square.ktx", with_field(kPixelHeightField, 4), LC_ERROR_INVALID_ARGUMENT,
                         {"8x4", "not square"});
    expect_file_rejected("depth.ktx", with_field(kPixelDepthField, 1), LC_ERROR_INVALID_ARGUMENT, {"pixelDepth"});
    expect_file_rejected("array.ktx", with_field(kArrayElementsField, 2), LC_ERROR_INVALID_ARGUMENT,
                         {"numberOfArrayElements"});
    expect_file_rejected("one_face.ktx", with_field(kFacesField, 1), LC_ERROR_INVALID_ARGUMENT, {"numberOfFaces is 1"});
    expect_file_rejected("rgb8.ktx", with_field(kGlInternalFormatField, 0x8051), LC_ERROR_INVALID_ARGUMENT,
                         {"glInternalFormat 0x8051"});
    expect_file_rejected("gl_type.ktx", with_field(kGlTypeField, 0x1406), LC_ERROR_INVALID_ARGUMENT,
                         {"glType is 0x1406"});
    expect_file_rejected("levels.ktx", with_field(kLevelsField, 5), LC_ERROR_INVALID_ARGUMENT,
                         {"numberOfMipmapLevels 5", "more than 4"});
    expect_file_rejected("key_value.ktx", with_field(kKeyValueField, 0x7FFFFFF0), LC_ERROR_INVALID_ARGUMENT,
                         {"bytesOfKeyValueData", "past the end"});

    // Half floats must be finite, as lc_cubemap_create requires.
    const std::string half_path = path("half.ktx");
    ASSERT_EQ(save(create(direction_faces_half(4), 4, LC_FORMAT_RGBA16F, LC_MIPS_NONE), half_path), LC_OK);
    bad = read_file(half_path);
    put_u32(&bad, kHeaderBytes + 4 + 8 * 5, 0x7E00);  // level 0, +X, texel 5: NaN red
    expect_file_rejected("nan.ktx", bad, LC_ERROR_INVALID_ARGUMENT, {"NaN or infinite"});

    lc_cubemap out{777};
    const std::string missing = path("missing.ktx");
    expect_rejected(load(missing, &out), LC_ERROR_IO, {missing, "cannot open"});
    EXPECT_EQ(out.id, 0u);
    expect_rejected(load(folder_.string(), &out), LC_ERROR_IO, {folder_.string(), "cannot read"});
    expect_rejected(lc_cubemap_load_ktx(ctx_, nullptr, &out), LC_ERROR_INVALID_ARGUMENT, {"desc is NULL"});
    const lc_ktx_load_desc no_path{};
    expect_rejected(lc_cubemap_load_ktx(ctx_, &no_path, &out), LC_ERROR_INVALID_ARGUMENT, {"path is NULL"});

    // Every fault above was the only one: the good file still loads.
    ASSERT_EQ(load(good_path, &out), LC_OK) << log_.errors();
}

TEST_P(Ktx, SavingRefusesWhatItCannotWriteAndLeavesNoFile) {
    const lc_cubemap rgba8 = create_direction_rgba8(8, LC_MIPS_NONE);
    const std::string file = path("out.ktx");
    uint32_t texture = 0;
    ASSERT_EQ(lc_cubemap_gl_texture(ctx_, scene_.cubemap, &texture), LC_OK);
    lc_cubemap_import_desc import{};
    import.gl_texture = texture;
    import.size = 16;
    lc_cubemap imported{0};
    ASSERT_EQ(lc_cubemap_import(ctx_, &import, &imported), LC_OK) << log_.errors();
    expect_rejected(save(imported, file), LC_ERROR_UNSUPPORTED, {"imported"});

    const lc_cubemap half = create(direction_faces_half(8), 8, LC_FORMAT_RGBA16F, LC_MIPS_NONE);
    expect_rejected(save(half, file, LC_KTX_ASTC_4x4), LC_ERROR_INVALID_ARGUMENT, {"needs an RGBA8", "RGBA16F"});
    expect_rejected(save(rgba8, file, lc_ktx_encoding(7)), LC_ERROR_INVALID_ARGUMENT, {"unknown encoding 7"});
    expect_rejected(lc_cubemap_save_ktx(ctx_, rgba8, nullptr), LC_ERROR_INVALID_ARGUMENT, {"desc is NULL"});
    const lc_ktx_save_desc no_path{};
    expect_rejected(lc_cubemap_save_ktx(ctx_, rgba8, &no_path), LC_ERROR_INVALID_ARGUMENT, {"path is NULL"});
    expect_rejected(save(lc_cubemap{12345}, file), LC_ERROR_INVALID_HANDLE, {"not a live cubemap"});
    EXPECT_FALSE(fs::exists(file)) << "a refused save writes nothing";
    EXPECT_FALSE(fs::exists(file + ".tmp"));

    const std::string nowhere = path("no_such_folder/out.ktx");
    expect_rejected(save(rgba8, nowhere), LC_ERROR_IO, {nowhere, "cannot create"});
    EXPECT_FALSE(fs::exists(nowhere + ".tmp"));

    // A path that is a folder: the temporary file is written, the rename
    // fails, and the temporary file must go.
    const std::string folder = path("a_folder");
    fs::create_directories(folder);
    expect_rejected(save(rgba8, folder), LC_ERROR_IO, {folder, "rename"});
    EXPECT_FALSE(fs::exists(folder + ".tmp"));

    // A failed save leaves an existing file as it was.
    ASSERT_EQ(save(rgba8, file), LC_OK) << log_.errors();
    const Bytes before = read_file(file);
    expect_rejected(save(half, file, LC_KTX_ASTC_8x8), LC_ERROR_INVALID_ARGUMENT, {"needs an RGBA8"});
    EXPECT_TRUE(read_file(file) == before);
}

TEST_P(Ktx, PngFacesReadBackAsLevelZero) {
    constexpr int kFace = 24;
    const auto faces = direction_cubemap_faces(kFace);
    const lc_cubemap cubemap = create(faces, kFace, LC_FORMAT_RGBA8, LC_MIPS_GENERATE);
    const std::string prefix = path("env");
    ASSERT_EQ(lc_cubemap_save_png_faces(ctx_, cubemap, prefix.c_str()), LC_OK) << log_.errors();
    const char* const suffixes[6] = {"_px", "_nx", "_py", "_ny", "_pz", "_nz"};
    for (int f = 0; f < 6; ++f) {
        const std::string file = prefix + suffixes[f] + ".png";
        int width = 0, height = 0, channels = 0;
        uint8_t* pixels = stbi_load(file.c_str(), &width, &height, &channels, 4);
        ASSERT_NE(pixels, nullptr) << file << ": " << stbi_failure_reason();
        EXPECT_EQ(width, kFace);
        EXPECT_EQ(height, kFace);
        EXPECT_TRUE(std::equal(faces[f].begin(), faces[f].end(), pixels)) << file << " differs from face " << f;
        stbi_image_free(pixels);
        EXPECT_FALSE(fs::exists(file + ".tmp"));
    }
    EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()), 6) << "six files, no more";

    const std::string other = path("other");
    const lc_cubemap half = create(direction_faces_half(4), 4, LC_FORMAT_RGBA16F, LC_MIPS_NONE);
    expect_rejected(lc_cubemap_save_png_faces(ctx_, half, other.c_str()), LC_ERROR_INVALID_ARGUMENT,
                    {"RGBA8", "RGBA16F"});
    expect_rejected(lc_cubemap_save_png_faces(ctx_, cubemap, nullptr), LC_ERROR_INVALID_ARGUMENT,
                    {"path_prefix is NULL"});
    const std::string nowhere = path("no_such_folder/env");
    expect_rejected(lc_cubemap_save_png_faces(ctx_, cubemap, nowhere.c_str()), LC_ERROR_IO, {nowhere, "cannot write"});
    EXPECT_EQ(std::distance(fs::directory_iterator(folder_), fs::directory_iterator()), 6) << "failures wrote nothing";
}

TEST_P(Ktx, ProgressIsMonotonicAndEndsAtTheTotalOfEachStage) {
    constexpr uint32_t kFace = 16;
    const lc_cubemap cubemap = create_direction_rgba8(kFace, LC_MIPS_GENERATE);
    const uint32_t units = 6 * mip_count(kFace);
    for (lc_ktx_encoding encoding : {LC_KTX_AS_IS, LC_KTX_ASTC_4x4, LC_KTX_ASTC_8x8}) {
        SCOPED_TRACE(int(encoding));
        ProgressLog progress;
        ASSERT_EQ(save(cubemap, path("progress.ktx"), encoding, &progress), LC_OK) << log_.errors();
        const std::vector<std::string> expected_stages =
            encoding == LC_KTX_AS_IS      ? std::vector<std::string>{"write KTX"}
            : encoding == LC_KTX_ASTC_4x4 ? std::vector<std::string>{"ASTC 4x4", "write KTX"}
                                          : std::vector<std::string>{"ASTC 8x8", "write KTX"};
        ASSERT_EQ(progress.stages(), expected_stages) << "each stage once, in order";
        for (const std::string& stage : expected_stages) {
            uint32_t last_done = 0, calls = 0;
            const ProgressLog::Call* final_call = nullptr;
            for (const ProgressLog::Call& call : progress.calls) {
                if (call.stage != stage) continue;
                EXPECT_EQ(call.total, units) << stage << ": one unit a face image";
                EXPECT_GE(call.done, last_done) << stage << ": done must not go back";
                EXPECT_LE(call.done, call.total) << stage;
                last_done = call.done;
                final_call = &call;
                ++calls;
            }
            ASSERT_NE(final_call, nullptr);
            EXPECT_EQ(final_call->done, final_call->total) << stage << " must end at its total";
            EXPECT_GT(calls, 1u) << stage << ": reported along the way, not only at the end";
        }
    }
}

LC_INSTANTIATE_GL_TEST(Ktx);

}  // namespace
}  // namespace lc_test
