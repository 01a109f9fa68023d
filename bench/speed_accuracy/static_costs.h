// Static cost per shader variant: ops in the optimized SPIR-V of its
// fragment stage, counted without running it (independent of the machine);
// the counting rule is spirv_cost.h's.
#pragma once

#include <map>
#include <vector>

#include "harness.h"
#include "spirv_cost.h"

namespace lc_bench {

using StaticCost = SpirvCost;

// The cost of every variant the rows drew with, by key.
std::map<lc::detail::VariantKey, StaticCost> static_costs(const std::vector<Row>& rows);

}  // namespace lc_bench
