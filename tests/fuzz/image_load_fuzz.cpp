// libFuzzer target: lc_cubemap_load's image decoder (io/image_files.cpp,
// stb_image from memory, as every face and cross is decoded) on arbitrary
// bytes. It must never crash, read out of bounds or leak (ASan and UBSan
// watch); it must refuse with LC_ERROR_IO or LC_ERROR_INVALID_ARGUMENT, a
// reason and nothing decoded; what it accepts must be within the bounds it
// was given, its bytes exactly width x height texels of its kind, and HDR
// texels finite halves, as lc_cubemap_create requires.
#include <cstdlib>

#include "io/cubemap_files.h"
#include "math/half.h"

namespace {

// Small bounds keep every accepted image cheap to decode; the module's own
// are LC_MAX_IMAGE_SIZE faces, refused from the header the same way.
constexpr uint32_t kMaxWidth = 1024, kMaxHeight = 768;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace lc::detail;
    DecodedImage image;
    Reason why;
    const lc_result result = decode_image(default_host_allocator(), data, size, kMaxWidth, kMaxHeight, &image, &why);
    if (result != LC_OK) {
        if (result != LC_ERROR_IO && result != LC_ERROR_INVALID_ARGUMENT) std::abort();
        if (why.empty() || !image.bytes.empty() || image.width != 0 || image.height != 0) std::abort();
        return 0;
    }
    if (image.width < 1 || uint32_t(image.width) > kMaxWidth || image.height < 1 || uint32_t(image.height) > kMaxHeight)
        std::abort();
    const size_t texels = size_t(image.width) * size_t(image.height);
    if (image.bytes.size() != texels * (image.hdr ? 8 : 4)) std::abort();
    if (image.hdr && has_non_finite_half(image.bytes.data(), texels * 4)) std::abort();
    return 0;
}
