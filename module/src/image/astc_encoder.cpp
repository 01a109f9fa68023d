#include "image/astc_encoder.h"

#include <astcenc.h>

namespace lc::detail {

AstcEncoder::~AstcEncoder() {
    if (context_) astcenc_context_free(context_);
}

bool AstcEncoder::init(uint32_t block, const char** error) {
    astcenc_config config;
    astcenc_error status = astcenc_config_init(ASTCENC_PRF_LDR, block, block, 1, ASTCENC_PRE_MEDIUM, 0, &config);
    // astcenc (the system's library) allocates its context and working
    // memory itself: those allocations are astcenc's, not the host's callbacks'.
    if (status == ASTCENC_SUCCESS) status = astcenc_context_alloc(&config, 1, &context_);
    if (status != ASTCENC_SUCCESS) {
        *error = astcenc_get_error_string(status);
        context_ = nullptr;
        return false;
    }
    block_ = block;
    return true;
}

bool AstcEncoder::compress(const uint8_t* rgba, uint32_t size, uint8_t* blocks, size_t bytes, const char** error) {
    if (!context_) {
        *error = "the encoder was not initialised";
        return false;
    }
    // astcenc takes mutable slice pointers but only reads the input.
    void* slices[1] = {const_cast<uint8_t*>(rgba)};
    astcenc_image image{size, size, 1, ASTCENC_TYPE_U8, slices};
    const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
    astcenc_error status = astcenc_compress_image(context_, &image, &identity, blocks, bytes, 0);
    // Single-threaded contexts need no reset, but it keeps the next image independent of this one.
    if (status == ASTCENC_SUCCESS) status = astcenc_compress_reset(context_);
    if (status != ASTCENC_SUCCESS) {
        *error = astcenc_get_error_string(status);
        return false;
    }
    return true;
}

}  // namespace lc::detail
