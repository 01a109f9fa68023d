#include <gtest/gtest.h>

#include "core/handle_pool.h"

namespace lc::detail {
namespace {

using Pool = HandlePool<int>;

TEST(HandlePool, LiveHandlesResolveAndZeroNeverDoes) {
    Pool pool(7);
    const uint32_t a = pool.insert(std::make_unique<int>(1));
    const uint32_t b = pool.insert(std::make_unique<int>(2));
    ASSERT_NE(a, 0u);
    ASSERT_NE(b, 0u);
    EXPECT_NE(a, b);
    EXPECT_EQ(*pool.get(a), 1);
    EXPECT_EQ(*pool.get(b), 2);
    EXPECT_EQ(pool.get(0), nullptr);
    EXPECT_EQ(pool.live_count(), 2u);
}

TEST(HandlePool, DestroyedHandleIsStaleEvenWhenItsSlotIsReused) {
    Pool pool(7);
    const uint32_t a = pool.insert(std::make_unique<int>(1));
    EXPECT_TRUE(pool.erase(a));
    EXPECT_EQ(pool.get(a), nullptr);
    EXPECT_FALSE(pool.erase(a)) << "double destroy must be refused";
    const uint32_t c = pool.insert(std::make_unique<int>(3));
    EXPECT_EQ(c & 0xFFFF, a & 0xFFFF) << "the slot is reused";
    EXPECT_NE(c, a) << "with a new generation";
    EXPECT_EQ(pool.get(a), nullptr);
    EXPECT_EQ(*pool.get(c), 3);
}

TEST(HandlePool, GenerationWrapsAroundWithoutEverBeingZero) {
    Pool pool(0xFFFE);
    uint32_t id = pool.insert(std::make_unique<int>(0));
    for (int i = 0; i < 5; ++i) {
        ASSERT_NE(id >> 16, 0u) << "generation 0 would make id 0 possible";
        ASSERT_TRUE(pool.erase(id));
        id = pool.insert(std::make_unique<int>(i));
    }
    EXPECT_NE(pool.get(id), nullptr);
}

TEST(HandlePool, HandleOfAnotherPoolIsForeign) {
    Pool mine(1000), theirs(2000);
    const uint32_t ours = mine.insert(std::make_unique<int>(1));
    const uint32_t foreign = theirs.insert(std::make_unique<int>(2));
    EXPECT_EQ(ours & 0xFFFF, foreign & 0xFFFF) << "same slot index";
    EXPECT_EQ(mine.get(foreign), nullptr);
    EXPECT_EQ(theirs.get(ours), nullptr);
}

TEST(HandlePool, IndexOutOfRangeIsRejected) {
    Pool pool(5);
    pool.insert(std::make_unique<int>(1));
    EXPECT_EQ(pool.get((5u << 16) | 4000u), nullptr);
}

TEST(HandlePool, FullPoolRefusesAndSaysSoBeforehand) {
    Pool pool(1);
    for (uint32_t i = 0; i < Pool::kMaxSlots; ++i) ASSERT_NE(pool.insert(std::make_unique<int>(int(i))), 0u);
    EXPECT_TRUE(pool.full());
    EXPECT_EQ(pool.insert(std::make_unique<int>(0)), 0u);
    EXPECT_EQ(pool.live_count(), Pool::kMaxSlots);
}

}  // namespace
}  // namespace lc::detail
