#include "shaders/program_blob.h"

#include <cstddef>
#include <cstring>

#include "localcube/localcube.h"

namespace lc::detail {

namespace {

constexpr uint32_t kMagic = 0x4250434Cu;  // "LCPB" in the bytes of a little-endian machine
constexpr uint32_t kLayoutVersion = 1;    // this file's layout; a new one makes older blobs stale

struct Header {
    uint32_t magic, layout_version, api_version, entry_count;
    uint64_t driver_hash;
    uint64_t checksum;  // of the bytes above
};
struct EntryHeader {
    uint32_t kind, key, format, length;
    uint64_t source_hash;
    uint64_t checksum;  // of the fields above and the binary's bytes
};
static_assert(sizeof(Header) == 32 && sizeof(EntryHeader) == 32, "no padding in the blob's records");

template <typename T>
void append(std::vector<uint8_t>* out, const T& value) {
    const auto* bytes = reinterpret_cast<const uint8_t*>(&value);
    out->insert(out->end(), bytes, bytes + sizeof value);
}

uint64_t entry_checksum(const EntryHeader& h, const uint8_t* binary) {
    return fnv1a(binary, h.length, fnv1a(&h, offsetof(EntryHeader, checksum)));
}

}  // namespace

uint64_t fnv1a(const void* data, size_t size, uint64_t seed) {
    const auto* bytes = static_cast<const uint8_t*>(data);
    uint64_t hash = seed;
    for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

std::vector<uint8_t> write_program_blob(uint64_t driver_hash, const std::vector<BlobEntry>& entries) {
    std::vector<uint8_t> out;
    Header h{kMagic, kLayoutVersion, LC_API_VERSION, uint32_t(entries.size()), driver_hash, 0};
    h.checksum = fnv1a(&h, offsetof(Header, checksum));
    append(&out, h);
    for (const BlobEntry& e : entries) {
        EntryHeader record{uint32_t(e.kind), e.key, e.format, e.length, e.source_hash, 0};
        record.checksum = entry_checksum(record, e.binary);
        append(&out, record);
        out.insert(out.end(), e.binary, e.binary + e.length);
    }
    return out;
}

bool read_program_blob(const void* data, size_t size, uint64_t driver_hash, std::vector<BlobEntry>* entries,
                       std::string* why) {
    entries->clear();
    auto fail = [&](std::string reason) {
        entries->clear();
        *why = std::move(reason);
        return false;
    };
    const auto* bytes = static_cast<const uint8_t*>(data);
    Header h;
    if (size < sizeof h) return fail("it is shorter than its header (" + std::to_string(size) + " bytes)");
    std::memcpy(&h, bytes, sizeof h);
    if (h.magic != kMagic) return fail("it is not a localcube program cache (wrong magic)");
    if (h.checksum != fnv1a(&h, offsetof(Header, checksum))) return fail("its header is corrupt (checksum)");
    if (h.layout_version != kLayoutVersion || h.api_version != LC_API_VERSION)
        return fail("it was written by another localcube version");
    if (h.driver_hash != driver_hash) return fail("it was written by another GL driver (renderer or version)");
    size_t at = sizeof h;
    for (uint32_t i = 0; i < h.entry_count; ++i) {
        EntryHeader e;
        if (size - at < sizeof e) return fail("it is truncated (entry " + std::to_string(i) + ")");
        std::memcpy(&e, bytes + at, sizeof e);
        at += sizeof e;
        if (e.kind > uint32_t(BlobProgramKind::kDepth)) return fail("entry " + std::to_string(i) + " is corrupt");
        if (size - at < e.length) return fail("it is truncated (entry " + std::to_string(i) + "'s binary)");
        if (e.length == 0 || entry_checksum(e, bytes + at) != e.checksum)
            return fail("entry " + std::to_string(i) + " is corrupt (checksum)");
        entries->push_back(BlobEntry{BlobProgramKind(e.kind), e.key, e.format, e.source_hash, bytes + at, e.length});
        at += e.length;
    }
    if (at != size) return fail("it has " + std::to_string(size - at) + " bytes after its last entry");
    return true;
}

}  // namespace lc::detail
