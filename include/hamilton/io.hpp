// SPDX-License-Identifier: MIT
// Text in the source document's notation (section 7): 1 + 2.5i - 5.71j.
//
// Writing (to_chars, to_string, operator<<)
//  - Terms in the order real, i, j, k. A coordinate that is +0 is left out; if all four are +0 the
//    text is "0". A coefficient of exactly 1 on a unit is left out ("i", "-k").
//  - Each coefficient has the shortest digits that read back to the same value (std::to_chars where
//    the standard library has it, else printf "%.*Lg" with the fewest digits that round-trip).
//  - -0 is written "-0" ("-0", "1 - 0i"), so its sign survives. Infinity is "inf", NaN is "nan",
//    with a space before a unit: "inf i", "-nan k". A NaN keeps its sign, not its payload.
//  - ASCII only, no locale: the decimal point is always '.'.
//
// Reading (from_chars, from_string, operator>>)
//  - Any spacing (ASCII whitespace) between tokens, terms in any order, an optional leading sign,
//    plain reals, bare units ("i", "-k"), a space between coefficient and unit ("2 i"), exponents
//    ("2.5e-3j"), "inf" and "nan" (lowercase; "infi" and "inf i" both mean inf·i).
//  - The tuple form (w, x, y, z) is the document's (a, b, c, d): REAL PART FIRST, although storage
//    and the constructor are x, y, z, w. Each of its four numbers may have a sign; no units inside.
//  - A coordinate given twice ("2i + 3i", "1 + 2") is rejected with repeated_unit: the notation
//    writes each coordinate once, so a repeat is far more likely a typo than a sum.
//  - A number must fit the type: too large, or nonzero but rounding to zero, is out_of_range;
//    subnormal values are read exactly. Hexadecimal floats and "infinity" are not accepted.
//  - Errors come as a parse_errc and the offset of the problem, like std::from_chars; no exception,
//    no heap, and the destination is never written unless the whole text is valid.
//  - Numbers go through std::from_chars for float and double where the standard library has it.
//    Otherwise (and always for an 80/128-bit long double, because libstdc++ 12's from_chars rejects
//    subnormal long doubles) through strtof/strtod/strtold on a stack copy rewritten as
//    "<integer digits>e<exponent>", which has no decimal point, so the C locale never matters.
//    That path accepts at most detail::max_significant_digits significant digits (leading and
//    trailing zeros do not count) and reports too_many_digits beyond, rather than misround.
#pragma once

#include <cerrno>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "detail/config.hpp"
#include "quat.hpp"

// MinGW: long double is the 80-bit x87 format, which msvcrt's printf/strtold treat as double.
// MinGW-w64's libstdc++ selects MinGW's own stdio (__USE_MINGW_ANSI_STDIO=1), which handles it; a
// project that turns that off would get wrong long double text, so it is refused.
#if defined(__MINGW32__) && defined(__USE_MINGW_ANSI_STDIO)
#if !__USE_MINGW_ANSI_STDIO
#error "hamilton/io.hpp: __USE_MINGW_ANSI_STDIO=0 selects msvcrt's printf, which cannot read or write MinGW's 80-bit long double"
#endif
#endif

// 1 when the standard library has floating-point std::to_chars/std::from_chars (libstdc++ 11+,
// MSVC 2019+); may be predefined to 0 to force the printf/strtod paths.
#ifndef HAMILTON_IO_CHARCONV
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define HAMILTON_IO_CHARCONV 1
#else
#define HAMILTON_IO_CHARCONV 0
#endif
#endif

