// SPDX-License-Identifier: MIT
// What text parsing reports (io.hpp's from_chars and from_string, iostream.hpp's operator>>):
// an error code and where the problem is, like std::from_chars.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "quat.hpp"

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

}  // namespace hamilton
