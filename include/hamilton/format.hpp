// SPDX-License-Identifier: MIT
// Opt-in std::format support: std::formatter for quat, vec3, mat3 and mat4 (hamilton.hpp does not
// include this header). Active only where the standard library has <format> (C++20 and
// __cpp_lib_format: libc++ 17+, libstdc++ 13+, MSVC 2019 16.10+); elsewhere (g++ 12's libstdc++,
// C++17) this header declares nothing and HAMILTON_HAS_FORMAT is 0.
//
// Notation
//  - quat: the document's notation of to_chars/to_string (io.hpp): "1 + 2.5i - 5.71j", "0", "-0",
//    "nan i". With an empty spec, std::format("{}", q) == to_string(q), character for character.
//  - vec3: "(x, y, z)".
//  - mat3, mat4: the rows, top to bottom, as on paper: "[[m00, m01, m02], [m10, ...], [...]]",
//    where mij is m(i, j) (storage stays column-major).
//  - A real is written as to_chars writes a real part: shortest digits that round-trip, "-0", "inf",
//    "nan", "-nan".
// Spec: [.precision][e|f|g], the subset of the standard floating-point spec that applies per
// component; anything else (width, fill, sign, '#', 'L', 'a') is a format_error.
//  - No precision and no type: the shortest round-trip digits above.
//  - {:.3}: three SIGNIFICANT digits, as std::format("{:.3}", 3.14159) gives "3.14" (general
//    notation, trailing zeros removed), so "{:.3}" means the same for a quat as for a double.
//  - {:.3f}, {:.3e}: three digits after the point, fixed or scientific; {:g} and {:.3g} general.
//    A type without a precision uses 6, as printf and std::format do.
//  - The coefficient 1 on a unit is left out when the value is exactly 1 ("i", not "1i"), and +0
//    coordinates are left out of a quat, with or without a precision.
#pragma once

#if defined(__has_include)
#if __has_include(<version>)
#include <version>
#endif
#endif

#ifndef HAMILTON_HAS_FORMAT
#if defined(__cpp_lib_format) && __cpp_lib_format >= 201907L && __cplusplus >= 202002L
#define HAMILTON_HAS_FORMAT 1
#else
#define HAMILTON_HAS_FORMAT 0
#endif
#endif

#if HAMILTON_HAS_FORMAT

#include <algorithm>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <format>
#include <limits>

#include "io.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "vec3.hpp"

