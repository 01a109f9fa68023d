// A cubemap's pixels on the CPU, with no GL: six faces, each a mip chain.
// The module keeps one per cubemap (for context loss and saving); the mip
// filters, the KTX reader and writer and the image files work on it.
#pragma once

#include <cstdint>
#include <utility>

#include "core/host_memory.h"
#include "localcube/localcube.h"

namespace lc::detail {

// The longest mip chain: that of an LC_MAX_IMAGE_SIZE face (16384 down to 1).
constexpr uint32_t kMaxMipLevels = 15;
static_assert(LC_MAX_IMAGE_SIZE >> (kMaxMipLevels - 1) == 1, "kMaxMipLevels is the chain of LC_MAX_IMAGE_SIZE");

// One face's levels, level 0 first: a fixed list, so that keeping a chain
// never allocates (only the levels' own buffers do).
class FaceLevels {
public:
    FaceLevels() = default;
    FaceLevels(const FaceLevels&) = delete;
    FaceLevels& operator=(const FaceLevels&) = delete;
    FaceLevels(FaceLevels&& other) noexcept { *this = std::move(other); }
    FaceLevels& operator=(FaceLevels&& other) noexcept {
        if (this != &other) {
            for (uint32_t i = 0; i < kMaxMipLevels; ++i) levels_[i] = std::move(other.levels_[i]);
            count_ = other.count_;
            other.count_ = 0;
        }
        return *this;
    }

    // Adds the next level. False (and nothing added) when the face already
    // holds kMaxMipLevels, which no face of a checked size reaches.
    bool push_back(HostBuffer level) {
        if (count_ == kMaxMipLevels) return false;
        levels_[count_++] = std::move(level);
        return true;
    }
    // Keeps the first `count` levels (never more than it holds), freeing the rest.
    void resize(uint32_t count) {
        while (count_ > count) levels_[--count_].reset();
    }
    void clear() { resize(0); }

    uint32_t size() const { return count_; }
    bool empty() const { return count_ == 0; }
    HostBuffer& operator[](uint32_t level) { return levels_[level]; }
    const HostBuffer& operator[](uint32_t level) const { return levels_[level]; }
    HostBuffer& back() { return levels_[count_ - 1]; }
    const HostBuffer& back() const { return levels_[count_ - 1]; }
    HostBuffer* begin() { return levels_; }
    HostBuffer* end() { return levels_ + count_; }
    const HostBuffer* begin() const { return levels_; }
    const HostBuffer* end() const { return levels_ + count_; }

private:
    HostBuffer levels_[kMaxMipLevels];
    uint32_t count_ = 0;
};

struct CubemapImage {
    uint32_t size = 0;  // level 0 face size
    uint32_t mip_levels = 1;
    lc_pixel_format format = LC_FORMAT_RGBA8;
    // faces[f][level]: every level, tightly packed texels or ASTC blocks,
    // from `allocator`.
    FaceLevels faces[LC_FACE_COUNT];
    // Where the pixels come from: a context's (the host's callbacks), or
    // malloc for images made outside one. Mips and parsers allocate here.
    const HostAllocator* allocator = &default_host_allocator();

    // The bytes of every face and level.
    uint64_t bytes() const {
        uint64_t total = 0;
        for (const auto& face : faces)
            for (const HostBuffer& level : face) total += level.size();
        return total;
    }
};

}  // namespace lc::detail
