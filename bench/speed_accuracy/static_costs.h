// Static cost per shader variant: ops in the optimized SPIR-V of its
// fragment stage, counted without running it (independent of the machine).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness.h"

namespace lc_bench {

struct StaticCost {
    bool ok = false;
    int alu = 0, fetches = 0, total = 0;
    std::string why;  // when not ok
};

// The cost of every variant the rows drew with, by key.
std::map<lc::detail::VariantKey, StaticCost> static_costs(const std::vector<Row>& rows);

}  // namespace lc_bench
