// KTX 1.1 cubemaps in memory: the header check, the parser and the writer,
// with no GL and no files, so the parser can be fuzzed on its own
// (tests/fuzz). ktx.cpp puts files and the lc_* entry points around them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "image/cubemap_image.h"

namespace lc::detail {

constexpr size_t kKtxHeaderBytes = 64;

// A failed check: the lc_result to return and what was wrong, naming the
// field ("numberOfFaces is 1; a cubemap has 6"). The message is a fixed
// buffer (cut if long), so that a refusal costs no allocation; image/ sees
// only core/host_memory.h, not core/log.h's Reason.
struct KtxStatus {
    lc_result result = LC_OK;
    char message[256] = {};
    bool ok() const { return result == LC_OK; }
};

// What a valid header says about the file.
struct KtxLayout {
    lc_pixel_format format = LC_FORMAT_RGBA8;
    uint32_t size = 0;           // level 0 face size
    uint32_t levels = 0;         // levels stored in the file, at least 1
    bool generate_mips = false;  // numberOfMipmapLevels was 0: the reader builds the chain
    uint64_t key_value_bytes = 0;
    uint64_t file_bytes = 0;  // the exact length the header implies
};

// Validates the first `available` bytes of a file of `file_bytes` bytes as a
// KTX 1.1 cubemap header (identifier, endianness, format, dimensions, face
// and level counts) and every size it implies against `file_bytes`, without
// reading past the header. Truncation is LC_ERROR_IO, anything else
// malformed or unsupported LC_ERROR_INVALID_ARGUMENT.
KtxStatus read_ktx_header(const uint8_t* bytes, size_t available, uint64_t file_bytes, KtxLayout* layout);

// Parses a whole KTX 1.1 file: the header as above, then each level's
// imageSize and the face images, into `out` (size, format, mip_levels,
// faces), allocated from out->allocator (refused: LC_ERROR_OUT_OF_MEMORY).
// Half-float faces must be finite, as lc_cubemap_create requires. `out` is
// untouched on failure.
KtxStatus parse_ktx(const uint8_t* bytes, size_t size, KtxLayout* layout, CubemapImage* out);

// Where write_ktx sends the file: returns false to stop the writing.
using KtxWriteFn = bool (*)(const void* bytes, size_t count, void* user);

// Writes a cubemap's CPU copy (faces and levels of the sizes its format
// implies) as KTX 1.1, with no key/value data, reporting "write KTX"
// progress a face image at a time. Returns false if `write` did.
bool write_ktx(const CubemapImage& cubemap, KtxWriteFn write, void* write_user, lc_progress_fn progress,
               void* progress_user);

}  // namespace lc::detail
