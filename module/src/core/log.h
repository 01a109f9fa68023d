// One-line log messages through the host's logger callback.
#pragma once

#include "localcube/localcube.h"

namespace lc::detail {

struct Logger {
    lc_log_fn fn = nullptr;
    void* user = nullptr;

    // printf-style; formats into a fixed buffer (long lines are cut, never allocated).
    void error(const char* format, ...) const __attribute__((format(printf, 2, 3)));
    void warning(const char* format, ...) const __attribute__((format(printf, 2, 3)));
    void info(const char* format, ...) const __attribute__((format(printf, 2, 3)));
};

}  // namespace lc::detail
