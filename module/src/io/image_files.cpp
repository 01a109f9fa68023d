// lc_cubemap_load's images: six faces or one cross, each a file or a file's
// bytes in memory, decoded by stb_image from memory either way (compiled
// here, static, so the module needs no image library of its own).
#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/cubemap_files.h"
#include "io/stb_allocator.h"
#include "io/third_party.h"

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
// The three formats the header names, and no other decoder of untrusted
// bytes: stb_image 2.27's 16-bit PNM one writes past its buffer (found by
// the image fuzzer), and TGA, BMP, PSD, GIF and PIC are nobody's probes.
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_HDR
#define STBI_MALLOC(bytes) lc::detail::stb_malloc(bytes)
#define STBI_FREE(pointer) lc::detail::stb_free(pointer)
#define STBI_REALLOC_SIZED(pointer, old_bytes, new_bytes) lc::detail::stb_realloc_sized(pointer, old_bytes, new_bytes)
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

// stb_image 2.27 (Debian 12's; fixed upstream in 2.28) writes past its
// 257-entry Huffman table when a JPEG's DHT segment declares more than 256
// codes, and decodes a scan with a table no DHT defined, reading its
// uninitialized memory as indexes: the image fuzzer found both. Returns
// whether a JPEG would do either, with why in `fault`, walking the segments
// as stb_image does: a length-prefixed segment is skipped whole,
// entropy-coded data after a scan byte by byte (a 0xFF in it is followed
// by 0, a restart or the next marker), a DHT is read table by table while
// its length lasts (as zeros past the end), and a scan (SOS) uses its
// components' DC tables if it starts at coefficient 0, AC tables if it
// ends past it. What stb_image refuses itself is left to it.
bool jpeg_huffman_fault(const uint8_t* bytes, size_t size, Reason* fault) {
    auto at = [&](size_t i) -> size_t { return i < size ? bytes[i] : 0; };
    size_t i = 0;
    while (at(i) == 0xFF) ++i;                  // stb_image takes fill bytes before a marker, SOI too
    if (i == 0 || at(i) != 0xD8) return false;  // not a JPEG
    ++i;
    bool defined[2][4] = {};  // [DC, AC][table]
    while (i + 1 < size) {
        const uint8_t marker = bytes[i + 1];
        if (bytes[i] != 0xFF || marker == 0xFF || marker == 0x00) {
            ++i;  // entropy-coded data, stuffing or fill
            continue;
        }
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD9)) {
            i += 2;  // TEM, RSTn, SOI, EOI: no length
            continue;
        }
        const size_t end = i + 2 + (at(i + 2) << 8 | at(i + 3));
        if (marker == 0xC4) {
            for (size_t table = i + 4; table < end;) {
                const size_t kind = at(table) >> 4, index = at(table) & 15;
                if (kind > 1 || index > 3) return false;  // refused by stb_image
                size_t codes = 0;
                for (size_t k = 1; k <= 16; ++k) codes += at(table + k);
                if (codes > 256) {
                    fault->set("a JPEG Huffman table of %zu codes; at most 256", codes);
                    return true;
                }
                defined[kind][index] = true;
                table += 17 + codes;
            }
        }
        if (marker == 0xDA) {
            const size_t components = at(i + 4);
            const bool dc = at(i + 5 + 2 * components) == 0, ac = at(i + 6 + 2 * components) > 0;
            for (size_t c = 0; c < components; ++c) {
                const size_t tables = at(i + 6 + 2 * c), dc_table = tables >> 4, ac_table = tables & 15;
                if (dc_table > 3 || ac_table > 3) return false;  // refused by stb_image
                if ((dc && !defined[0][dc_table]) || (ac && !defined[1][ac_table])) {
                    fault->set("a JPEG scan uses a Huffman table no DHT defined");
                    return true;
                }
            }
        }
        i = end;
    }
    return false;
}

