#include <gtest/gtest.h>

#include "core/handle_pool.h"
#include "support/counting_allocator.h"

namespace lc::detail {
namespace {

using Pool = HandlePool<int>;

HostPtr<int> object(int value) { return host_new<int>(default_host_allocator(), value); }

TEST(HandlePool, LiveHandlesResolveAndZeroNeverDoes) {
    Pool pool(default_host_allocator(), 7);
    const uint32_t a = pool.insert(object(1));
    const uint32_t b = pool.insert(object(2));
    ASSERT_NE(a, 0u);
    ASSERT_NE(b, 0u);
    EXPECT_NE(a, b);
    EXPECT_EQ(*pool.get(a), 1);
    EXPECT_EQ(*pool.get(b), 2);
    EXPECT_EQ(pool.get(0), nullptr);
    EXPECT_EQ(pool.live_count(), 2u);
}

TEST(HandlePool, DestroyedHandleIsStaleEvenWhenItsSlotIsReused) {
    Pool pool(default_host_allocator(), 7);
    const uint32_t a = pool.insert(object(1));
    EXPECT_TRUE(pool.erase(a));
    EXPECT_EQ(pool.get(a), nullptr);
    EXPECT_FALSE(pool.erase(a)) << "double destroy must be refused";
    const uint32_t c = pool.insert(object(3));
    EXPECT_EQ(c & 0xFFFF, a & 0xFFFF) << "the slot is reused";
    EXPECT_NE(c, a) << "with a new generation";
    EXPECT_EQ(pool.get(a), nullptr);
    EXPECT_EQ(*pool.get(c), 3);
}

TEST(HandlePool, GenerationWrapsAroundWithoutEverBeingZero) {
    Pool pool(default_host_allocator(), 0xFFFE);
    uint32_t id = pool.insert(object(0));
    for (int i = 0; i < 5; ++i) {
        ASSERT_NE(id >> 16, 0u) << "generation 0 would make id 0 possible";
        ASSERT_TRUE(pool.erase(id));
        id = pool.insert(object(i));
    }
    EXPECT_NE(pool.get(id), nullptr);
}

TEST(HandlePool, HandleOfAnotherPoolIsForeign) {
    Pool mine(default_host_allocator(), 1000), theirs(default_host_allocator(), 2000);
    const uint32_t ours = mine.insert(object(1));
    const uint32_t foreign = theirs.insert(object(2));
    EXPECT_EQ(ours & 0xFFFF, foreign & 0xFFFF) << "same slot index";
    EXPECT_EQ(mine.get(foreign), nullptr);
    EXPECT_EQ(theirs.get(ours), nullptr);
}

TEST(HandlePool, IndexOutOfRangeIsRejected) {
    Pool pool(default_host_allocator(), 5);
    pool.insert(object(1));
    EXPECT_EQ(pool.get((5u << 16) | 4000u), nullptr);
}

TEST(HandlePool, FullPoolRefusesAndSaysSoBeforehand) {
    Pool pool(default_host_allocator(), 1);
    for (uint32_t i = 0; i < Pool::kMaxSlots; ++i) ASSERT_NE(pool.insert(object(int(i))), 0u);
    EXPECT_TRUE(pool.full());
    EXPECT_EQ(pool.insert(object(0)), 0u);
    EXPECT_EQ(pool.live_count(), Pool::kMaxSlots);
}

TEST(HandlePool, ReserveMakesRoomSoThatInsertAndEraseCannotFail) {
    lc_test::CountingAllocator host;
    HostAllocator allocator;
    allocator.callbacks = host.callbacks();
    {
        HandlePool<int> pool(allocator, 3);
        host.refusing = true;
        EXPECT_FALSE(pool.reserve()) << "the host refused the slots";
        EXPECT_FALSE(pool.full()) << "so out of memory, not full";
        EXPECT_EQ(pool.insert(object(1)), 0u);
        host.refusing = false;
        ASSERT_TRUE(pool.reserve());
        const uint64_t after_reserve = host.requests;
        host.refusing = true;
        uint32_t ids[4];
        for (int i = 0; i < 4; ++i) ASSERT_NE(ids[i] = pool.insert(object(i)), 0u) << "within the reserved room";
        for (uint32_t id : ids) EXPECT_TRUE(pool.erase(id)) << "erase never allocates";
        EXPECT_EQ(host.requests, after_reserve) << "no request at all within the reserved room";
        host.refusing = false;
        EXPECT_EQ(*pool.get(pool.insert(object(9))), 9) << "a freed slot is reused";
    }
    EXPECT_EQ(host.live(), 0u) << "the pool frees its slots";
}

}  // namespace
}  // namespace lc::detail
