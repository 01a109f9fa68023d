// IEEE 754 binary16 ("half", what mediump means on mobile GPUs): the bit
// conversions, and `Half`, a number that rounds to half precision after
// every operation, so the C++ mirror can be run as a mediump shader would.
//
// Half computes each operation in float, then rounds to the nearest half
// (ties to even). Float's 24-bit significand makes that equal to rounding
// the exact result for + - * and sqrt, and off by at most a half ulp in
// rare ties for /. Overflow gives infinity and subnormals are kept, as IEEE
// says; GPUs may flush subnormals to zero, which the stability tests treat
// as a separate case. Header-only: the module uses the conversions (RGBA16F
// faces, the bake's read-back), the stability tests `Half`.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace lc::detail {

// The binary16 pattern nearest to `value` (ties to even); overflow gives
// infinity, NaN stays NaN.
inline uint16_t half_bits(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, 4);
    const uint16_t sign = uint16_t((bits >> 16) & 0x8000u);
    const float magnitude = std::fabs(value);
    if (std::isnan(value)) return uint16_t(sign | 0x7E00u);
    if (magnitude >= 65520.0f) return uint16_t(sign | 0x7C00u);  // rounds past 65504: infinity
    if (magnitude < 6.103515625e-05f)                            // subnormal half: a multiple of 2^-24
        return uint16_t(sign | uint16_t(std::nearbyint(magnitude * 16777216.0f)));
    const uint32_t exponent = ((bits >> 23) & 0xFFu) - 127u + 15u;
    const uint32_t mantissa = bits & 0x7FFFFFu;
    uint32_t half = (exponent << 10) | (mantissa >> 13);
    const uint32_t rest = mantissa & 0x1FFFu;
    if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // a carry into the exponent is still right
    return uint16_t(sign | half);
}

inline float half_to_float(uint16_t h) {
    const float sign = (h & 0x8000u) ? -1.0f : 1.0f;
    const int exponent = (h >> 10) & 0x1F;
    const int mantissa = h & 0x3FF;
    if (exponent == 0) return sign * std::ldexp(float(mantissa), -24);
    if (exponent == 31) return mantissa ? std::numeric_limits<float>::quiet_NaN() : sign * INFINITY;
    return sign * std::ldexp(float(mantissa | 0x400), exponent - 25);
}

// Whether any of `count` little-endian halves at `bytes` is inf or NaN (an
// all-ones exponent).
inline bool has_non_finite_half(const uint8_t* bytes, size_t count) {
    for (size_t i = 0; i < count; ++i)
        if ((bytes[2 * i + 1] & 0x7C) == 0x7C) return true;  // the high byte holds the exponent
    return false;
}

// `value` rounded to the nearest half, as a float.
inline float round_to_half(float value) { return half_to_float(half_bits(value)); }

class Half {
public:
    Half() = default;
    explicit Half(double v) : v_(round_to_half(float(v))) {}
    explicit Half(float v) : v_(round_to_half(v)) {}
    explicit Half(int v) : v_(round_to_half(float(v))) {}
    explicit operator float() const { return v_; }
    explicit operator double() const { return v_; }

    friend Half operator+(Half a, Half b) { return Half(a.v_ + b.v_); }
    friend Half operator-(Half a, Half b) { return Half(a.v_ - b.v_); }
    friend Half operator*(Half a, Half b) { return Half(a.v_ * b.v_); }
    friend Half operator/(Half a, Half b) { return Half(a.v_ / b.v_); }
    friend Half operator-(Half a) { return from_exact(-a.v_); }
    Half& operator+=(Half b) { return *this = *this + b; }
    Half& operator-=(Half b) { return *this = *this - b; }
    Half& operator*=(Half b) { return *this = *this * b; }
    Half& operator/=(Half b) { return *this = *this / b; }
    friend bool operator<(Half a, Half b) { return a.v_ < b.v_; }
    friend bool operator>(Half a, Half b) { return a.v_ > b.v_; }
    friend bool operator<=(Half a, Half b) { return a.v_ <= b.v_; }
    friend bool operator>=(Half a, Half b) { return a.v_ >= b.v_; }
    friend bool operator==(Half a, Half b) { return a.v_ == b.v_; }
    friend bool operator!=(Half a, Half b) { return a.v_ != b.v_; }

    friend Half sqrt(Half a) { return Half(std::sqrt(a.v_)); }
    friend Half abs(Half a) { return from_exact(std::fabs(a.v_)); }
    friend bool isfinite(Half a) { return std::isfinite(a.v_); }

private:
    static Half from_exact(float v) {  // v is already a half value
        Half h;
        h.v_ = v;
        return h;
    }
    float v_ = 0.0f;
};

}  // namespace lc::detail

// What GLM checks before it calls min, max and clamp on a scalar type.
template <>
class std::numeric_limits<lc::detail::Half> {
public:
    static constexpr bool is_specialized = true;
    static constexpr bool is_iec559 = true;
    static constexpr bool is_integer = false;
    static constexpr bool is_signed = true;
    static constexpr bool has_infinity = true;
    static constexpr int digits = 11;
    static lc::detail::Half epsilon() { return lc::detail::Half(0.0009765625); }
    static lc::detail::Half max() { return lc::detail::Half(65504.0); }
    static lc::detail::Half lowest() { return lc::detail::Half(-65504.0); }
    static lc::detail::Half min() { return lc::detail::Half(6.103515625e-05); }
};