// stb_image 2.27 also loops forever on a Radiance HDR file whose
// run-length data holds a count of 0, or ends early (it reads zeros past the
// end; fixed upstream in 2.28): 150 bytes hung the image fuzzer. Returns
// whether one would, following stb_image's reading order: the header lines
// up to an empty one, "-Y <height> +X <width>", then per scanline a
// 2, 2, width-high, width-low prefix and four channels of runs (count > 128)
// and dumps (count <= 128). A file it cannot follow is left to stb_image,
// which refuses it at the same place.
bool hdr_run_length_hangs(const uint8_t* bytes, size_t size) {
    auto at = [&](size_t i) -> int { return i < size ? bytes[i] : 0; };
    const char* text = reinterpret_cast<const char*>(bytes);
    if (!(size >= 11 && std::memcmp(text, "#?RADIANCE\n", 11) == 0) &&
        !(size >= 7 && std::memcmp(text, "#?RGBE\n", 7) == 0))
        return false;
    // Lines up to the first empty one, then the resolution line. stb_image
    // reads a line as a C string, so one that starts with a NUL is empty too.
    size_t i = 0, line = 0;
    for (bool empty = false; !empty;) {
        line = i;
        while (i < size && bytes[i] != '\n') ++i;
        if (i >= size) return false;
        empty = i == line || bytes[line] == '\0';
        ++i;
    }
    line = i;
    while (i < size && bytes[i] != '\n') ++i;
    if (i >= size) return false;
    // Parsed as stb_image parses it: a copy cut at its 1024-byte token buffer.
    char resolution[1024];
    const size_t length = std::min(i - line, sizeof resolution - 1);
    std::memcpy(resolution, text + line, length);
    resolution[length] = '\0';
    ++i;
    char* token = resolution;
    if (std::strncmp(token, "-Y ", 3) != 0) return false;
    const int height = int(std::strtol(token + 3, &token, 10));
    while (*token == ' ') ++token;
    if (std::strncmp(token, "+X ", 3) != 0) return false;
    const int width = int(std::strtol(token + 3, nullptr, 10));
    if (width < 8 || width >= 32768) return false;  // stb_image reads flat pixels
    for (int y = 0; y < height; ++y) {
        if (at(i) != 2 || at(i + 1) != 2 || (at(i + 2) & 0x80)) return false;  // flat from here on
        if ((at(i + 2) << 8 | at(i + 3)) != width) return false;               // refused by stb_image
        i += 4;
        for (int channel = 0; channel < 4; ++channel) {
            for (int x = 0; x < width;) {
                int count = at(i++);
                if (count > 128) {
                    count -= 128;
                    ++i;
                } else {
                    if (count == 0) return true;
                    i += size_t(count);
                }
                if (count > width - x) return false;  // refused by stb_image
                x += count;
            }
        }
    }
    return false;
}

// stb_image allocates an IDAT chunk's claimed length (up to 2 GiB) before
// finding the data short: the image fuzzer's out-of-memory. Returns the
// first PNG chunk (but IEND, whose data stb_image never reads) that runs
// past the end of the buffer, which stb_image would refuse anyway, or 0.
uint32_t png_chunk_past_end(const uint8_t* bytes, size_t size) {
    static const uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return 0;
    for (size_t i = 8; i + 8 <= size;) {
        const uint32_t length =
            uint32_t(bytes[i]) << 24 | uint32_t(bytes[i + 1]) << 16 | uint32_t(bytes[i + 2]) << 8 | bytes[i + 3];
        if (std::memcmp(bytes + i + 4, "IEND", 4) == 0) return 0;
        if (length > size - i - 8) return length;
        i += 8 + size_t(length) + 4;  // header, data, CRC
    }
    return 0;
}