namespace hamilton::detail {

// The parsed spec: precision -1 and type 0 mean "shortest round-trip".
struct format_spec {
    int precision = -1;
    char type = 0;
    constexpr bool shortest() const noexcept { return precision < 0 && type == 0; }
};

[[noreturn]] inline void format_spec_error(const char* message) {
#if defined(__cpp_exceptions)
    throw std::format_error(message);
#else
    (void)message;
    std::abort();
#endif
}

// Precision is capped so one number always fits a stack buffer.
inline constexpr int max_format_precision = 100;

template <class ParseContext>
constexpr typename ParseContext::iterator parse_format_spec(ParseContext& ctx, format_spec& spec) {
    auto it = ctx.begin();
    const auto end = ctx.end();
    if (it != end && *it == '.') {
        ++it;
        if (it == end || *it < '0' || *it > '9') format_spec_error("hamilton: '.' must be followed by digits");
        int p = 0;
        for (; it != end && *it >= '0' && *it <= '9'; ++it) {
            p = p * 10 + (*it - '0');
            if (p > max_format_precision) format_spec_error("hamilton: precision above 100");
        }
        spec.precision = p;
    }
    if (it != end && (*it == 'e' || *it == 'f' || *it == 'g')) spec.type = *it++;
    if (it != end && *it != '}') format_spec_error("hamilton: the format spec is [.precision][e|f|g]");
    return it;
}

template <class It>
It put_text(It out, const char* s) {
    for (; *s; ++s) *out++ = *s;
    return out;
}

// Fixed notation of the largest long double, plus the precision and slack.
inline constexpr std::size_t format_number_chars =
    static_cast<std::size_t>(std::numeric_limits<long double>::max_exponent10) + max_format_precision + 16;

// One real, with the spec's precision and type, or the shortest round-trip digits.
template <class T, class It>
It put_number(It out, T v, const format_spec& spec) {
    if (spec.shortest()) {
        char buf[max_chars<T>];
        const std::to_chars_result r = to_chars(buf, buf + max_chars<T>, quat<T>{0, 0, 0, v});
        return std::copy(buf, r.ptr, out);
    }
    if (!detail::is_finite(v)) {
        if (detail::sign_bit(v)) *out++ = '-';
        return put_text(out, detail::is_nan(v) ? "nan" : "inf");
    }
    // printf's conversions are the standard's definition of e, f and g; the locale's decimal point
    // is put back to '.', as std::format (without L) writes it.
    const char conversion[] = {'%', '.', '*', 'L', spec.type == 0 ? 'g' : spec.type, '\0'};
    const int precision = spec.precision < 0 ? 6 : spec.precision;
    char buf[format_number_chars];
    const int len = std::snprintf(buf, sizeof buf, conversion, precision, static_cast<long double>(v));
    if (len <= 0 || static_cast<std::size_t>(len) >= sizeof buf) return put_text(out, "?");
    const std::size_t n = fix_decimal_point(buf, static_cast<std::size_t>(len), std::localeconv()->decimal_point);
    return std::copy(buf, buf + n, out);
}

template <class T, class It>
It put_quat(It out, const quat<T>& q, const format_spec& spec) {
    if (spec.shortest()) {
        char buf[max_chars<T>];
        const std::to_chars_result r = to_chars(buf, buf + max_chars<T>, q);
        return std::copy(buf, r.ptr, out);
    }
    // to_chars's notation, with each coefficient written by put_number.
    const T coord[4] = {q.w, q.x, q.y, q.z};
    static constexpr const char* unit[4] = {"", "i", "j", "k"};
    bool any = false;
    for (int n = 0; n < 4; ++n) {
        const bool neg = detail::sign_bit(coord[n]);
        if (detail::is_zero(coord[n]) && !neg) continue;
        out = put_text(out, any ? (neg ? " - " : " + ") : (neg ? "-" : ""));
        any = true;
        const T mag = std::fabs(coord[n]);
        if (n > 0 && !detail::equal(mag, T(1))) {
            out = put_number(out, mag, spec);
            if (!detail::is_finite(mag)) *out++ = ' ';
        } else if (n == 0) {
            out = put_number(out, mag, spec);
        }
        out = put_text(out, unit[n]);
    }
    if (!any) *out++ = '0';
    return out;
}

template <class T, class It>
It put_vec3(It out, const vec3<T>& v, const format_spec& spec) {
    *out++ = '(';
    out = put_number(out, v.x, spec);
    out = put_text(out, ", ");
    out = put_number(out, v.y, spec);
    out = put_text(out, ", ");
    out = put_number(out, v.z, spec);
    *out++ = ')';
    return out;
}

// The rows of an n×n matrix m (element m(row, col)), top to bottom.
template <std::size_t N, class M, class It>
It put_rows(It out, const M& m, const format_spec& spec) {
    *out++ = '[';
    for (std::size_t r = 0; r < N; ++r) {
        out = put_text(out, r == 0 ? "[" : ", [");
        for (std::size_t c = 0; c < N; ++c) {
            if (c > 0) out = put_text(out, ", ");
            out = put_number(out, m(r, c), spec);
        }
        *out++ = ']';
    }
    *out++ = ']';
    return out;
}

// What every hamilton formatter shares: the spec.
struct formatter_base {
    format_spec spec;
    constexpr std::format_parse_context::iterator parse(std::format_parse_context& ctx) {
        return parse_format_spec(ctx, spec);
    }
};

}  // namespace hamilton::detail

namespace std {

/// std::format("{}", q) == to_string(q); "{:.3}" gives 3 significant digits per coefficient,
/// "{:.3f}" / "{:.3e}" 3 digits after the point (see the top of format.hpp).
template <class T>
struct formatter<hamilton::quat<T>, char> : hamilton::detail::formatter_base {
    /// Writes q to ctx.out().
    template <class FormatContext>
    typename FormatContext::iterator format(const hamilton::quat<T>& q, FormatContext& ctx) const {
        return hamilton::detail::put_quat(ctx.out(), q, spec);
    }
};

/// "(x, y, z)", each component as a quat's coefficient is written.
template <class T>
struct formatter<hamilton::vec3<T>, char> : hamilton::detail::formatter_base {
    /// Writes v to ctx.out().
    template <class FormatContext>
    typename FormatContext::iterator format(const hamilton::vec3<T>& v, FormatContext& ctx) const {
        return hamilton::detail::put_vec3(ctx.out(), v, spec);
    }
};

/// "[[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]]": rows top to bottom, mij = m(i, j).
template <class T>
struct formatter<hamilton::mat3<T>, char> : hamilton::detail::formatter_base {
    /// Writes m to ctx.out().
    template <class FormatContext>
    typename FormatContext::iterator format(const hamilton::mat3<T>& m, FormatContext& ctx) const {
        return hamilton::detail::put_rows<3>(ctx.out(), m, spec);
    }
};

/// The four rows of m, top to bottom, as for mat3.
template <class T>
struct formatter<hamilton::mat4<T>, char> : hamilton::detail::formatter_base {
    /// Writes m to ctx.out().
    template <class FormatContext>
    typename FormatContext::iterator format(const hamilton::mat4<T>& m, FormatContext& ctx) const {
        return hamilton::detail::put_rows<4>(ctx.out(), m, spec);
    }
};

}  // namespace std

#endif  // HAMILTON_HAS_FORMAT
