// ASTC LDR compression of RGBA8 images, through astcenc. Kept apart from the
// KTX code so the codec's API stays in one small file.
#pragma once

#include <cstddef>
#include <cstdint>

struct astcenc_context;

namespace lc::detail {

// Compresses square RGBA8 images to ASTC blocks of one size, with the
// linear LDR profile and astcenc's medium preset, on the calling thread.
// One encoder serves many images: setting up astcenc's context costs about
// as much as compressing a 64x64 image.
class AstcEncoder {
public:
    AstcEncoder() = default;
    AstcEncoder(const AstcEncoder&) = delete;
    AstcEncoder& operator=(const AstcEncoder&) = delete;
    ~AstcEncoder();

    // Prepares for `block` x `block` texel blocks (4 or 8). False, with
    // `error` pointing at astcenc's reason (a static string), if astcenc refuses.
    bool init(uint32_t block, const char** error);

    // Compresses a tightly packed `size` x `size` RGBA8 image into
    // ceil(size / block)^2 blocks of 16 bytes, row by row (the layout
    // glCompressedTexImage2D takes), written to the `bytes` at `blocks`,
    // which the caller allocates (from the image's allocator) to hold them.
    // False, with `error` pointing at a static reason, on failure.
    bool compress(const uint8_t* rgba, uint32_t size, uint8_t* blocks, size_t bytes, const char** error);

private:
    // Unused in a build without astcenc (astc_encoder_none.cpp), which clang reports.
    [[maybe_unused]] astcenc_context* context_ = nullptr;
    [[maybe_unused]] uint32_t block_ = 0;
};

}  // namespace lc::detail