// Copies the square cell (col, row) of size `cell` out of a cross image,
// turned 180 degrees when `rotated`.
// False when `face` cannot be allocated.
bool cut_cell(const DecodedImage& image, int cell, int col, int row, bool rotated, HostBuffer* out) {
    const size_t pixel = image.hdr ? 8 : 4;
    if (!out->allocate(image.bytes.allocator(), size_t(cell) * cell * pixel)) return false;
    HostBuffer& face = *out;
    for (int y = 0; y < cell; ++y) {
        for (int x = 0; x < cell; ++x) {
            const int sx = col * cell + (rotated ? cell - 1 - x : x);
            const int sy = row * cell + (rotated ? cell - 1 - y : y);
            std::memcpy(&face[(size_t(y) * cell + x) * pixel], &image.bytes[(size_t(sy) * image.width + sx) * pixel],
                        pixel);
        }
    }
    return true;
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

// One image of the desc: a path or data (the checks made sure of exactly
// one), and how log lines name it.
struct ImageSource {
    const char* path = nullptr;
    const uint8_t* data = nullptr;
    size_t size = 0;
    Reason name;  // "file 'a.png'" or "face_data[2] (1234 bytes)"
};

// Checks one image's path, data and size fields: face `index`'s, or (-1)
// the cross's; the log line names the fields as the header spells them.
lc_result check_source(const Logger& log, const char* label, const char* path, const void* data, size_t size, int index,
                       ImageSource* out) {
    const bool face = index >= 0;
    const char* path_field = face ? "face_paths" : "cross_path";
    const char* data_field = face ? "face_data" : "cross_data";
    const char* size_field = face ? "face_sizes" : "cross_size";
    char at[8] = "";
    if (face) std::snprintf(at, sizeof at, "[%d]", index);
    const char* which = face ? kCubeFaces[index].name : "the cross";
    if (path && data) {
        log.error("lc_cubemap_load(%s): %s%s and %s%s are both set for %s; give one", label, path_field, at, data_field,
                  at, which);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!path && !data) {
        log.error("lc_cubemap_load(%s): %s%s (%s) is NULL and so is %s%s; %s needs a path or data", label, path_field,
                  at, which, data_field, at, face ? "each face" : "a cross layout");
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (data && size == 0) {
        log.error("lc_cubemap_load(%s): %s%s is set but %s%s is 0", label, data_field, at, size_field, at);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    if (!data && size != 0) {
        log.error("lc_cubemap_load(%s): %s%s is %zu but %s%s is NULL", label, size_field, at, size, data_field, at);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    out->path = path;
    out->data = static_cast<const uint8_t*>(data);
    out->size = size;
    if (path)
        out->name.set("file '%s'", path);
    else
        out->name.set("%s%s (%zu bytes)", data_field, at, size);
    return LC_OK;
}

// Reads (a path) and decodes one image; `what` starts its log line ("face +X ").
lc_result load_source(const Logger& log, const HostAllocator& allocator, const char* label, const ImageSource& source,
                      const char* what, uint32_t max_width, uint32_t max_height, DecodedImage* out) {
    HostBuffer file;
    Reason why;
    const uint8_t* bytes = source.data;
    size_t size = source.size;
    if (source.path) {
        if (lc_result r = read_whole_file(allocator, source.path, &file, &why)) {
            log.error("lc_cubemap_load(%s): %s%s: %s", label, what, source.name.c_str(), why.c_str());
            return r;
        }
        bytes = file.data();
        size = file.size();
    }
    if (lc_result r = decode_image(allocator, bytes, size, max_width, max_height, out, &why)) {
        log.error("lc_cubemap_load(%s): %s%s: %s", label, what, source.name.c_str(), why.c_str());
        return r;
    }
    return LC_OK;
}

}  // namespace

lc_result read_whole_file(const HostAllocator& allocator, const char* path, HostBuffer* out, Reason* why) {
    out->reset();
    FILE* file = std::fopen(path, "rb");
    if (!file) {
        why->set("cannot open: %s", std::strerror(errno));
        return LC_ERROR_IO;
    }
    // Read into a buffer that doubles when full, then into one of the exact
    // size: the host's allocator has no realloc, and the result is kept.
    HostBuffer buffer;
    size_t length = 0;
    lc_result result = LC_OK;
    for (size_t capacity = 64 * 1024;; capacity *= 2) {
        HostBuffer bigger;
        if (!bigger.allocate(allocator, capacity)) {
            why->set("out of memory reading it (%zu bytes)", capacity);
            result = LC_ERROR_OUT_OF_MEMORY;
            break;
        }
        if (length) std::memcpy(bigger.data(), buffer.data(), length);
        buffer = std::move(bigger);
        length += std::fread(buffer.data() + length, 1, capacity - length, file);
        if (length < capacity) break;  // the end, or an error
    }
    const bool failed = result == LC_OK && std::ferror(file) != 0;
    const int error = errno;
    std::fclose(file);
    if (failed) {
        why->set("cannot read: %s", std::strerror(error));
        return LC_ERROR_IO;
    }
    if (result == LC_OK && !out->assign(allocator, buffer.data(), length)) {
        why->set("out of memory reading it (%zu bytes)", length);
        result = LC_ERROR_OUT_OF_MEMORY;
    }
    return result;
}

lc_result decode_image(const HostAllocator& allocator, const uint8_t* bytes, size_t size, uint32_t max_width,
                       uint32_t max_height, DecodedImage* out, Reason* why) {
    *out = DecodedImage{};
    StbAllocatorScope stb_allocator(allocator);
    if (size > size_t(INT_MAX)) {
        why->set("%zu bytes, more than stb_image reads (2 GiB)", size);
        return LC_ERROR_INVALID_ARGUMENT;
    }
    auto not_an_image = [&] {
        if (stb_allocator.refused()) {
            why->set("out of memory decoding it (%zu bytes)", allocator.failed_bytes);
            return LC_ERROR_OUT_OF_MEMORY;
        }
        const char* reason = stbi_failure_reason();
        why->set("not a readable image (%s)", reason ? reason : "unknown reason");
        return LC_ERROR_IO;
    };
    if (Reason fault; jpeg_huffman_fault(bytes, size, &fault)) {
        why->set("not a readable image (%s)", fault.c_str());
        return LC_ERROR_IO;
    }
    if (uint32_t length = png_chunk_past_end(bytes, size)) {
        why->set("not a readable image (a PNG chunk of %u bytes runs past the end)", length);
        return LC_ERROR_IO;
    }
    if (hdr_run_length_hangs(bytes, size)) {
        why->set("not a readable image (HDR run-length data with a count of 0, or cut short)");
        return LC_ERROR_IO;
    }
    // The header first: a few bytes can claim a huge image, and stb_image
    // would allocate (and fill) all of it before finding the data short.
    // A refusal stb_image can do without (its JPEG probe takes one for "not
    // a JPEG") fails the call all the same: every refusal is the host's to see.
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels) || stb_allocator.refused())
        return not_an_image();
    auto too_large = [&](int w, int h) {
        why->set("the image is %dx%d, over the %ux%u this layout allows (LC_MAX_IMAGE_SIZE faces)", w, h, max_width,
                 max_height);
        return LC_ERROR_INVALID_ARGUMENT;
    };
    if (uint32_t(width) > max_width || uint32_t(height) > max_height) return too_large(width, height);

    out->hdr = stbi_is_hdr_from_memory(bytes, int(size)) != 0;
    if (out->hdr) {
        float* pixels = stbi_loadf_from_memory(bytes, int(size), &out->width, &out->height, &channels, 4);
        if (pixels) {
            const size_t count = size_t(out->width) * size_t(out->height) * 4;
            if (out->bytes.allocate(allocator, count * 2)) {
                for (size_t i = 0; i < count; ++i) {
                    const uint16_t h = float_to_half(pixels[i]);
                    std::memcpy(&out->bytes[2 * i], &h, 2);
                }
            } else {
                stb_allocator.refuse();
            }
            stbi_image_free(pixels);
        }
    } else {
        stbi_uc* pixels = stbi_load_from_memory(bytes, int(size), &out->width, &out->height, &channels, 4);
        if (pixels) {
            if (!out->bytes.assign(allocator, pixels, size_t(out->width) * size_t(out->height) * 4))
                stb_allocator.refuse();
            stbi_image_free(pixels);
        }
    }
    if (out->bytes.empty() || stb_allocator.refused()) {
        *out = DecodedImage{};
        return not_an_image();
    }
    // The decode must agree with the header it was allowed by.
    if (out->width != width || out->height != height) {
        const int w = out->width, h = out->height;
        *out = DecodedImage{};
        if (uint32_t(w) > max_width || uint32_t(h) > max_height) return too_large(w, h);
        why->set("not a readable image (its header says %dx%d, its pixels %dx%d)", width, height, w, h);
        return LC_ERROR_IO;
    }
    return LC_OK;
}

lc_result read_image_files(const Logger& log, const lc_cubemap_file_desc& d, const char* name, CubemapImage* out) {
    const lc_cubemap_file_desc* desc = &d;
    const bool six = desc->layout == LC_LAYOUT_SIX_FILES;
    const bool horizontal = desc->layout == LC_LAYOUT_HORIZONTAL_CROSS;

    // Every field is checked before anything is read, so a bad desc gets one
    // line and no work.
    ImageSource sources[6];
    for (int f = 0; f < (six ? 6 : 1); ++f) {
        const lc_result r =
            six ? check_source(log, name, desc->face_paths[f], desc->face_data[f], desc->face_sizes[f], f, &sources[f])
                : check_source(log, name, desc->cross_path, desc->cross_data, desc->cross_size, -1, &sources[0]);
        if (r) return r;
    }

    const HostAllocator& allocator = *out->allocator;
    HostBuffer faces[6];
    bool hdr = false;
    uint32_t size = 0;
    if (six) {
        for (int f = 0; f < 6; ++f) {
            char what[16];
            std::snprintf(what, sizeof what, "face %s ", kCubeFaces[f].name);
            DecodedImage image;
            if (lc_result r =
                    load_source(log, allocator, name, sources[f], what, LC_MAX_IMAGE_SIZE, LC_MAX_IMAGE_SIZE, &image))
                return r;
            if (image.width != image.height || (f > 0 && (uint32_t(image.width) != size || image.hdr != hdr))) {
                log.error("lc_cubemap_load(%s): %s%s is %dx%d%s, but %s", name, what, sources[f].name.c_str(),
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
        const int cols = horizontal ? 4 : 3, rows = horizontal ? 3 : 4;
        DecodedImage image;
        if (lc_result r = load_source(log, allocator, name, sources[0], "", cols * LC_MAX_IMAGE_SIZE,
                                      rows * LC_MAX_IMAGE_SIZE, &image))
            return r;
        const int cell = image.width / cols;
        if (cell == 0 || image.width != cell * cols || image.height != cell * rows) {
            log.error("lc_cubemap_load(%s): %s is %dx%d; a %s cross is %d by %d square cells", name,
                      sources[0].name.c_str(), image.width, image.height, horizontal ? "horizontal" : "vertical", cols,
                      rows);
            return LC_ERROR_INVALID_ARGUMENT;
        }
        const CrossCell* cells = horizontal ? kHorizontalCross : kVerticalCross;
        for (int f = 0; f < 6; ++f) {
            if (!cut_cell(image, cell, cells[f].col, cells[f].row, cells[f].rotated, &faces[f])) {
                log.error("lc_cubemap_load(%s): out of memory: face %s cut from %s (%zu bytes)", name,
                          kCubeFaces[f].name, sources[0].name.c_str(), allocator.failed_bytes);
                return LC_ERROR_OUT_OF_MEMORY;
            }
        }
        size = uint32_t(cell);
        hdr = image.hdr;
    }

    out->size = size;
    out->format = hdr ? LC_FORMAT_RGBA16F : LC_FORMAT_RGBA8;
    out->mip_levels = 1;
    for (int f = 0; f < 6; ++f) {
        out->faces[f].clear();
        out->faces[f].push_back(std::move(faces[f]));
    }
    return LC_OK;
}

}  // namespace lc::detail
