// Writes the fuzzer's seeds into the folder given: one small valid KTX file
// of each format, with and without a mip chain, made by write_ktx itself.
#include <cstdio>
#include <string>
#include <vector>

#include "image/ktx_format.h"
#include "image/pixel_format.h"

namespace {

bool to_file(const void* bytes, size_t count, void* user) {
    return std::fwrite(bytes, 1, count, static_cast<FILE*>(user)) == count;
}

bool write_seed(const std::string& path, lc_pixel_format format, uint32_t size, uint32_t levels) {
    using namespace lc::detail;
    CubemapImage cubemap;
    cubemap.size = size;
    cubemap.format = format;
    cubemap.mip_levels = levels;
    for (int f = 0; f < 6; ++f)
        for (uint32_t level = 0; level < levels; ++level) {
            // Texels that vary, but stay finite as half floats (0x3C00 and below).
            std::vector<uint8_t> bytes(level_bytes(*pixel_format(format), size, level));
            for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(i % 2 ? (f + level) % 0x3C : i * 37);
            HostBuffer stored;
            if (!stored.assign(default_host_allocator(), bytes.data(), bytes.size())) return false;
            cubemap.faces[f].push_back(std::move(stored));
        }
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return false;
    const bool written = write_ktx(cubemap, to_file, file, nullptr, nullptr);
    return std::fclose(file) == 0 && written;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
        return 2;
    }
    const std::string folder = argv[1];
    const bool ok = write_seed(folder + "/rgba8.ktx", LC_FORMAT_RGBA8, 4, 1) &&
                    write_seed(folder + "/rgba8_mips.ktx", LC_FORMAT_RGBA8, 8, 4) &&
                    write_seed(folder + "/rgba16f_mips.ktx", LC_FORMAT_RGBA16F, 4, 3) &&
                    write_seed(folder + "/astc4x4_mips.ktx", LC_FORMAT_ASTC_4x4, 8, 4) &&
                    write_seed(folder + "/astc8x8.ktx", LC_FORMAT_ASTC_8x8, 16, 2);
    if (!ok) std::perror(folder.c_str());
    return ok ? 0 : 1;
}
