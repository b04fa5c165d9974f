// SPDX-License-Identifier: MIT
// Internal to io.hpp: writing numbers (shortest round-trip digits) for to_chars.
#pragma once

#include <charconv>
#include <clocale>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <limits>
#include <system_error>

#include "text_parse.hpp"

namespace hamilton {

namespace detail {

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
            equal(buf[0] == '-' ? -back : back, v))
            break;
    }
    if (static_cast<std::size_t>(last - first) < n) return {last, std::errc::value_too_large};
    std::memcpy(first, buf, n);
    return {first + n, std::errc()};
}

// Writes a finite value with the shortest digits that round-trip.
template <class T>
std::to_chars_result write_real(char* first, char* last, T v) noexcept {
#if HAMILTON_DETAIL_IO_CHARCONV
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


}  // namespace detail

}  // namespace hamilton
