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
//
// Streams (operator<<, operator>>) are in iostream.hpp; the machinery is in detail/text_parse.hpp
// and detail/text_format.hpp.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

#include "detail/text_format.hpp"
#include "detail/text_parse.hpp"
#include "parse_result.hpp"
#include "quat.hpp"

namespace hamilton {

/// The most characters to_chars writes for a quat<T>: a buffer this big always suffices.
template <class T>
inline constexpr std::size_t max_chars = 4 * (3 + detail::max_number_chars<T> + 2);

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
        const bool neg = detail::sign_bit(c);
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

}  // namespace hamilton
