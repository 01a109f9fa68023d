// lc_allocation_callbacks for tests: they count the module's allocations
// and frees, and refuse the `fail_at`-th request (counting from 1; 0 =
// none), or every request while `refusing`.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "localcube/localcube.h"

namespace lc_test {

struct CountingAllocator {
    uint64_t requests = 0, allocations = 0, frees = 0, fail_at = 0;
    bool refusing = false;
    bool bad_alignment = false;

    lc_allocation_callbacks callbacks() {
        return lc_allocation_callbacks{&CountingAllocator::alloc, &CountingAllocator::release, this};
    }
    uint64_t live() const { return allocations - frees; }

    static void* alloc(size_t size, size_t alignment, void* user) {
        auto* a = static_cast<CountingAllocator*>(user);
        if (size == 0 || alignment == 0 || (alignment & (alignment - 1)) || alignment > alignof(std::max_align_t))
            a->bad_alignment = true;
        if (++a->requests == a->fail_at || a->refusing) return nullptr;
        ++a->allocations;
        return std::malloc(size);  // malloc's alignment is max_align_t's
    }
    static void release(void* pointer, void* user) {
        ++static_cast<CountingAllocator*>(user)->frees;
        std::free(pointer);
    }
};

}  // namespace lc_test
