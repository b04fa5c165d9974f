// SPDX-License-Identifier: MIT
// Stream input and output of quaternions, in the text notation of io.hpp. Not included by
// hamilton.hpp, because iostreams cost more to compile than the rest of the library: include
// <hamilton/iostream.hpp>.
#pragma once

#include <cstddef>
#include <istream>
#include <ostream>
#include <string_view>

#include "detail/text_parse.hpp"
#include "io.hpp"
#include "parse_result.hpp"
#include "quat.hpp"

namespace hamilton {

/// Writes to_string(q); honours the stream's width and fill, ignores precision and floatfield.
template <class T>
std::ostream& operator<<(std::ostream& os, const quat<T>& q) {
    char buf[max_chars<T>];
    const std::to_chars_result r = to_chars(buf, buf + max_chars<T>, q);
    return os << std::string_view(buf, static_cast<std::size_t>(r.ptr - buf));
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
