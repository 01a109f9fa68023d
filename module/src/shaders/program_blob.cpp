#include "shaders/program_blob.h"

#include <algorithm>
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

// Copies `size` bytes to `*at` and moves it past them.
void put(uint8_t** at, const void* bytes, size_t size) {
    std::memcpy(*at, bytes, size);
    *at += size;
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

bool write_program_blob(const HostAllocator& allocator, uint64_t driver_hash, const BlobEntry* entries, size_t count,
                        HostBuffer* out) {
    size_t size = sizeof(Header);
    for (size_t i = 0; i < count; ++i) size += sizeof(EntryHeader) + entries[i].length;
    if (!out->allocate(allocator, size)) return false;
    uint8_t* at = out->data();
    Header h{kMagic, kLayoutVersion, LC_API_VERSION, uint32_t(count), driver_hash, 0};
    h.checksum = fnv1a(&h, offsetof(Header, checksum));
    put(&at, &h, sizeof h);
    for (size_t i = 0; i < count; ++i) {
        const BlobEntry& e = entries[i];
        EntryHeader record{uint32_t(e.kind), e.key, e.format, e.length, e.source_hash, 0};
        record.checksum = entry_checksum(record, e.binary);
        put(&at, &record, sizeof record);
        put(&at, e.binary, e.length);
    }
    return true;
}

lc_result read_program_blob(const void* data, size_t size, uint64_t driver_hash, HostVector<BlobEntry>* entries,
                            Reason* why) {
    entries->clear();
    // Every failure's reason in `why`, and no entry kept.
    auto fail = [&]() {
        entries->clear();
        return LC_ERROR_INVALID_ARGUMENT;
    };
    const auto* bytes = static_cast<const uint8_t*>(data);
    Header h;
    if (size < sizeof h) return why->set("it is shorter than its header (%zu bytes)", size), fail();
    std::memcpy(&h, bytes, sizeof h);
    if (h.magic != kMagic) return why->set("it is not a localcube program cache (wrong magic)"), fail();
    if (h.checksum != fnv1a(&h, offsetof(Header, checksum)))
        return why->set("its header is corrupt (checksum)"), fail();
    if (h.layout_version != kLayoutVersion || h.api_version != LC_API_VERSION)
        return why->set("it was written by another localcube version"), fail();
    if (h.driver_hash != driver_hash)
        return why->set("it was written by another GL driver (renderer or version)"), fail();
    // Room for every entry up front, so that reading never fails half way;
    // no more than the blob's bytes can hold, whatever its header claims.
    if (!entries->reserve(std::min<size_t>(h.entry_count, (size - sizeof h) / sizeof(EntryHeader))))
        return LC_ERROR_OUT_OF_MEMORY;
    size_t at = sizeof h;
    for (uint32_t i = 0; i < h.entry_count; ++i) {
        EntryHeader e;
        if (size - at < sizeof e) return why->set("it is truncated (entry %u)", i), fail();
        std::memcpy(&e, bytes + at, sizeof e);
        at += sizeof e;
        if (e.kind > uint32_t(BlobProgramKind::kFilterLobe)) return why->set("entry %u is corrupt", i), fail();
        if (size - at < e.length) return why->set("it is truncated (entry %u's binary)", i), fail();
        if (e.length == 0 || entry_checksum(e, bytes + at) != e.checksum)
            return why->set("entry %u is corrupt (checksum)", i), fail();
        entries->push_back(BlobEntry{BlobProgramKind(e.kind), e.key, e.format, e.source_hash, bytes + at, e.length});
        at += e.length;
    }
    if (at != size) return why->set("it has %zu bytes after its last entry", size - at), fail();
    return LC_OK;
}

}  // namespace lc::detail
