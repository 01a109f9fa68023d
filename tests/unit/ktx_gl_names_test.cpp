// KTX 1.1 stores a format as its GL enum values. The parser keeps them as
// numbers (so it builds without GL headers); they must be gl_formats.h's.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gl/gl_formats.h"
#include "image/ktx_format.h"
#include "image/pixel_format.h"

namespace lc::detail {
namespace {

bool append(const void* bytes, size_t count, void* user) {
    auto* out = static_cast<std::vector<uint8_t>*>(user);
    out->insert(out->end(), static_cast<const uint8_t*>(bytes), static_cast<const uint8_t*>(bytes) + count);
    return true;
}

uint32_t field(const std::vector<uint8_t>& file, int index) {  // the header's uint32s after the identifier
    uint32_t value;
    std::memcpy(&value, file.data() + 12 + 4 * index, 4);
    return value;
}

TEST(KtxFormat, HeaderNamesEachFormatAsGlDoes) {
    for (int f = 0; f < LC_FORMAT_COUNT; ++f) {
        const lc_pixel_format format = lc_pixel_format(f);
        CubemapImage image;
        image.size = 4;
        image.format = format;
        for (auto& face : image.faces) {
            const std::vector<uint8_t> zeros(level_bytes(*pixel_format(format), 4, 0));
            HostBuffer level0;
            ASSERT_TRUE(level0.assign(default_host_allocator(), zeros.data(), zeros.size()));
            face.push_back(std::move(level0));
        }
        std::vector<uint8_t> file;
        ASSERT_TRUE(write_ktx(image, append, &file, nullptr, nullptr));
        const GlFormat& gl = gl_format(format);
        EXPECT_EQ(field(file, 1), gl.type) << pixel_format(format)->name << ": glType";
        EXPECT_EQ(field(file, 3), gl.format) << pixel_format(format)->name << ": glFormat";
        EXPECT_EQ(field(file, 4), gl.internal_format) << pixel_format(format)->name << ": glInternalFormat";
        EXPECT_EQ(field(file, 5), uint32_t(GL_RGBA)) << pixel_format(format)->name << ": glBaseInternalFormat";
    }
}

}  // namespace
}  // namespace lc::detail
