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

// Why something failed, for a call's one log line: a fixed buffer, so that
// saying why never allocates (and so never fails when memory is what ran
// out). Long reasons are cut.
class Reason {
public:
    static Reason format(const char* format, ...) __attribute__((format(printf, 1, 2)));
    void set(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void append(const char* format, ...) __attribute__((format(printf, 2, 3)));
    void clear() { text_[0] = '\0'; }
    const char* c_str() const { return text_; }
    bool empty() const { return text_[0] == '\0'; }

private:
    char text_[256] = {};
};

}  // namespace lc::detail
