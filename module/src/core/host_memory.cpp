#include "core/host_memory.h"

#include <cstdarg>
#include <cstdio>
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

bool HostString::assign(const char* text) {
    HostString copy(chars_.allocator());
    if (!copy.append(text)) return false;
    *this = std::move(copy);
    return true;
}

bool HostString::append(const char* text, size_t length) {
    const size_t old_size = size();
    if (length > SIZE_MAX - old_size - 1) {
        chars_.allocator().failed_bytes = SIZE_MAX;
        return false;
    }
    if (!chars_.resize(old_size + length + 1)) return false;
    if (length) std::memcpy(chars_.data() + old_size, text, length);
    chars_[old_size + length] = '\0';
    return true;
}

bool HostString::appendf(const char* format, ...) {
    va_list args, again;
    va_start(args, format);
    va_copy(again, args);
    const int length = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    bool ok = length >= 0;
    const size_t old_size = size();
    if (ok) ok = chars_.resize(old_size + size_t(length) + 1);
    if (ok) std::vsnprintf(chars_.data() + old_size, size_t(length) + 1, format, again);
    va_end(again);
    return ok;
}

const HostAllocator& default_host_allocator() {
    static const HostAllocator allocator;
    return allocator;
}

}  // namespace lc::detail
