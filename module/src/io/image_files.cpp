// lc_cubemap_load's files: six face files or one cross image, decoded by stb_image
// (compiled here, static, so the module needs no image library of its own).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/cubemap_files.h"
#include "io/third_party.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
LC_THIRD_PARTY_BEGIN
#include <stb/stb_image.h>
LC_THIRD_PARTY_END

#include "image/cube_faces.h"
#include "math/half.h"

namespace lc::detail {
namespace {

// IEEE half for an HDR value; beyond the half range (or NaN), the largest
// finite half of its sign, since an image has no use for infinity.
uint16_t float_to_half(float value) {
    const float largest = 65504.0f;
    if (!(std::fabs(value) <= largest)) value = std::signbit(value) ? -largest : largest;
    return half_bits(value);
}

// One decoded file: RGBA, 8-bit or (HDR) half float.
struct Decoded {
    int width = 0, height = 0;
    bool hdr = false;
    std::vector<uint8_t> bytes;  // rgba8, or rgba16f as little-endian uint16
};

bool decode(const char* path, Decoded* out, std::string* why) {
    FILE* file = std::fopen(path, "rb");
    if (!file) {
        *why = std::string("cannot open: ") + std::strerror(errno);
        return false;
    }
    out->hdr = stbi_is_hdr_from_file(file) != 0;
    int channels = 0;
    if (out->hdr) {
        float* pixels = stbi_loadf_from_file(file, &out->width, &out->height, &channels, 4);
        if (pixels) {
            const size_t count = size_t(out->width) * size_t(out->height) * 4;
            out->bytes.resize(count * 2);
            for (size_t i = 0; i < count; ++i) {
                const uint16_t h = float_to_half(pixels[i]);
                std::memcpy(&out->bytes[2 * i], &h, 2);
            }
            stbi_image_free(pixels);
        }
    } else {
        stbi_uc* pixels = stbi_load_from_file(file, &out->width, &out->height, &channels, 4);
        if (pixels) {
            out->bytes.assign(pixels, pixels + size_t(out->width) * size_t(out->height) * 4);
            stbi_image_free(pixels);
        }
    }
    std::fclose(file);
    if (out->bytes.empty()) {
        const char* reason = stbi_failure_reason();
        *why = std::string("not a readable image (") + (reason ? reason : "unknown reason") + ")";
        return false;
    }
    return true;
}

// Copies the square cell (col, row) of size `cell` out of a cross image,
// turned 180 degrees when `rotated`.
std::vector<uint8_t> cut_cell(const Decoded& image, int cell, int col, int row, bool rotated) {
    const size_t pixel = image.hdr ? 8 : 4;
    std::vector<uint8_t> face(size_t(cell) * cell * pixel);
    for (int y = 0; y < cell; ++y) {
        for (int x = 0; x < cell; ++x) {
            const int sx = col * cell + (rotated ? cell - 1 - x : x);
            const int sy = row * cell + (rotated ? cell - 1 - y : y);
            std::memcpy(&face[(size_t(y) * cell + x) * pixel], &image.bytes[(size_t(sy) * image.width + sx) * pixel],
                        pixel);
        }
    }
    return face;
}

struct CrossCell {
    int col, row;
    bool rotated;
};
// Cells of each face (+X -X +Y -Y +Z -Z), as localcube.h draws them.
const CrossCell kHorizontalCross[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                       {1, 2, false}, {1, 1, false}, {3, 1, false}};
const CrossCell kVerticalCross[6] = {{2, 1, false}, {0, 1, false}, {1, 0, false},
                                     {1, 2, false}, {1, 1, false}, {1, 3, true}};

}  // namespace

lc_result read_image_files(const Logger& log, const lc_cubemap_file_desc& d, const char* name, CubemapImage* out) {
    const lc_cubemap_file_desc* desc = &d;
    const bool six = desc->layout == LC_LAYOUT_SIX_FILES;

    std::vector<uint8_t> faces[6];
    bool hdr = false;
    uint32_t size = 0;
    if (six) {
        for (int f = 0; f < 6; ++f) {
            const char* path = desc->face_paths[f];
            if (!path) {
                log.error("lc_cubemap_load(%s): face_paths[%d] (%s) is NULL; six files are needed", name, f,
                          kCubeFaces[f].name);
                return LC_ERROR_INVALID_ARGUMENT;
            }
            Decoded image;
            std::string why;
            if (!decode(path, &image, &why)) {
                log.error("lc_cubemap_load(%s): face %s file '%s': %s", name, kCubeFaces[f].name, path, why.c_str());
                return LC_ERROR_IO;
            }
            if (image.width != image.height || (f > 0 && (uint32_t(image.width) != size || image.hdr != hdr))) {
                log.error("lc_cubemap_load(%s): face %s file '%s' is %dx%d%s, but %s", name, kCubeFaces[f].name, path,
                          image.width, image.height, image.hdr ? " HDR" : "",
                          image.width != image.height ? "faces must be square"
                                                      : "every face must match the first in size and kind");
                return LC_ERROR_INVALID_ARGUMENT;
            }
            size = uint32_t(image.width);
            hdr = image.hdr;
            faces[f] = std::move(image.bytes);
        }
    } else {
        if (!desc->cross_path) {
            log.error("lc_cubemap_load(%s): cross_path is NULL for a cross layout", name);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        Decoded image;
        std::string why;
        if (!decode(desc->cross_path, &image, &why)) {
            log.error("lc_cubemap_load(%s): file '%s': %s", name, desc->cross_path, why.c_str());
            return LC_ERROR_IO;
        }
        const bool horizontal = desc->layout == LC_LAYOUT_HORIZONTAL_CROSS;
        const int cols = horizontal ? 4 : 3, rows = horizontal ? 3 : 4;
        const int cell = image.width / cols;
        if (cell == 0 || image.width != cell * cols || image.height != cell * rows) {
            log.error("lc_cubemap_load(%s): file '%s' is %dx%d; a %s cross is %d by %d square cells", name,
                      desc->cross_path, image.width, image.height, horizontal ? "horizontal" : "vertical", cols, rows);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        const CrossCell* cells = horizontal ? kHorizontalCross : kVerticalCross;
        for (int f = 0; f < 6; ++f) faces[f] = cut_cell(image, cell, cells[f].col, cells[f].row, cells[f].rotated);
        size = uint32_t(cell);
        hdr = image.hdr;
    }

    out->size = size;
    out->format = hdr ? LC_FORMAT_RGBA16F : LC_FORMAT_RGBA8;
    out->mip_levels = 1;
    for (int f = 0; f < 6; ++f) out->faces[f] = {std::move(faces[f])};
    return LC_OK;
}

}  // namespace lc::detail
