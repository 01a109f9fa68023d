// lc_cubemap_save_ktx and lc_cubemap_load_ktx: KTX 1.1 files and buffers
// around the in-memory reader and writer of image/ktx_format.cpp, with ASTC
// compression on save. A load reads the file whole and parses it as a host's
// buffer is parsed. A save writes "<path>.tmp" and renames it over the
// path, so a failed save leaves neither half a file nor a changed old one.
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "image/astc_encoder.h"
#include "image/ktx_format.h"
#include "image/pixel_format.h"
#include "io/cubemap_files.h"

namespace lc::detail {
namespace {

constexpr const char* kSave = "lc_cubemap_save_ktx";
constexpr const char* kLoad = "lc_cubemap_load_ktx";

// A copy of an RGBA8 cubemap with every face and level compressed to the
// ASTC `format`, reporting progress a face image at a time.
lc_result compress_to_astc(const Logger& log, const CubemapImage& source, const char* label, lc_pixel_format format,
                           lc_progress_fn progress, void* progress_user, CubemapImage* out) {
    const PixelFormat& astc = *pixel_format(format);
    AstcEncoder encoder;
    const char* why = "";
    if (!encoder.init(astc.block, &why)) {
        log.error("%s(%s): astcenc cannot encode %s here: %s", kSave, label, astc.name, why);
        return LC_ERROR_UNSUPPORTED;
    }
    out->allocator = source.allocator;
    out->size = source.size;
    out->format = format;
    out->mip_levels = source.mip_levels;
    const uint32_t total = 6 * source.mip_levels;
    uint32_t done = 0;
    for (uint32_t level = 0; level < source.mip_levels; ++level) {
        for (int face = 0; face < 6; ++face) {
            HostBuffer blocks;
            if (!blocks.allocate(*out->allocator, level_bytes(astc, source.size, level))) {
                log.error("%s(%s): out of memory: ASTC blocks of level %u face %d (%zu bytes)", kSave, label, level,
                          face, out->allocator->failed_bytes);
                return LC_ERROR_OUT_OF_MEMORY;
            }
            if (!encoder.compress(source.faces[face][level].data(), level_size(source.size, level), blocks.data(),
                                  blocks.size(), &why)) {
                log.error("%s(%s): astcenc failed on level %u face %d: %s", kSave, label, level, face, why);
                return LC_ERROR_UNSUPPORTED;
            }
            out->faces[face].push_back(std::move(blocks));
            if (progress) progress(astc.name, ++done, total, progress_user);
        }
    }
    return LC_OK;
}

// Where write_ktx's bytes go: a FILE*, keeping the first error.
struct FileSink {
    FILE* file;
    int error = 0;
};

bool write_to_file(const void* bytes, size_t count, void* user) {
    FileSink* sink = static_cast<FileSink*>(user);
    if (std::fwrite(bytes, 1, count, sink->file) == count) return true;
    sink->error = errno ? errno : EIO;
    return false;
}

// The one parse of a KTX file, from a path's bytes or the host's: `source`
// names them in the log line.
lc_result parse_ktx_bytes(const Logger& log, const uint8_t* bytes, size_t size, const char* label, const Reason& source,
                          CubemapImage* out, bool* generate_mips) {
    KtxLayout layout;
    if (KtxStatus s = parse_ktx(bytes, size, &layout, out); !s.ok()) {
        log.error("%s(%s): %s: %s", kLoad, label, source.c_str(), s.message);
        return s.result;
    }
    *generate_mips = layout.generate_mips;
    return LC_OK;
}

}  // namespace

lc_result write_ktx_file(const Logger& log, const CubemapImage& source, const char* label,
                         const lc_ktx_save_desc& desc) {
    const bool compress = desc.encoding != LC_KTX_AS_IS;
    const lc_pixel_format astc = desc.encoding == LC_KTX_ASTC_4x4 ? LC_FORMAT_ASTC_4x4 : LC_FORMAT_ASTC_8x8;
    if (compress && source.format != LC_FORMAT_RGBA8) {
        log.error("%s(%s): %s encoding needs an RGBA8 cubemap, this one is %s", kSave, label, pixel_format(astc)->name,
                  pixel_format(source.format)->name);
        return LC_ERROR_INVALID_ARGUMENT;
    }

    // Opened before compressing, so an unwritable path fails at once.
    HostString temp(*source.allocator);
    if (!temp.assign(desc.path) || !temp.append(".tmp")) {
        log.error("%s(%s): out of memory: the path '%s.tmp' (%zu bytes)", kSave, label, desc.path,
                  source.allocator->failed_bytes);
        return LC_ERROR_OUT_OF_MEMORY;
    }
    FileSink sink{std::fopen(temp.c_str(), "wb")};
    if (!sink.file) {
        log.error("%s(%s): cannot create '%s': %s", kSave, label, temp.c_str(), std::strerror(errno));
        return LC_ERROR_IO;
    }
    CubemapImage compressed;
    if (compress) {
        if (lc_result r = compress_to_astc(log, source, label, astc, desc.progress, desc.progress_user, &compressed)) {
            std::fclose(sink.file);
            std::remove(temp.c_str());
            return r;
        }
    }
    bool written = write_ktx(compress ? compressed : source, write_to_file, &sink, desc.progress, desc.progress_user);
    if (std::fflush(sink.file) != 0 && written) {
        sink.error = errno;
        written = false;
    }
    if (std::fclose(sink.file) != 0 && written) {
        sink.error = errno;
        written = false;
    }
    if (!written) {
        std::remove(temp.c_str());
        log.error("%s(%s): cannot write '%s': %s", kSave, label, temp.c_str(), std::strerror(sink.error));
        return LC_ERROR_IO;
    }
    if (std::rename(temp.c_str(), desc.path) != 0) {
        const int error = errno;
        std::remove(temp.c_str());
        log.error("%s(%s): cannot rename '%s' to '%s': %s", kSave, label, temp.c_str(), desc.path,
                  std::strerror(error));
        return LC_ERROR_IO;
    }
    return LC_OK;
}

lc_result read_ktx_file(const Logger& log, const char* path, const char* label, CubemapImage* out,
                        bool* generate_mips) {
    HostBuffer bytes;
    Reason why;
    if (lc_result r = read_whole_file(*out->allocator, path, &bytes, &why)) {
        log.error("%s(%s): file '%s': %s", kLoad, label, path, why.c_str());
        return r;
    }
    Reason source;
    source.set("file '%s'", path);
    return parse_ktx_bytes(log, bytes.data(), bytes.size(), label, source, out, generate_mips);
}

lc_result read_ktx_data(const Logger& log, const uint8_t* data, size_t size, const char* label, CubemapImage* out,
                        bool* generate_mips) {
    Reason source;
    source.set("data (%zu bytes)", size);
    return parse_ktx_bytes(log, data, size, label, source, out, generate_mips);
}

}  // namespace lc::detail
