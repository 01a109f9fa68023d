// KTX 1.1 (Khronos) cubemaps in memory. Every header field is checked, and
// every size it implies compared with the file's length, before anything is
// allocated from it. Fields are read and written little-endian byte by byte,
// so files are the same whatever the host's byte order.
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "image/cube_faces.h"
#include "image/ktx_format.h"
#include "image/pixel_format.h"
#include "math/half.h"

namespace lc::detail {

namespace {

constexpr uint8_t kIdentifier[12] = {0xAB, 'K', 'T', 'X', ' ', '1', '1', 0xBB, '\r', '\n', 0x1A, '\n'};
constexpr uint32_t kEndianness = 0x04030201;

// The header's 13 uint32 fields, in file order after the identifier.
enum Field {
    kFieldEndianness,
    kFieldGlType,
    kFieldGlTypeSize,
    kFieldGlFormat,
    kFieldGlInternalFormat,
    kFieldGlBaseInternalFormat,
    kFieldPixelWidth,
    kFieldPixelHeight,
    kFieldPixelDepth,
    kFieldArrayElements,
    kFieldFaces,
    kFieldMipLevels,
    kFieldKeyValueBytes,
    kFieldCount
};

uint32_t read_u32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

void put_u32(uint8_t* p, uint32_t value) {
    for (int i = 0; i < 4; ++i) p[i] = uint8_t(value >> (8 * i));
}

// Faces are padded to 4 bytes (cubePadding). With the key/value data a
// multiple of 4, as the spec requires, every level then starts aligned and
// mipPadding is always 0.
uint64_t padded(uint64_t bytes) { return (bytes + 3) & ~uint64_t(3); }

// What the KTX header holds for a format. KTX 1.1 stores formats as the GL
// enum values; they are the file's, written here as numbers so the parser
// needs no GL header (tests/gl/ktx_test checks them against gl_formats.h).
// Compressed formats have glType and glFormat 0 and glTypeSize 1.
struct KtxFormat {
    uint32_t gl_type, gl_type_size, gl_format, gl_internal_format, gl_base_internal_format;
};
constexpr uint32_t kKtxRgba = 0x1908, kKtxUnsignedByte = 0x1401, kKtxHalfFloat = 0x140B;
constexpr KtxFormat kKtxFormats[LC_FORMAT_COUNT] = {
    {kKtxUnsignedByte, 1, kKtxRgba, 0x8058 /* GL_RGBA8 */, kKtxRgba},
    {kKtxHalfFloat, 2, kKtxRgba, 0x881A /* GL_RGBA16F */, kKtxRgba},
    {0, 1, 0, 0x93B0 /* GL_COMPRESSED_RGBA_ASTC_4x4_KHR */, kKtxRgba},
    {0, 1, 0, 0x93B7 /* GL_COMPRESSED_RGBA_ASTC_8x8_KHR */, kKtxRgba},
};

const KtxFormat& ktx_format(lc_pixel_format format) { return kKtxFormats[format]; }

KtxStatus fail(lc_result result, const char* format, ...) __attribute__((format(printf, 2, 3)));
KtxStatus fail(lc_result result, const char* format, ...) {
    KtxStatus status;
    status.result = result;
    va_list args;
    va_start(args, format);
    std::vsnprintf(status.message, sizeof status.message, format, args);
    va_end(args);
    return status;
}

}  // namespace

KtxStatus read_ktx_header(const uint8_t* bytes, size_t available, uint64_t file_bytes, KtxLayout* layout) {
    using ull = unsigned long long;
    if (available < kKtxHeaderBytes)
        return fail(LC_ERROR_IO, "truncated: %llu bytes, shorter than the %zu-byte KTX header", ull(file_bytes),
                    kKtxHeaderBytes);
    if (std::memcmp(bytes, kIdentifier, sizeof kIdentifier) != 0) {
        if (std::memcmp(bytes + 1, "KTX 20", 6) == 0)
            return fail(LC_ERROR_INVALID_ARGUMENT, "KTX 2 files are not supported, only KTX 1.1");
        return fail(LC_ERROR_INVALID_ARGUMENT, "not a KTX 1.1 file (the 12-byte identifier does not match)");
    }
    uint32_t field[kFieldCount];
    for (int i = 0; i < kFieldCount; ++i) field[i] = read_u32(bytes + sizeof kIdentifier + 4 * i);

    if (field[kFieldEndianness] == 0x01020304)
        return fail(LC_ERROR_INVALID_ARGUMENT, "big-endian KTX is not supported (endianness 0x01020304)");
    if (field[kFieldEndianness] != kEndianness)
        return fail(LC_ERROR_INVALID_ARGUMENT, "endianness is 0x%08x, not 0x%08x", field[kFieldEndianness],
                    kEndianness);

    lc_pixel_format format = LC_FORMAT_COUNT;
    for (int f = 0; f < LC_FORMAT_COUNT; ++f)
        if (ktx_format(lc_pixel_format(f)).gl_internal_format == field[kFieldGlInternalFormat])
            format = lc_pixel_format(f);
    if (format == LC_FORMAT_COUNT)
        return fail(LC_ERROR_INVALID_ARGUMENT,
                    "glInternalFormat 0x%04x is not supported (RGBA8, RGBA16F, ASTC 4x4 or ASTC 8x8 LDR)",
                    field[kFieldGlInternalFormat]);
    const KtxFormat expected = ktx_format(format);
    const struct {
        Field field;
        const char* name;
        uint32_t value;
    } format_fields[] = {{kFieldGlType, "glType", expected.gl_type},
                         {kFieldGlTypeSize, "glTypeSize", expected.gl_type_size},
                         {kFieldGlFormat, "glFormat", expected.gl_format},
                         {kFieldGlBaseInternalFormat, "glBaseInternalFormat", expected.gl_base_internal_format}};
    for (const auto& f : format_fields)
        if (field[f.field] != f.value)
            return fail(LC_ERROR_INVALID_ARGUMENT, "%s is 0x%x, but glInternalFormat %s needs 0x%x", f.name,
                        field[f.field], pixel_format(format)->name, f.value);

    const uint32_t width = field[kFieldPixelWidth], height = field[kFieldPixelHeight];
    if (width == 0 || width > LC_MAX_IMAGE_SIZE)
        return fail(LC_ERROR_INVALID_ARGUMENT, "pixelWidth %u is outside 1..%u", width, LC_MAX_IMAGE_SIZE);
    if (height != width)
        return fail(LC_ERROR_INVALID_ARGUMENT, "faces are %ux%u (pixelWidth x pixelHeight), not square", width, height);
    if (field[kFieldPixelDepth] != 0)
        return fail(LC_ERROR_INVALID_ARGUMENT, "pixelDepth is %u; a cubemap's is 0", field[kFieldPixelDepth]);
    if (field[kFieldArrayElements] != 0)
        return fail(LC_ERROR_INVALID_ARGUMENT, "numberOfArrayElements is %u; cubemap arrays are not supported",
                    field[kFieldArrayElements]);
    if (field[kFieldFaces] != 6)
        return fail(LC_ERROR_INVALID_ARGUMENT, "numberOfFaces is %u; a cubemap has 6", field[kFieldFaces]);
    const uint32_t levels = field[kFieldMipLevels];
    if (levels > full_mip_levels(width))
        return fail(LC_ERROR_INVALID_ARGUMENT, "numberOfMipmapLevels %u is more than %u, the full chain of %ux%u faces",
                    levels, full_mip_levels(width), width, width);
    if (levels == 0 && pixel_format(format)->block)
        return fail(LC_ERROR_INVALID_ARGUMENT, "numberOfMipmapLevels is 0 (generate the chain), impossible for %s",
                    pixel_format(format)->name);

    const uint64_t key_value_bytes = field[kFieldKeyValueBytes];
    if (key_value_bytes % 4 != 0)
        return fail(LC_ERROR_INVALID_ARGUMENT, "bytesOfKeyValueData %llu is not a multiple of 4", ull(key_value_bytes));
    if (kKtxHeaderBytes + key_value_bytes > file_bytes)
        return fail(LC_ERROR_INVALID_ARGUMENT, "bytesOfKeyValueData %llu runs past the end of the %llu-byte file",
                    ull(key_value_bytes), ull(file_bytes));

    KtxLayout result;
    result.format = format;
    result.size = width;
    result.levels = levels ? levels : 1;
    result.generate_mips = levels == 0;
    result.key_value_bytes = key_value_bytes;
    result.file_bytes = kKtxHeaderBytes + key_value_bytes;
    for (uint32_t level = 0; level < result.levels; ++level)
        result.file_bytes += 4 + 6 * padded(level_bytes(*pixel_format(format), width, level));
    if (result.file_bytes > file_bytes)
        return fail(LC_ERROR_IO, "truncated: the header describes %llu bytes, the file has %llu",
                    ull(result.file_bytes), ull(file_bytes));
    if (result.file_bytes < file_bytes)
        return fail(LC_ERROR_INVALID_ARGUMENT, "%llu bytes after the last mip level (the header describes %llu)",
                    ull(file_bytes - result.file_bytes), ull(result.file_bytes));
    *layout = result;
    return {};
}

KtxStatus parse_ktx(const uint8_t* bytes, size_t size, KtxLayout* layout, CubemapImage* out) {
    KtxLayout l;
    if (KtxStatus s = read_ktx_header(bytes, size, size, &l); !s.ok()) return s;
    const PixelFormat& format = *pixel_format(l.format);

    // The header check proved that every level below fits in `size`.
    FaceLevels faces[6];
    size_t offset = kKtxHeaderBytes + size_t(l.key_value_bytes);
    for (uint32_t level = 0; level < l.levels; ++level) {
        const size_t face_bytes = level_bytes(format, l.size, level);
        const uint32_t image_size = read_u32(bytes + offset);
        if (image_size != face_bytes) {
            const uint32_t s = level_size(l.size, level);
            return fail(LC_ERROR_INVALID_ARGUMENT, "level %u: imageSize is %u, but a %ux%u %s face is %zu bytes", level,
                        image_size, s, s, format.name, face_bytes);
        }
        offset += 4;
        for (int f = 0; f < 6; ++f) {
            HostBuffer face;
            if (!face.assign(*out->allocator, bytes + offset, face_bytes))
                return fail(LC_ERROR_OUT_OF_MEMORY, "out of memory: level %u face %s (%zu bytes)", level,
                            kCubeFaces[f].name, face_bytes);
            if (l.format == LC_FORMAT_RGBA16F && has_non_finite_half(face.data(), face.size() / 2))
                return fail(LC_ERROR_INVALID_ARGUMENT, "level %u face %s holds a NaN or infinite half float", level,
                            kCubeFaces[f].name);
            faces[f].push_back(std::move(face));  // the header check bounds the levels
            offset += size_t(padded(face_bytes));
        }
    }

    out->size = l.size;
    out->format = l.format;
    out->mip_levels = l.levels;
    for (int f = 0; f < 6; ++f) out->faces[f] = std::move(faces[f]);
    *layout = l;
    return {};
}

bool write_ktx(const CubemapImage& cubemap, KtxWriteFn write, void* write_user, lc_progress_fn progress,
               void* progress_user) {
    const KtxFormat f = ktx_format(cubemap.format);
    uint32_t fields[kFieldCount] = {};  // depth, array elements and key/value bytes stay 0
    fields[kFieldEndianness] = kEndianness;
    fields[kFieldGlType] = f.gl_type;
    fields[kFieldGlTypeSize] = f.gl_type_size;
    fields[kFieldGlFormat] = f.gl_format;
    fields[kFieldGlInternalFormat] = f.gl_internal_format;
    fields[kFieldGlBaseInternalFormat] = f.gl_base_internal_format;
    fields[kFieldPixelWidth] = fields[kFieldPixelHeight] = cubemap.size;
    fields[kFieldFaces] = 6;
    fields[kFieldMipLevels] = cubemap.mip_levels;
    uint8_t header[kKtxHeaderBytes];
    std::memcpy(header, kIdentifier, sizeof kIdentifier);
    for (int i = 0; i < kFieldCount; ++i) put_u32(header + sizeof kIdentifier + 4 * i, fields[i]);
    if (!write(header, sizeof header, write_user)) return false;

    const uint8_t zeros[4] = {0, 0, 0, 0};
    const uint32_t total = 6 * cubemap.mip_levels;
    uint32_t done = 0;
    for (uint32_t level = 0; level < cubemap.mip_levels; ++level) {
        const size_t face_bytes = level_bytes(*pixel_format(cubemap.format), cubemap.size, level);
        uint8_t image_size[4];
        put_u32(image_size, uint32_t(face_bytes));
        if (!write(image_size, 4, write_user)) return false;
        for (int face = 0; face < 6; ++face) {
            const HostBuffer& data = cubemap.faces[face][level];
            if (!write(data.data(), data.size(), write_user)) return false;
            const size_t padding = size_t(padded(face_bytes) - face_bytes);
            if (padding && !write(zeros, padding, write_user)) return false;
            if (progress) progress("write KTX", ++done, total, progress_user);
        }
    }
    return true;
}

}  // namespace lc::detail
