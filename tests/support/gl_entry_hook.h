// Replaces one entry of a module context's GL table while a hook lives, and
// puts the real one back after: how a test counts the module's calls of an
// entry point, or makes the driver refuse some. `Entry` names the table's
// member (&lc::detail::GlApi::ReadPixels); the replacement is a static
// function (a GL entry point carries no user pointer), which calls through
// real() and keeps its figure in counter(). One hook per entry at a time.
#pragma once

#include <type_traits>
#include <utility>

#include "core/context.h"

namespace lc_test {

template <auto Entry>
class GlEntryHook {
public:
    using Proc = std::remove_reference_t<decltype(std::declval<lc::detail::GlApi&>().*Entry)>;

    GlEntryHook(lc_context* ctx, Proc replacement, int counter = 0) : ctx_(ctx) {
        real() = ctx->gl.*Entry;
        GlEntryHook::counter() = counter;
        ctx->gl.*Entry = replacement;
    }
    ~GlEntryHook() { ctx_->gl.*Entry = real(); }
    GlEntryHook(const GlEntryHook&) = delete;
    GlEntryHook& operator=(const GlEntryHook&) = delete;

    // The entry the hook replaced.
    static Proc& real() {
        static Proc entry = nullptr;
        return entry;
    }
    // The replacement's own figure: calls counted, refusals left, ...
    static int& counter() {
        static int value = 0;
        return value;
    }

private:
    lc_context* ctx_;
};

}  // namespace lc_test
