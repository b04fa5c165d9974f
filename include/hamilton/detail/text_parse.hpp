// SPDX-License-Identifier: MIT
// Internal to io.hpp: text sizes, characters, reading numbers, and the parser behind from_chars.
// The text rules are at the top of io.hpp.
#pragma once

#include <cerrno>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <system_error>
#include <type_traits>

#include "../parse_result.hpp"
#include "../quat.hpp"
#include "fp.hpp"

// 1 when the standard library has floating-point std::to_chars/std::from_chars (libstdc++ 11+,
// MSVC 2019+); may be predefined to 0 to force the printf/strtod paths.
// MinGW: long double is the 80-bit x87 format, which msvcrt's printf/strtold treat as double.
// MinGW-w64's libstdc++ selects MinGW's own stdio (__USE_MINGW_ANSI_STDIO=1), which handles it; a
// project that turns that off would get wrong long double text, so it is refused.
#if defined(__MINGW32__) && defined(__USE_MINGW_ANSI_STDIO)
#if !__USE_MINGW_ANSI_STDIO
#error "hamilton/io.hpp: __USE_MINGW_ANSI_STDIO=0 selects msvcrt's printf, which cannot read or write MinGW's 80-bit long double"
#endif
#endif

#ifndef HAMILTON_DETAIL_IO_CHARCONV
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define HAMILTON_DETAIL_IO_CHARCONV 1
#else
#define HAMILTON_DETAIL_IO_CHARCONV 0
#endif
#endif

