// The AstcEncoder of a build without astcenc (LC_WITH_ASTCENC=OFF): it
// refuses, with the reason, so lc_cubemap_save_ktx answers an ASTC request
// with LC_ERROR_UNSUPPORTED and a log line that says why.
#include "image/astc_encoder.h"

namespace lc::detail {

AstcEncoder::~AstcEncoder() = default;

bool AstcEncoder::init(uint32_t /*block*/, const char** error) {
    *error = "this build has no ASTC encoder (configured with LC_WITH_ASTCENC=OFF)";
    return false;
}

bool AstcEncoder::compress(const uint8_t* /*rgba*/, uint32_t /*size*/, uint8_t* /*blocks*/, size_t /*bytes*/,
                           const char** error) {
    *error = "this build has no ASTC encoder (configured with LC_WITH_ASTCENC=OFF)";
    return false;
}

}  // namespace lc::detail
