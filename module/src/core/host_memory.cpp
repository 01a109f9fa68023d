#include "core/host_memory.h"

#include <cstdlib>

namespace lc::detail {

void* HostAllocator::allocate(size_t bytes) const {
    // Every element type the module stores (floats, vec4s, texels) needs at
    // most the alignment malloc gives.
    void* pointer = callbacks.alloc_fn ? callbacks.alloc_fn(bytes, alignof(std::max_align_t), callbacks.user_data)
                                       : std::malloc(bytes);
    if (!pointer) failed_bytes = bytes;
    return pointer;
}

void HostAllocator::release(void* pointer) const {
    if (!pointer) return;
    if (callbacks.free_fn)
        callbacks.free_fn(pointer, callbacks.user_data);
    else
        std::free(pointer);
}

const HostAllocator& default_host_allocator() {
    static const HostAllocator allocator;
    return allocator;
}

}  // namespace lc::detail