namespace hamilton {

namespace detail {

// ---------------------------------------------------------------------------------------------
// Sizes.

constexpr int decimal_digits(int n) noexcept {
    int d = 1;
    while (n >= 10) n /= 10, ++d;
    return d;
}
// The longest coefficient: sign, max_digits10 digits, point, "e-", exponent digits (subnormals
// included), with slack for printf's fixed notation "0.000ddd".
template <class T>
inline constexpr std::size_t max_number_chars = static_cast<std::size_t>(
    std::numeric_limits<T>::max_digits10 + 10 +
    decimal_digits(-(std::numeric_limits<T>::min_exponent10 - std::numeric_limits<T>::digits10)));

// The strtod path's limit on significant digits; its stack buffer holds this many plus exponent.
inline constexpr std::size_t max_significant_digits = 800;

// The longest text operator>> will collect from a stream (a stack buffer).
inline constexpr std::size_t max_stream_chars = 1024;

}  // namespace detail

namespace detail {

// ---------------------------------------------------------------------------------------------
// Characters (ASCII, no locale).

constexpr bool is_space(char c) noexcept {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr bool is_alpha(char c) noexcept { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
// A character that may not touch the end of a number or unit ("2q", "3ii", "1.2.3").
constexpr bool is_word(char c) noexcept { return is_digit(c) || is_alpha(c) || c == '_' || c == '.'; }
constexpr int unit_index(char c) noexcept { return c == 'i' ? 1 : c == 'j' ? 2 : c == 'k' ? 3 : 0; }

constexpr const char* skip_space(const char* p, const char* last) noexcept {
    while (p != last && is_space(*p)) ++p;
    return p;
}
constexpr bool starts_with(const char* p, const char* last, const char* word) noexcept {
    for (; *word; ++word, ++p)
        if (p == last || *p != *word) return false;
    return true;
}
// The end of an unsigned number (decimal, "inf" or "nan") starting at p, or p if there is none.
constexpr const char* scan_number(const char* p, const char* last) noexcept {
    if (starts_with(p, last, "inf") || starts_with(p, last, "nan")) return p + 3;
    const char* q = p;
    bool digits = false;
    while (q != last && is_digit(*q)) ++q, digits = true;
    if (q != last && *q == '.') {
        ++q;
        while (q != last && is_digit(*q)) ++q, digits = true;
    }
    if (!digits) return p;
    if (q != last && (*q == 'e' || *q == 'E')) {
        const char* e = q + 1;
        if (e != last && (*e == '+' || *e == '-')) ++e;
        if (e != last && is_digit(*e)) {
            while (e != last && is_digit(*e)) ++e;
            q = e;
        }
    }
    return q;
}
// Could a term start at c? (Tells "i j", missing an operator, from "i )", trailing characters.)
constexpr bool starts_term(char c) noexcept {
    return is_digit(c) || c == '.' || unit_index(c) != 0 || c == 'n' || c == '(';
}

// ---------------------------------------------------------------------------------------------
// Numbers in.

template <class T>
T strto(const char* s, char** end) noexcept {
    if constexpr (std::is_same_v<T, float>) return std::strtof(s, end);
    else if constexpr (std::is_same_v<T, double>) return std::strtod(s, end);
    else return std::strtold(s, end);
}

// Reads the decimal number [first, last) (syntax already checked by scan_number, not inf/nan)
// through strtof/strtod/strtold. The digits are copied to a stack buffer as an integer with an
// exponent, "DDDDe-123": no decimal point, so the locale cannot change the result.
template <class T>
parse_errc read_real_strto(const char* first, const char* last, T& out) noexcept {
    char buf[max_significant_digits + 32];
    std::size_t n = 0;                 // significant digits kept in buf
    std::size_t pending_zeros = 0;     // zeros after the last nonzero digit, not yet kept
    long long frac = 0;                // digits after the point, excluding dropped trailing zeros
    bool after_point = false;
    const char* p = first;
    for (; p != last && (is_digit(*p) || *p == '.'); ++p) {
        if (*p == '.') { after_point = true; continue; }
        if (after_point) ++frac;
        if (*p == '0') {  // leading zeros are dropped; inner and trailing ones wait
            if (n != 0) ++pending_zeros;
            continue;
        }
        if (n + pending_zeros + 1 > max_significant_digits) return parse_errc::too_many_digits;
        for (; pending_zeros; --pending_zeros) buf[n++] = '0';
        buf[n++] = *p;
    }
    const long long shift = static_cast<long long>(pending_zeros);  // trailing zeros dropped
    if (n == 0) { out = T(0); return parse_errc::ok; }
    long long e = 0;
    if (p != last) {
        // The exponent saturates at 10^17: past every digit count a text can have (frac and shift
        // count characters), so e - frac + shift stays exact, and a saturated e is out of range
        // whatever the digits before it (10^6 was not: "0.<10^6 zeros>1e10000000" read as 1).
        ++p;
        bool neg = false;
        if (*p == '+' || *p == '-') neg = *p++ == '-';
        for (; p != last; ++p)
            if (e < 100000000000000000LL) e = e * 10 + (*p - '0');
        if (neg) e = -e;
    }
    long long exp10 = e - frac + shift;
    if (exp10 > 99999) exp10 = 99999;
    if (exp10 < -99999) exp10 = -99999;
    std::snprintf(buf + n, sizeof buf - n, "e%lld", exp10);
    const int saved = errno;
    char* end = nullptr;
    const T v = strto<T>(buf, &end);
    errno = saved;
    if (end == buf) return parse_errc::unexpected_character;  // cannot happen: digits only
    // Subnormal results may set ERANGE; only overflow (inf) and underflow to zero are errors.
    if (detail::is_inf(v) || detail::is_zero(v)) return parse_errc::out_of_range;
    out = v;
    return parse_errc::ok;
}

// Reads the unsigned number [first, last) found by scan_number.
template <class T>
parse_errc read_real(const char* first, const char* last, T& out) noexcept {
    if (starts_with(first, last, "inf")) { out = inf_value<T>(); return parse_errc::ok; }
    if (starts_with(first, last, "nan")) { out = std::fabs(quiet_nan<T>()); return parse_errc::ok; }
#if HAMILTON_DETAIL_IO_CHARCONV
    // libstdc++ 12's long double from_chars rejects subnormals; use it only where long double is double.
    using via = std::conditional_t<std::is_same_v<T, long double> &&
                                       std::numeric_limits<long double>::digits ==
                                           std::numeric_limits<double>::digits,
                                   double, T>;
    if constexpr (!std::is_same_v<via, long double>) {
        via v{};
        const std::from_chars_result r = std::from_chars(first, last, v, std::chars_format::general);
        if (r.ec == std::errc::result_out_of_range) return parse_errc::out_of_range;
        if (r.ec != std::errc() || r.ptr != last) return parse_errc::unexpected_character;  // cannot happen
        out = static_cast<T>(v);
        return parse_errc::ok;
    } else {
        return read_real_strto(first, last, out);
    }
#else
    return read_real_strto(first, last, out);
#endif
}


// ---------------------------------------------------------------------------------------------
// The parser.

template <class T>
struct parse_outcome {
    quat<T> value;
    const char* ptr;
    parse_errc ec;
};

// After a number or unit ending at p: a glued word character is an error.
constexpr bool glued(const char* p, const char* last) noexcept { return p != last && is_word(*p); }

template <class T>
parse_outcome<T> parse_tuple(const char* p, const char* last) noexcept {
    T v[4] = {};
    ++p;  // '('
    for (int n = 0; n < 4; ++n) {
        p = skip_space(p, last);
        if (p == last) return {{}, p, parse_errc::missing_parenthesis};
        bool neg = false;
        if (*p == '+' || *p == '-') {
            neg = *p == '-';
            p = skip_space(p + 1, last);
            if (p == last) return {{}, p, parse_errc::missing_parenthesis};
        }
        const char* end = scan_number(p, last);
        if (end == p) {
            const bool delim = *p == ',' || *p == ')' || *p == '+' || *p == '-';
            return {{}, p, delim ? parse_errc::missing_number : parse_errc::unexpected_character};
        }
        T c{};
        const parse_errc e = read_real(p, end, c);
        if (e != parse_errc::ok) return {{}, p, e};
        if (glued(end, last)) return {{}, end, parse_errc::unexpected_character};
        v[n] = neg ? -c : c;
        p = skip_space(end, last);
        if (p == last) return {{}, p, parse_errc::missing_parenthesis};
        const char want = n < 3 ? ',' : ')', other = n < 3 ? ')' : ',';
        if (*p == other) return {{}, p, parse_errc::tuple_size};
        if (*p != want) return {{}, p, parse_errc::unexpected_character};
        ++p;
    }
    return {{v[1], v[2], v[3], v[0]}, p, parse_errc::ok};
}

template <class T>
parse_outcome<T> parse_sum(const char* p, const char* last) noexcept {
    T c[4] = {};
    bool seen[4] = {};
    for (;;) {
        bool neg = false;
        if (*p == '+' || *p == '-') {
            neg = *p == '-';
            p = skip_space(p + 1, last);
        }
        const char* term = p;
        if (p == last) return {{}, p, parse_errc::missing_number};
        T v(1);
        int unit = 0;
        const char* end = scan_number(p, last);
        if (end != p) {
            const parse_errc e = read_real(p, end, v);
            if (e != parse_errc::ok) return {{}, p, e};
            const char* u = skip_space(end, last);
            if (u != last && unit_index(*u) != 0 && (u == end || !glued(u + 1, last))) {
                unit = unit_index(*u);
                end = u + 1;
            }
        } else if (unit_index(*p) != 0) {
            unit = unit_index(*p);
            end = p + 1;
        } else {
            const bool delim = *p == '+' || *p == '-' || *p == ',' || *p == ')';
            return {{}, p, delim ? parse_errc::missing_number : parse_errc::unexpected_character};
        }
        if (glued(end, last)) return {{}, end, parse_errc::unexpected_character};
        if (seen[unit]) return {{}, term, parse_errc::repeated_unit};
        seen[unit] = true;
        c[unit] = neg ? -v : v;
        p = end;
        const char* next = skip_space(p, last);
        if (next == last || (*next != '+' && *next != '-')) break;
        p = next;
    }
    return {{c[1], c[2], c[3], c[0]}, p, parse_errc::ok};
}

// Parses all of [first, last) (surrounding whitespace allowed) as one quaternion.
template <class T>
parse_outcome<T> parse(const char* first, const char* last) noexcept {
    const char* p = skip_space(first, last);
    if (p == last) return {{}, p, parse_errc::empty};
    parse_outcome<T> r = *p == '(' ? parse_tuple<T>(p, last) : parse_sum<T>(p, last);
    if (r.ec != parse_errc::ok) return r;
    p = skip_space(r.ptr, last);
    if (p != last) {
        const bool term = starts_term(*p) && r.ptr != p;  // glued terms were caught as unexpected
        return {{}, p, term ? parse_errc::missing_operator : parse_errc::trailing_characters};
    }
    r.ptr = last;
    return r;
}

// Same bits for text purposes: equal with the same sign, or both NaN with the same sign.
template <class T>
bool same_text_value(T a, T b) noexcept {
    if (sign_bit(a) != sign_bit(b)) return false;
    return detail::equal(a, b) || (detail::is_nan(a) && detail::is_nan(b));
}

}  // namespace detail

}  // namespace hamilton
