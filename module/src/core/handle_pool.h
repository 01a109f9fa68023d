// Generation-checked object pool behind the C API's handles.
//
// A handle id packs a slot index (low 16 bits) and that slot's generation
// (high 16 bits). Destroying an object bumps its slot's generation, so every
// handle to it goes stale. Generations start at a seed of the owning context
// and object type, which makes handles from another context or pool fail the
// check too (unless the 16-bit generations collide). Generation 0 is skipped,
// so id 0 is never valid.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace lc::detail {

template <typename T>
class HandlePool {
public:
    static constexpr uint32_t kMaxSlots = 0xFFFF;

    explicit HandlePool(uint16_t generation_seed = 1) : seed_(generation_seed ? generation_seed : 1) {}

    bool full() const { return free_.empty() && slots_.size() >= kMaxSlots; }

    // Takes ownership of `object`; returns its handle id, or 0 when the pool
    // is full (check full() first to keep the object).
    uint32_t insert(std::unique_ptr<T> object) {
        uint32_t index;
        if (!free_.empty()) {
            index = free_.back();
            free_.pop_back();
        } else {
            if (slots_.size() >= kMaxSlots) return 0;
            index = uint32_t(slots_.size());
            slots_.push_back(Slot{nullptr, seed_});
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
        free_.push_back(id & 0xFFFF);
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
        std::unique_ptr<T> object;
        uint16_t generation;
    };
    std::vector<Slot> slots_;
    std::vector<uint32_t> free_;
    uint16_t seed_;
};

}  // namespace lc::detail
