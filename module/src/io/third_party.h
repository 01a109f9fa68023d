// Third-party headers compiled into the module (stb) are held to their own
// warning level, not to ours: wrap their includes in these.
#pragma once

#define LC_THIRD_PARTY_BEGIN                                                               \
    _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wunused-function\"") \
        _Pragma("GCC diagnostic ignored \"-Wmissing-field-initializers\"")                 \
            _Pragma("GCC diagnostic ignored \"-Wshadow\"") _Pragma("GCC diagnostic ignored \"-Wsign-compare\"")
#define LC_THIRD_PARTY_END _Pragma("GCC diagnostic pop")
