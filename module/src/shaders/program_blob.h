// The layout of the program-binary blob lc_program_cache_save writes and
// lc_program_cache_load reads. No GL here: the blob is bytes, checked
// field by field before anything of it reaches the driver.
//
//   header  magic "LCPB", layout version, LC_API_VERSION, entry count,
//           hash of the driver's vendor, renderer and version strings,
//           checksum of the header's bytes before it
//   entries one after another: kind (surface variant or fixed pass),
//           variant key, GL binary format, length, hash of the program's
//           GLSL sources, checksum of those fields and the binary, then
//           the binary's bytes
//
// Integers are stored as this machine holds them: a blob is only ever good
// for the driver (hence the machine) that wrote it, and a byte-swapped one
// fails the magic.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/host_memory.h"
#include "core/log.h"
#include "localcube/localcube.h"

namespace lc::detail {

// FNV-1a, 64 bits: the blob's hashes and checksums (corruption, not malice).
uint64_t fnv1a(const void* data, size_t size, uint64_t seed = 0xcbf29ce484222325ull);

// A surface variant, or a fixed pass (FixedPass + 1).
enum class BlobProgramKind : uint32_t { kSurface = 0, kDepth = 1, kFilterLobe = 2 };

struct BlobEntry {
    BlobProgramKind kind = BlobProgramKind::kSurface;
    uint32_t key = 0;                 // the surface variant's key; 0 for a fixed pass
    uint32_t format = 0;              // GL's binary format, as glGetProgramBinary gave it
    uint64_t source_hash = 0;         // of the GLSL it was built from (program_source_hash)
    const uint8_t* binary = nullptr;  // into the blob (reading) or the writer's program (writing)
    uint32_t length = 0;
};

// The blob of `entries` for the driver of `driver_hash`, in memory from
// `allocator`; false (and `out` empty) if it refuses.
bool write_program_blob(const HostAllocator& allocator, uint64_t driver_hash, const BlobEntry* entries, size_t count,
                        HostBuffer* out);

// Reads `data` into `entries` (pointing into it; their memory from the
// vector's allocator). LC_OK if it is a whole, intact blob of this module
// version for the driver of `driver_hash`; LC_ERROR_INVALID_ARGUMENT if it
// is not, and `why` says what is wrong with it (for the one log line);
// LC_ERROR_OUT_OF_MEMORY if the entries' room was refused. `entries` is
// empty unless LC_OK.
lc_result read_program_blob(const void* data, size_t size, uint64_t driver_hash, HostVector<BlobEntry>* entries,
                            Reason* why);

}  // namespace lc::detail