namespace hamilton {

/// Why a text is not a quaternion.
enum class parse_errc : unsigned char {
    ok = 0,
    empty,                 ///< nothing but whitespace
    unexpected_character,  ///< a character that cannot stand here ("2q", "3ii", "@")
    missing_number,        ///< a sign, comma or end where a term or number must come ("1 + + i")
    missing_operator,      ///< two terms with no + or - between them ("i j")
    repeated_unit,         ///< a coordinate given twice ("2i + 3i", "1 + 2")
    out_of_range,          ///< a number the type cannot hold ("1e999", "1e-999")
    too_many_digits,       ///< more significant digits than the strtod path accepts
    tuple_size,            ///< a tuple with other than four numbers ("(1, 2, 3)")
    missing_parenthesis,   ///< a tuple that is not closed ("(1, 2, 3, 4")
    trailing_characters,   ///< text after a complete quaternion ("1 + i)")
};

/// A short English description of an error code (a static string).
constexpr std::string_view describe(parse_errc e) noexcept {
    switch (e) {
        case parse_errc::ok: return "ok";
        case parse_errc::empty: return "empty input";
        case parse_errc::unexpected_character: return "unexpected character";
        case parse_errc::missing_number: return "missing number or term";
        case parse_errc::missing_operator: return "missing + or - between terms";
        case parse_errc::repeated_unit: return "coordinate given twice";
        case parse_errc::out_of_range: return "number out of range";
        case parse_errc::too_many_digits: return "too many significant digits";
        case parse_errc::tuple_size: return "a tuple needs exactly four numbers";
        case parse_errc::missing_parenthesis: return "missing closing parenthesis";
        case parse_errc::trailing_characters: return "trailing characters";
    }
    return "unknown error";
}

/// The result of from_chars: on success ec == ok and ptr == last; on failure ptr points at the
/// problem (last if the text ended too early).
struct from_chars_result {
    const char* ptr;
    parse_errc ec;
    constexpr explicit operator bool() const noexcept { return ec == parse_errc::ok; }
};

/// The result of from_string: value is engaged iff ec == ok; offset is the problem's position in
/// the text on failure, its size on success.
template <class T>
struct parse_result {
    std::optional<quat<T>> value;
    parse_errc ec;
    std::size_t offset;
    constexpr explicit operator bool() const noexcept { return ec == parse_errc::ok; }
};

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

/// The most characters to_chars writes for a quat<T>: a buffer this big always suffices.
template <class T>
inline constexpr std::size_t max_chars = 4 * (3 + detail::max_number_chars<T> + 2);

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
    if (starts_with(first, last, "inf")) { out = std::numeric_limits<T>::infinity(); return parse_errc::ok; }
    if (starts_with(first, last, "nan")) { out = std::fabs(quiet_nan<T>()); return parse_errc::ok; }
#if HAMILTON_IO_CHARCONV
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
// Numbers out.

// printf writes the locale's decimal point; put '.' back. Returns the new length.
inline std::size_t fix_decimal_point(char* s, std::size_t n, const char* point) noexcept {
    const std::size_t m = std::strlen(point);
    if (m == 0 || (m == 1 && point[0] == '.')) return n;
    for (std::size_t i = 0; i + m <= n; ++i) {
        if (std::memcmp(s + i, point, m) == 0) {
            s[i] = '.';
            std::memmove(s + i + 1, s + i + m, n - i - m);
            return n - (m - 1);
        }
    }
    return n;
}

// The fallback writer for a finite value: printf "%.*Lg" with the fewest digits (up to
// max_digits10) that read back to v. For a normal v, starting at digits10 loses nothing: if a
// decimal D of k <= digits10 digits reads back to v, then v printed to digits10 digits is D
// (digits10's guarantee) and %g drops the padding zeros. Subnormals have fewer bits, so no
// such guarantee: they start at one digit.
template <class T>
std::to_chars_result write_real_printf(char* first, char* last, T v) noexcept {
    using lim = std::numeric_limits<T>;
    char buf[max_number_chars<T> + 16];
    std::size_t n = 0;
    for (int prec = std::fabs(v) < (lim::min)() ? 1 : lim::digits10; prec <= lim::max_digits10; ++prec) {
        const int len = std::snprintf(buf, sizeof buf, "%.*Lg", prec, static_cast<long double>(v));
        if (len <= 0 || static_cast<std::size_t>(len) >= sizeof buf) continue;
        n = fix_decimal_point(buf, static_cast<std::size_t>(len), std::localeconv()->decimal_point);
        const char* b = buf + (buf[0] == '-' ? 1 : 0);
        T back{};
        if (scan_number(b, buf + n) == buf + n && read_real_strto(b, buf + n, back) == parse_errc::ok &&
            (buf[0] == '-' ? -back : back) == v)
            break;
    }
    if (static_cast<std::size_t>(last - first) < n) return {last, std::errc::value_too_large};
    std::memcpy(first, buf, n);
    return {first + n, std::errc()};
}

// Writes a finite value with the shortest digits that round-trip.
template <class T>
std::to_chars_result write_real(char* first, char* last, T v) noexcept {
#if HAMILTON_IO_CHARCONV
    return std::to_chars(first, last, v);
#else
    return write_real_printf(first, last, v);
#endif
}

struct writer {
    char* p;
    char* last;
    bool ok = true;
    void put(char c) noexcept {
        if (p == last) ok = false;
        else *p++ = c;
    }
    void put(const char* s) noexcept {
        for (; *s; ++s) put(*s);
    }
};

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
    if (std::signbit(a) != std::signbit(b)) return false;
    return detail::equal(a, b) || (detail::is_nan(a) && detail::is_nan(b));
}

}  // namespace detail

