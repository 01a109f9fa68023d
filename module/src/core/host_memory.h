// Every CPU allocation of the module, through the host's
// lc_allocation_callbacks, so that running out is an error the call
// returns, never an abort: the module builds without exceptions, so a
// failed operator new (and so any std container) would terminate. Hence
// these few containers, each of which says when it could not allocate:
//   HostArray<T>      a fixed-size buffer of trivial T (pixels, arrays);
//   HostVector<T>     a growable array (pools, lists, level chains);
//   HostString        a growable NUL-terminated string (labels, sources);
//   HostPtr<T>        one object (host_new), the handles' objects.
// tests/check_allocations.cmake fails the build's tests if any other object
// of the module references operator new or malloc.
// A leaf like log.h: every layer above math/ may hold these.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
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

// A growable array from a HostAllocator, std::vector's subset the module
// needs. Every call that may allocate returns false when the allocator
// refuses, and then leaves the contents as they were.
template <typename T>
class HostVector {
    static_assert(std::is_nothrow_move_constructible_v<T>, "moved when it grows, which must not fail");
    static_assert(alignof(T) <= alignof(std::max_align_t), "the host's alloc_fn aligns to max_align_t");

public:
    explicit HostVector(const HostAllocator& allocator = default_host_allocator()) : allocator_(&allocator) {}
    HostVector(const HostVector&) = delete;
    HostVector& operator=(const HostVector&) = delete;
    HostVector(HostVector&& other) noexcept : allocator_(other.allocator_) { swap(other); }
    HostVector& operator=(HostVector&& other) noexcept {
        if (this != &other) {
            release();
            allocator_ = other.allocator_;
            swap(other);
        }
        return *this;
    }
    ~HostVector() { release(); }

    // Room for `capacity` elements without another allocation.
    bool reserve(size_t capacity) {
        if (capacity <= capacity_) return true;
        if (capacity > SIZE_MAX / sizeof(T)) {
            allocator_->failed_bytes = SIZE_MAX;
            return false;
        }
        T* grown = static_cast<T*>(allocator_->allocate(capacity * sizeof(T)));
        if (!grown) return false;
        for (size_t i = 0; i < size_; ++i) {
            new (grown + i) T(std::move(data_[i]));
            data_[i].~T();
        }
        allocator_->release(data_);
        data_ = grown;
        capacity_ = capacity;
        return true;
    }
    bool push_back(T value) {
        if (size_ == capacity_ && !reserve(capacity_ ? 2 * capacity_ : 4)) return false;
        new (data_ + size_) T(std::move(value));
        ++size_;
        return true;
    }
    // Grows with value-initialised elements, or shrinks.
    bool resize(size_t count) {
        if (!reserve(count)) return false;
        while (size_ < count) new (data_ + size_++) T();
        while (size_ > count) data_[--size_].~T();
        return true;
    }
    void pop_back() { data_[--size_].~T(); }
    void clear() { resize(0); }

    T* data() { return data_; }
    const T* data() const { return data_; }
    size_t size() const { return size_; }
    size_t capacity() const { return capacity_; }
    bool empty() const { return size_ == 0; }
    T& operator[](size_t i) { return data_[i]; }
    const T& operator[](size_t i) const { return data_[i]; }
    T& back() { return data_[size_ - 1]; }
    const T& back() const { return data_[size_ - 1]; }
    T* begin() { return data_; }
    T* end() { return data_ + size_; }
    const T* begin() const { return data_; }
    const T* end() const { return data_ + size_; }
    const HostAllocator& allocator() const { return *allocator_; }

private:
    void swap(HostVector& other) {
        std::swap(data_, other.data_);
        std::swap(size_, other.size_);
        std::swap(capacity_, other.capacity_);
    }
    void release() {
        clear();
        allocator_->release(data_);
        data_ = nullptr;
        capacity_ = 0;
    }

    T* data_ = nullptr;
    size_t size_ = 0;
    size_t capacity_ = 0;
    const HostAllocator* allocator_;
};

// A NUL-terminated string from a HostAllocator. c_str() is "" while empty.
// A call that cannot allocate returns false and leaves the text as it was.
class HostString {
public:
    explicit HostString(const HostAllocator& allocator = default_host_allocator()) : chars_(allocator) {}

    bool assign(const char* text);  // NULL means ""
    bool append(const char* text) { return append(text, text ? std::strlen(text) : 0); }
    bool append(const char* text, size_t length);
    bool append(const HostString& text) { return append(text.c_str(), text.size()); }
    bool appendf(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void clear() { chars_.clear(); }

    const char* c_str() const { return chars_.empty() ? "" : chars_.data(); }
    size_t size() const { return chars_.empty() ? 0 : chars_.size() - 1; }
    bool empty() const { return size() == 0; }
    bool operator==(const char* text) const { return std::strcmp(c_str(), text ? text : "") == 0; }

private:
    HostVector<char> chars_;  // the text and its NUL, or nothing
};

// One object from a HostAllocator, destroyed and freed with it: what
// std::unique_ptr is to operator new. Made by host_new.
template <typename T>
class HostPtr {
public:
    HostPtr() = default;
    HostPtr(const HostPtr&) = delete;
    HostPtr& operator=(const HostPtr&) = delete;
    HostPtr(HostPtr&& other) noexcept { *this = std::move(other); }
    HostPtr& operator=(HostPtr&& other) noexcept {
        if (this != &other) {
            reset();
            std::swap(object_, other.object_);
            std::swap(allocator_, other.allocator_);
        }
        return *this;
    }
    ~HostPtr() { reset(); }

    void reset() {
        if (!object_) return;
        object_->~T();
        allocator_->release(object_);
        object_ = nullptr;
    }
    T* get() const { return object_; }
    T* operator->() const { return object_; }
    T& operator*() const { return *object_; }
    explicit operator bool() const { return object_ != nullptr; }

private:
    template <typename U, typename... Args>
    friend HostPtr<U> host_new(const HostAllocator& allocator, Args&&... args);
    T* object_ = nullptr;
    const HostAllocator* allocator_ = nullptr;
};

// A T constructed in memory from `allocator`; empty when it refuses.
template <typename T, typename... Args>
HostPtr<T> host_new(const HostAllocator& allocator, Args&&... args) {
    static_assert(alignof(T) <= alignof(std::max_align_t), "the host's alloc_fn aligns to max_align_t");
    HostPtr<T> out;
    void* memory = allocator.allocate(sizeof(T));
    if (!memory) return out;
    out.object_ = new (memory) T(std::forward<Args>(args)...);
    out.allocator_ = &allocator;
    return out;
}

}  // namespace lc::detail
