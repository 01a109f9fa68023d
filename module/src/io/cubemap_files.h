// Cubemap images as files: decoded face images and crosses, PNG faces and
// KTX 1.1. Each function logs one line, "<lc_* call>(<label>): why", through
// `log` when it fails, and returns the lc_result the call returns. Saves
// write temporary files and rename them, so a failure leaves nothing behind.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/host_memory.h"
#include "core/log.h"
#include "image/cubemap_image.h"

namespace lc::detail {

// A whole file's bytes from `allocator`, read in pieces until its end (a
// length from fseek is not trusted: a directory's is huge). LC_ERROR_IO
// ("cannot open: ...") or LC_ERROR_OUT_OF_MEMORY, with `why`.
lc_result read_whole_file(const HostAllocator& allocator, const char* path, HostBuffer* out, Reason* why);

// One image file's bytes decoded by stb_image.
struct DecodedImage {
    int width = 0, height = 0;
    bool hdr = false;
    HostBuffer bytes;  // rgba8, or rgba16f as little-endian uint16
};

// Decodes a PNG, JPEG, Radiance HDR (any stb_image format) file held in
// memory: what lc_cubemap_load does with every image, from a path or not.
// An image wider than `max_width` or higher than `max_height` is refused
// from its header, before its pixels are allocated. Every allocation,
// stb_image's own too, comes from `allocator`. Returns LC_ERROR_IO (not an
// image: `why` holds stb_image's reason), LC_ERROR_INVALID_ARGUMENT (too
// large, or over 2 GiB of bytes) or LC_ERROR_OUT_OF_MEMORY (the allocator
// refused, even a request stb_image could do without), with `why` set and
// `out` empty.
lc_result decode_image(const HostAllocator& allocator, const uint8_t* bytes, size_t size, uint32_t max_width,
                       uint32_t max_height, DecodedImage* out, Reason* why);

// lc_cubemap_load: level 0 of six face images or one cross image, each from
// a file or from memory (an RGBA8 image, or RGBA16F if they are HDR), after
// the desc's path/data fields are checked, allocated from out->allocator.
// `desc.layout` is valid.
lc_result read_image_files(const Logger& log, const lc_cubemap_file_desc& desc, const char* label, CubemapImage* out);

// lc_cubemap_save_png_faces: level 0 of an RGBA8 image as
// "<path_prefix>_px.png" ... "_nz.png".
lc_result write_png_faces(const Logger& log, const CubemapImage& image, const char* label, const char* path_prefix);

// lc_cubemap_save_ktx: the image as KTX 1.1, compressed to ASTC first if
// `desc.encoding` asks (`desc.path` is set and the encoding valid).
lc_result write_ktx_file(const Logger& log, const CubemapImage& image, const char* label, const lc_ktx_save_desc& desc);

// lc_cubemap_load_ktx: a KTX 1.1 cubemap file, read whole and parsed as
// read_ktx_data parses. `generate_mips` says the file asks the reader to
// build the chain (numberOfMipmapLevels 0).
lc_result read_ktx_file(const Logger& log, const char* path, const char* label, CubemapImage* out, bool* generate_mips);

// lc_cubemap_load_ktx from memory: `size` bytes of a KTX 1.1 file (size > 0).
lc_result read_ktx_data(const Logger& log, const uint8_t* data, size_t size, const char* label, CubemapImage* out,
                        bool* generate_mips);

}  // namespace lc::detail