/// Writes q in the document's notation ("1 + 2.5i - 5.71j", "0", "-0", "nan i") to
/// [first, last), never more than max_chars<T> characters. Like std::to_chars: returns {end, errc()},
/// or {last, errc::value_too_large} if the buffer is too small (its contents are then unspecified).
template <class T>
std::to_chars_result to_chars(char* first, char* last, const quat<T>& q) noexcept {
    detail::writer out{first, last};
    const T coord[4] = {q.w, q.x, q.y, q.z};
    static constexpr char unit[4] = {0, 'i', 'j', 'k'};
    bool any = false;
    for (int n = 0; n < 4 && out.ok; ++n) {
        const T c = coord[n];
        const bool neg = std::signbit(c);
        if (detail::is_zero(c) && !neg) continue;  // +0 is left out
        if (any) out.put(neg ? " - " : " + ");
        else if (neg) out.put('-');
        any = true;
        const T mag = std::fabs(c);
        if (n > 0 && detail::equal(mag, T(1))) {
            out.put(unit[n]);
            continue;
        }
        if (detail::is_nan(mag) || detail::is_inf(mag)) {
            out.put(detail::is_nan(mag) ? "nan" : "inf");
            if (n > 0) out.put(' ');
        } else {
            const std::to_chars_result r = detail::write_real(out.p, out.last, mag);
            if (r.ec != std::errc()) return {last, std::errc::value_too_large};
            out.p = r.ptr;
        }
        if (n > 0) out.put(unit[n]);
    }
    if (!any) out.put('0');
    if (!out.ok) return {last, std::errc::value_too_large};
    return {out.p, std::errc()};
}

/// q in the document's notation (see to_chars). Allocates the string (may throw std::bad_alloc).
template <class T>
std::string to_string(const quat<T>& q) {
    char buf[max_chars<T>];
    const std::to_chars_result r = to_chars(buf, buf + max_chars<T>, q);
    return std::string(buf, r.ptr);
}

/// Writes to_string(q); honours the stream's width and fill, ignores precision and floatfield.
template <class T>
std::ostream& operator<<(std::ostream& os, const quat<T>& q) {
    char buf[max_chars<T>];
    const std::to_chars_result r = to_chars(buf, buf + max_chars<T>, q);
    return os << std::string_view(buf, static_cast<std::size_t>(r.ptr - buf));
}

