// libFuzzer target: lc_cubemap_load_ktx's parser on arbitrary bytes. It must
// never crash, read out of bounds or allocate from an unchecked field (ASan
// and UBSan watch); it must refuse with LC_ERROR_IO or
// LC_ERROR_INVALID_ARGUMENT and a reason; and what it accepts must be a
// complete cubemap that writes back to the same bytes.
#include <algorithm>
#include <cstdlib>
#include <vector>

#include "image/ktx_format.h"
#include "image/pixel_format.h"

namespace {

bool append(const void* bytes, size_t count, void* user) {
    auto* out = static_cast<std::vector<uint8_t>*>(user);
    out->insert(out->end(), static_cast<const uint8_t*>(bytes), static_cast<const uint8_t*>(bytes) + count);
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace lc::detail;
    KtxLayout layout;
    CubemapImage cubemap;
    const KtxStatus status = parse_ktx(data, size, &layout, &cubemap);
    if (!status.ok()) {
        if (status.result != LC_ERROR_IO && status.result != LC_ERROR_INVALID_ARGUMENT) std::abort();
        if (status.message[0] == '\0') std::abort();
        return 0;
    }
    if (cubemap.size == 0 || cubemap.size > 16384 || cubemap.mip_levels != layout.levels) std::abort();
    for (const auto& face : cubemap.faces) {
        if (face.size() != cubemap.mip_levels) std::abort();
        for (uint32_t level = 0; level < cubemap.mip_levels; ++level)
            if (face[level].size() != level_bytes(*pixel_format(cubemap.format), cubemap.size, level)) std::abort();
    }
    // Without key/value data (which the writer drops) or a "generate the
    // chain" level count, an accepted file is exactly what write_ktx makes.
    if (layout.key_value_bytes == 0 && !layout.generate_mips) {
        std::vector<uint8_t> written;
        write_ktx(cubemap, append, &written, nullptr, nullptr);
        if (written.size() != size || !std::equal(written.begin(), written.end(), data)) std::abort();
    }
    return 0;
}
