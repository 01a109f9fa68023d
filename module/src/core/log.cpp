#include "core/log.h"

#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace lc::detail {

namespace {

void emit(const Logger& logger, lc_log_level level, const char* format, va_list args) {
    if (!logger.fn) return;
    char line[1024];
    std::vsnprintf(line, sizeof line, format, args);
    logger.fn(level, line, logger.user);
}

}  // namespace

#define LC_LOGGER_METHOD(method, level)                  \
    void Logger::method(const char* format, ...) const { \
        va_list args;                                    \
        va_start(args, format);                          \
        emit(*this, level, format, args);                \
        va_end(args);                                    \
    }
LC_LOGGER_METHOD(error, LC_LOG_ERROR)
LC_LOGGER_METHOD(warning, LC_LOG_WARNING)
LC_LOGGER_METHOD(info, LC_LOG_INFO)
#undef LC_LOGGER_METHOD

Reason Reason::format(const char* format, ...) {
    Reason reason;
    va_list args;
    va_start(args, format);
    std::vsnprintf(reason.text_, sizeof reason.text_, format, args);
    va_end(args);
    return reason;
}

void Reason::set(const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::vsnprintf(text_, sizeof text_, format, args);
    va_end(args);
}

void Reason::append(const char* format, ...) {
    const size_t used = std::strlen(text_);
    va_list args;
    va_start(args, format);
    std::vsnprintf(text_ + used, sizeof text_ - used, format, args);
    va_end(args);
}

}  // namespace lc::detail