/// Reads all of [first, last) (surrounding whitespace allowed) as one quaternion into out.
/// On success {last, ok}; on failure {position of the problem, reason}, and out is unchanged.
template <class T>
from_chars_result from_chars(const char* first, const char* last, quat<T>& out) noexcept {
    const detail::parse_outcome<T> r = detail::parse<T>(first, last);
    if (r.ec == parse_errc::ok) out = r.value;
    return {r.ptr, r.ec};
}

/// Reads all of s as one quat<T> (T = double unless given: from_string<float>("i")).
/// {value, ok, s.size()} on success, {nullopt, reason, offset of the problem} on failure.
template <class T = double>
parse_result<T> from_string(std::string_view s) noexcept {
    const char* first = s.data();
    const detail::parse_outcome<T> r = detail::parse<T>(first, first + s.size());
    const std::size_t offset = static_cast<std::size_t>(r.ptr - first);
    if (r.ec != parse_errc::ok) return {std::nullopt, r.ec, offset};
    return {r.value, r.ec, offset};
}

/// Reads one quaternion from a stream: skips leading whitespace (if skipws), then takes the longest
/// text that can continue the notation (a tuple up to ')', or terms joined by + and -) and parses
/// it as from_chars does. Whitespace after a term is consumed while looking for a sign, and a sign
/// after it continues the quaternion, even on the next line: "1 + i\n-k" is one value.
/// On any error, or text longer than detail::max_stream_chars (1024), sets failbit and leaves q
/// unchanged; eofbit is set if the text ran to the end of the stream.
template <class T>
std::istream& operator>>(std::istream& is, quat<T>& q) {
    const std::istream::sentry ok(is);
    if (!ok) return is;
    using traits = std::istream::traits_type;
    std::streambuf& sb = *is.rdbuf();
    char buf[detail::max_stream_chars];
    std::size_t n = 0;
    bool overflow = false, eof = false;
    auto peek = [&]() -> int {
        const int c = sb.sgetc();
        if (traits::eq_int_type(c, traits::eof())) { eof = true; return -1; }
        return static_cast<unsigned char>(traits::to_char_type(c));
    };
    auto take = [&](int c) {
        if (n == sizeof buf) overflow = true;
        else buf[n++] = static_cast<char>(c);
        sb.sbumpc();
    };
    auto take_space = [&] {
        for (int c = peek(); c >= 0 && detail::is_space(static_cast<char>(c)) && !overflow; c = peek()) take(c);
    };
    // A word: letters, digits, '.', '_', and a sign right after an exponent's e.
    auto take_word = [&] {
        for (int c = peek(); c >= 0 && !overflow; c = peek()) {
            const char ch = static_cast<char>(c);
            const bool exponent_sign = (ch == '+' || ch == '-') && n >= 2 &&
                                       (buf[n - 1] == 'e' || buf[n - 1] == 'E') &&
                                       (detail::is_digit(buf[n - 2]) || buf[n - 2] == '.');
            if (!detail::is_word(ch) && !exponent_sign) break;
            take(c);
        }
    };
    int c = peek();
    if (c == '(') {
        for (c = peek(); c >= 0 && !overflow; c = peek()) {
            take(c);
            if (c == ')') break;
        }
    } else {
        while (c >= 0 && !overflow) {
            if (c == '+' || c == '-') {
                take(c);
                take_space();
            }
            take_word();
            const bool has_unit = n > 0 && detail::unit_index(buf[n - 1]) != 0;
            take_space();
            c = peek();
            if (!has_unit && c >= 0 && detail::unit_index(static_cast<char>(c)) != 0) {  // "2 i"
                take_word();
                take_space();
                c = peek();
            }
            if (c != '+' && c != '-') break;
        }
    }
    std::ios_base::iostate state = eof ? std::ios_base::eofbit : std::ios_base::goodbit;
    quat<T> value;
    if (overflow || from_chars(buf, buf + n, value).ec != parse_errc::ok) state |= std::ios_base::failbit;
    else q = value;
    is.setstate(state);
    return is;
}

}  // namespace hamilton
