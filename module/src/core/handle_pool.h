// Generation-checked object pool behind the C API's handles.
//
// A handle id packs a slot index (low 16 bits) and that slot's generation
// (high 16 bits). Destroying an object bumps its slot's generation, so every
// handle to it goes stale. Generations start at a seed of the owning context
// and object type, which makes handles from another context or pool fail the
// check too (unless the 16-bit generations collide). Generation 0 is skipped,
// so id 0 is never valid.
//
// Slots and the free list live in the host's memory. reserve() makes the
// room first, so that inserting the object a call has made (with its GL
// objects) cannot fail after the fact, and erase() never allocates.
#pragma once

#include <cstdint>

#include "core/host_memory.h"

namespace lc::detail {

template <typename T>
class HandlePool {
public:
    static constexpr uint32_t kMaxSlots = 0xFFFF;

    explicit HandlePool(const HostAllocator& allocator, uint16_t generation_seed = 1)
        : slots_(allocator), free_(allocator), seed_(generation_seed ? generation_seed : 1) {}

    bool full() const { return free_.empty() && slots_.size() >= kMaxSlots; }

    // Room for one more object: after it returns true the next insert()
    // cannot fail. False when the pool is full or the host's allocator
    // refuses (full() tells which).
    bool reserve() {
        if (!free_.empty() || slots_.size() < slots_.capacity()) return true;
        if (slots_.size() >= kMaxSlots) return false;
        size_t capacity = slots_.size() + slots_.size() / 2 + 4;
        if (capacity > kMaxSlots) capacity = kMaxSlots;
        // free_ first and never smaller than slots_, so erase() has room.
        return free_.reserve(capacity) && slots_.reserve(capacity);
    }

    // Takes ownership of `object`; returns its handle id, or 0 (and destroys
    // the object) without a successful reserve() first.
    uint32_t insert(HostPtr<T> object) {
        if (!reserve()) return 0;
        uint32_t index;
        if (!free_.empty()) {
            index = free_.back();
            free_.pop_back();
        } else {
            index = uint32_t(slots_.size());
            slots_.push_back(Slot{HostPtr<T>(), seed_});
        }
        slots_[index].object = std::move(object);
        return (uint32_t(slots_[index].generation) << 16) | index;
    }

    // The object of a live handle, or nullptr for 0, stale or foreign ids.
    T* get(uint32_t id) const {
        const uint32_t index = id & 0xFFFF;
        const uint16_t generation = uint16_t(id >> 16);
        if (generation == 0 || index >= slots_.size()) return nullptr;
        const Slot& slot = slots_[index];
        return slot.generation == generation ? slot.object.get() : nullptr;
    }

    // Destroys the object of a live handle. Returns false if the id is not live.
    bool erase(uint32_t id) {
        if (!get(id)) return false;
        Slot& slot = slots_[id & 0xFFFF];
        slot.object.reset();
        slot.generation = uint16_t(slot.generation + 1);
        if (slot.generation == 0) slot.generation = 1;
        free_.push_back(id & 0xFFFF);  // within the capacity reserve() gave it
        return true;
    }

    // Calls fn(T&) for every live object.
    template <typename Fn>
    void for_each(Fn&& fn) {
        for (Slot& slot : slots_)
            if (slot.object) fn(*slot.object);
    }

    template <typename Fn>
    void for_each(Fn&& fn) const {
        for (const Slot& slot : slots_)
            if (slot.object) fn(*slot.object);
    }

    uint32_t live_count() const { return uint32_t(slots_.size() - free_.size()); }

private:
    struct Slot {
        HostPtr<T> object;
        uint16_t generation;
    };
    HostVector<Slot> slots_;
    HostVector<uint32_t> free_;  // capacity >= slots_'s, so erase() cannot fail
    uint16_t seed_;
};

}  // namespace lc::detail
