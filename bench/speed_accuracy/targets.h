// The targets the report checks the rows against, as data: which row is the
// candidate, which its baseline, and the cost ratio and error it must meet.
// report.cpp reads this table and says met, missed or not measured yet for
// each; a new target is a new entry.
#pragma once

#include <string>
#include <vector>

namespace lc_bench {

// A row of summary.csv, found by its effect, technique and the start of its
// setting ("" = the first row of that technique in the effect).
struct RowPick {
    std::string technique, setting_prefix;
};

// The candidate's error may be at most the baseline's: max_error's value for that.
constexpr double kNoWorseThanBaseline = -1.0;

enum class GoalKind {
    kRatio,     // candidate ms / baseline ms, timed in the same rounds; optionally at an error
    kPerVertex  // per-vertex correction: mean error on the demo's meshes (every per-vertex row listed)
};

struct Goal {
    GoalKind kind;
    std::string effect;  // the rows' effect
    RowPick candidate;
    RowPick baseline;   // what the ratio (and a relative error target) compares with
    double max_ratio;   // candidate ms / baseline ms in the same round; 0 = no cost target
    double max_error;   // candidate mean error in 0-255; 0 = none; kNoWorseThanBaseline
    std::string claim;  // the target as stated, the report's bold lead
};

// In the order the report lists them.
const std::vector<Goal>& goals();

}  // namespace lc_bench
