// A number list read in place: the walker reads the rest of a `samples` list straight from the
// stream's chunk (json/walker.hpp, number_run) instead of handing each element to RapidJSON,
// as long as every element is a plain decimal whose value is certain. Anything else (an
// exponent, a long literal, a comment, the chunk's end) is left to RapidJSON, which reads on
// from the first byte not taken here.
#pragma once

namespace armlint::json {

inline bool is_json_space(char c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

// The first byte from `p` on that is not JSON white space; `last` + 1 when there is none up to
// `last`, the last byte that may be read.
inline const char* skip_json_space(const char* p, const char* last) {
    while (p <= last && is_json_space(*p))
        ++p;
    return p;
}

// A plain decimal's digits, as read: its value is computed only where it is needed (a list that
// keeps its samples, or a range narrower than any 15-digit literal).
//
// The value is Gson's, to the bit: with at most 15 digits s < 10^15 < 2^53, and the power of
// ten is at most 10^15, so both are exact doubles and their quotient is rounded once, which is
// Double.parseDouble's correctly rounded result (Clinger's fast path). An integer is converted
// as the long Gson reads it, so `-0` is +0.0; a decimal keeps its sign, so `-0.0` is -0.0.
struct PlainDecimal {
    static constexpr int kMaxDigits = 15;
    // Every plain decimal lies in [-kBound, kBound].
    static constexpr double kBound = 1e15;

    unsigned long long digits = 0;  // all of them, the point left out
    int fraction_digits = -1;       // -1: an integer
    bool negative = false;

    double value() const {
        static constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                  1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
        if (fraction_digits < 0) {
            const long long whole = static_cast<long long>(digits);
            return static_cast<double>(negative ? -whole : whole);
        }
        const double magnitude = static_cast<double>(digits) / kPowersOfTen[fraction_digits];
        return negative ? -magnitude : magnitude;
    }
};

// One literal at `p` of the form -?(0|[1-9][0-9]*)(\.[0-9]+)? with at most 15 digits, followed
// by white space, a comma or `]`: the byte after it, with its digits in `out`; nullptr for any
// other bytes (RapidJSON reads those and reports what is wrong).
//
// It reads at most kLookahead bytes from `p`, and takes nothing when fewer than that are left
// before `last` (the last byte that may be read): so no byte is tested against `last`, and the
// loops are a compare and an increment a digit. Without kValues only the literal's shape is
// read (`out` keeps no digits): a list that needs no value counts its elements.
inline constexpr long kLookahead = 40;  // '-', 16 digits, '.', 16 digits, the byte after: 35

template <bool kValues = true>
inline const char* plain_decimal(const char* p, const char* last, PlainDecimal& out) {
    if (p > last || last - p < kLookahead) return nullptr;
    const bool negative = *p == '-';
    p += negative;
    const char* const first_digit = p;
    unsigned long long digits = 0;
    // At most kMaxDigits + 1 digits are read: one more says there are too many.
    const char* stop = p + PlainDecimal::kMaxDigits + 1;
    for (; p != stop && static_cast<unsigned char>(*p - '0') < 10; ++p) {
        if constexpr (kValues) digits = digits * 10 + static_cast<unsigned>(*p - '0');
    }
    const auto integer_digits = p - first_digit;
    if (integer_digits == 0 || integer_digits > PlainDecimal::kMaxDigits) return nullptr;
    if (*first_digit == '0' && integer_digits > 1) return nullptr;  // a leading zero
    int fraction_digits = -1;
    if (*p == '.') {
        const char* const fraction = ++p;
        stop = p + PlainDecimal::kMaxDigits + 1;
        for (; p != stop && static_cast<unsigned char>(*p - '0') < 10; ++p) {
            if constexpr (kValues) digits = digits * 10 + static_cast<unsigned>(*p - '0');
        }
        fraction_digits = static_cast<int>(p - fraction);
        if (fraction_digits == 0 || integer_digits + fraction_digits > PlainDecimal::kMaxDigits) {
            return nullptr;
        }
    }
    if (!(is_json_space(*p) || *p == ',' || *p == ']')) return nullptr;
    if constexpr (kValues) {
        out.digits = digits;
        out.fraction_digits = fraction_digits;
        out.negative = negative;
    }
    return p;
}

}  // namespace armlint::json
