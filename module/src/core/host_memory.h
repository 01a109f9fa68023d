// The module's bulk CPU memory (pixels, mip chains, mesh arrays, decode and
// readback buffers), allocated through the host's lc_allocation_callbacks
// so that running out is an error the call returns, never an abort: the
// module builds without exceptions, so a failed operator new terminates.
// A leaf like log.h: every layer above math/ may hold these buffers.
// Small bookkeeping (std::string labels, pools, the program cache) still
// uses operator new.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "localcube/localcube.h"

namespace lc::detail {

// The host's callbacks (or malloc and free), and the size of the last
// allocation they refused, for the failing call's one log line.
struct HostAllocator {
    lc_allocation_callbacks callbacks{};  // both set, or both 0 for malloc/free
    mutable size_t failed_bytes = 0;

    void* allocate(size_t bytes) const;  // nullptr on failure (failed_bytes set)
    void release(void* pointer) const;
};

// malloc and free: what a zeroed lc_allocation_callbacks means, and what
// images made outside a context (tests, tools) use.
const HostAllocator& default_host_allocator();

// An owning array of trivially copyable T from a HostAllocator: move-only,
// freed when it goes. Its allocation can fail, and says so (allocate()
// returns false); nothing else of it allocates.
template <typename T>
class HostArray {
    static_assert(std::is_trivially_copyable_v<T>, "moved and copied as bytes, never constructed");
    static_assert(alignof(T) <= alignof(std::max_align_t), "the host's alloc_fn aligns to max_align_t");

public:
    HostArray() = default;
    HostArray(const HostArray&) = delete;
    HostArray& operator=(const HostArray&) = delete;
    HostArray(HostArray&& other) noexcept { *this = std::move(other); }
    HostArray& operator=(HostArray&& other) noexcept {
        if (this != &other) {
            reset();
            std::swap(data_, other.data_);
            std::swap(size_, other.size_);
            std::swap(allocator_, other.allocator_);
        }
        return *this;
    }
    ~HostArray() { reset(); }

    // Replaces the contents by `count` uninitialised elements from `allocator`;
    // false (and empty) when it refuses. Count 0 allocates nothing.
    bool allocate(const HostAllocator& allocator, size_t count) {
        reset();
        allocator_ = &allocator;
        if (count == 0) return true;
        if (count > SIZE_MAX / sizeof(T)) {
            allocator.failed_bytes = SIZE_MAX;
            return false;
        }
        data_ = static_cast<T*>(allocator.allocate(count * sizeof(T)));
        if (!data_) return false;
        size_ = count;
        return true;
    }
    // allocate() and a copy of `count` elements at `source`.
    bool assign(const HostAllocator& allocator, const T* source, size_t count) {
        if (!allocate(allocator, count)) return false;
        if (count) std::memcpy(data_, source, count * sizeof(T));
        return true;
    }
    void reset() {
        if (data_) allocator_->release(data_);
        data_ = nullptr;
        size_ = 0;
    }

    T* data() { return data_; }
    const T* data() const { return data_; }
    size_t size() const { return size_; }
    size_t bytes() const { return size_ * sizeof(T); }
    bool empty() const { return size_ == 0; }
    T& operator[](size_t i) { return data_[i]; }
    const T& operator[](size_t i) const { return data_[i]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }
    // The allocator it came from (the default before any allocate()).
    const HostAllocator& allocator() const { return allocator_ ? *allocator_ : default_host_allocator(); }

    // Same length and bytes (for tests and checks, not hot paths).
    bool operator==(const HostArray& other) const {
        return size_ == other.size_ && (size_ == 0 || std::memcmp(data_, other.data_, bytes()) == 0);
    }
    bool operator!=(const HostArray& other) const { return !(*this == other); }

private:
    T* data_ = nullptr;
    size_t size_ = 0;
    const HostAllocator* allocator_ = nullptr;
};

using HostBuffer = HostArray<uint8_t>;

}  // namespace lc::detail
