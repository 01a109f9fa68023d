// The module's fallible containers: each allocation goes to the host's
// callbacks, a refusal returns false and leaves the contents as they were,
// and everything allocated is freed.
#include <gtest/gtest.h>

#include <string>

#include "core/host_memory.h"
#include "core/log.h"
#include "support/counting_allocator.h"

namespace lc::detail {
namespace {

// The module's view of a test's counting callbacks.
struct CountingHost : lc_test::CountingAllocator {
    HostAllocator allocator;
    CountingHost() { allocator.callbacks = callbacks(); }
};

TEST(HostVector, GrowsThroughTheHostAndKeepsItsContentsWhenRefused) {
    CountingHost host;
    {
        HostVector<std::string> names(host.allocator);
        for (int i = 0; i < 4; ++i) ASSERT_TRUE(names.push_back("name " + std::to_string(i)));
        EXPECT_EQ(host.allocations, 1) << "room for four at the first push";
        host.refusing = true;
        EXPECT_FALSE(names.push_back("one too many"));
        EXPECT_EQ(host.allocator.failed_bytes, 8 * sizeof(std::string)) << "the refused size, for the log line";
        EXPECT_FALSE(names.reserve(100));
        EXPECT_FALSE(names.resize(9));
        ASSERT_EQ(names.size(), 4u);
        EXPECT_EQ(names[3], "name 3") << "a refused growth moves nothing";
        host.refusing = false;
        ASSERT_TRUE(names.push_back("fifth"));
        EXPECT_EQ(names[0], "name 0");
        EXPECT_EQ(names.back(), "fifth");
        names.pop_back();
        ASSERT_TRUE(names.resize(2));
        EXPECT_EQ(names.size(), 2u);
        HostVector<std::string> moved = std::move(names);
        EXPECT_TRUE(names.empty());
        EXPECT_EQ(moved[1], "name 1");
    }
    EXPECT_EQ(host.live(), 0) << "every block freed";
}

TEST(HostVector, RefusesACountWhoseBytesOverflow) {
    CountingHost host;
    HostVector<uint64_t> v(host.allocator);
    EXPECT_FALSE(v.reserve(SIZE_MAX / 4));
    EXPECT_EQ(host.allocations, 0) << "refused before asking the host";
    EXPECT_EQ(host.allocator.failed_bytes, SIZE_MAX);
}

TEST(HostString, AppendsAndFormatsThroughTheHost) {
    CountingHost host;
    {
        HostString s(host.allocator);
        EXPECT_STREQ(s.c_str(), "") << "empty is \"\", never NULL";
        EXPECT_EQ(host.allocations, 0);
        ASSERT_TRUE(s.assign("cubemap"));
        ASSERT_TRUE(s.appendf(" %d of %s", 3, "six"));
        EXPECT_STREQ(s.c_str(), "cubemap 3 of six");
        EXPECT_EQ(s.size(), 16u);
        EXPECT_TRUE(s == "cubemap 3 of six");
        host.refusing = true;
        EXPECT_FALSE(s.append(std::string(1000, 'x').c_str()));
        EXPECT_FALSE(s.assign("a longer label that needs a block of its own"));
        EXPECT_STREQ(s.c_str(), "cubemap 3 of six") << "a refused append or assign keeps the text";
        host.refusing = false;
        ASSERT_TRUE(s.assign(nullptr));
        EXPECT_STREQ(s.c_str(), "");
    }
    EXPECT_EQ(host.live(), 0);
}

TEST(HostPtr, ConstructsInHostMemoryAndDestroysOnReset) {
    CountingHost host;
    int destroyed = 0;
    struct Probe {
        int* destroyed;
        int value;
        ~Probe() { ++*destroyed; }
    };
    HostPtr<Probe> p = host_new<Probe>(host.allocator, Probe{&destroyed, 7});
    destroyed = 0;  // the temporary
    ASSERT_TRUE(p);
    EXPECT_EQ(p->value, 7);
    EXPECT_EQ(host.live(), 1);
    HostPtr<Probe> q = std::move(p);
    EXPECT_FALSE(p);
    q.reset();
    EXPECT_EQ(destroyed, 1);
    EXPECT_EQ(host.live(), 0);
    host.refusing = true;
    EXPECT_FALSE(host_new<Probe>(host.allocator, Probe{&destroyed, 8})) << "empty when the host refuses";
}

TEST(Reason, FormatsIntoItsBufferAndCutsLongText) {
    Reason why;
    EXPECT_TRUE(why.empty());
    why.set("entry %d is corrupt", 4);
    why.append(" (%s)", "checksum");
    EXPECT_STREQ(why.c_str(), "entry 4 is corrupt (checksum)");
    why.set("%s", std::string(1000, 'y').c_str());
    EXPECT_EQ(std::string(why.c_str()), std::string(255, 'y')) << "cut to the buffer, never allocated";
}

}  // namespace
}  // namespace lc::detail
