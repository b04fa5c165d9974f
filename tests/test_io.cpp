// SPDX-License-Identifier: MIT
// Text in the document's notation (io.hpp): the printing table, bit-exact round trips, the table of
// bad inputs with their error and offset, streams, and the fallback (printf/strtod) paths.
#include "support/support.hpp"

#include <hamilton/io.hpp>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/string_cast.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using namespace hamilton;
using namespace hamilton::literals;

namespace {

template <class T>
constexpr T inf = std::numeric_limits<T>::infinity();
template <class T>
const T nan_ = std::numeric_limits<T>::quiet_NaN();

// Same value, same sign, and NaN matches NaN of the same sign: what the text keeps.
template <class T>
bool same_bits(const quat<T>& a, const quat<T>& b) {
    return detail::same_text_value(a.x, b.x) && detail::same_text_value(a.y, b.y) &&
           detail::same_text_value(a.z, b.z) && detail::same_text_value(a.w, b.w);
}

// A random value of T with every class well represented: random bit patterns (so subnormals,
// huge and tiny exponents), the extremes, ±0, ±inf, NaN of both signs, ±1, small integers and
// short decimals.
template <class T>
T random_real(test::rng& g) {
    using lim = std::numeric_limits<T>;
    const std::uint64_t r = g();
    switch (r % 16) {
        case 0: return T(0);
        case 1: return -T(0);
        case 2: return (r >> 8) & 1 ? T(1) : T(-1);
        case 3: {
            const T specials[] = {lim::infinity(), -lim::infinity(), lim::quiet_NaN(), -lim::quiet_NaN(),
                                  lim::denorm_min(), -lim::denorm_min(), lim::min(), -lim::min(),
                                  lim::max(), lim::lowest(), lim::epsilon(), T(0.1), T(1) / T(3)};
            return specials[(r >> 8) % (sizeof specials / sizeof specials[0])];
        }
        case 4: return static_cast<T>(static_cast<int>((r >> 8) % 2001) - 1000);
        case 5: return static_cast<T>(static_cast<int>((r >> 8) % 20001) - 10000) / T(100);
        case 6: {  // subnormal
            const T m = test::uniform<T>(g, T(0), T(1));
            return (r >> 8) & 1 ? m * lim::min() : -m * lim::min();
        }
        default: break;
    }
    if constexpr (sizeof(T) == sizeof(std::uint32_t) || sizeof(T) == sizeof(std::uint64_t)) {
        using bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
        const bits b = static_cast<bits>(g());
        T v;
        std::memcpy(&v, &b, sizeof v);
        return v;
    } else {
        // Any significand of T's width at any exponent of its range, either sign.
        const T mant = static_cast<T>(g() | (std::uint64_t(1) << 63)) * T(0x1p-64);
        const int e = static_cast<int>(g() % static_cast<std::uint64_t>(lim::max_exponent - lim::min_exponent +
                                                                       lim::digits)) +
                      lim::min_exponent - lim::digits;
        const T v = std::ldexp(mant, e);
        return (r >> 8) & 1 ? -v : v;
    }
}

template <class T>
quat<T> random_text_quat(test::rng& g) {
    return {random_real<T>(g), random_real<T>(g), random_real<T>(g), random_real<T>(g)};
}

}  // namespace

// --- Writing ---------------------------------------------------------------------------------

TEST_CASE("to_string writes the document's notation (section 7)", "[io]") {
    // fast_math_text: what a fast-math build (HAMILTON_TEST_FAST_MATH) may write instead, where the
    // IEEE claim cannot hold there by design: daz (a subnormal reads as 0 and is left out) or the
    // sign of a zero (-fno-signed-zeros). nullptr: the IEEE text in every build.
    struct row { quatd q; const char* text; const char* fast_math_text = nullptr; };
    const row table[] = {
        {{2.5, -5.71, 0, 1}, "1 + 2.5i - 5.71j"},  // the document's example (1, 2.5, -5.71, 0)
        {{}, "1"},
        {{0, 0, 0, 0}, "0"},
        {{-1, 0, 0, 0}, "-i"},
        {{0, 0, 1, 0}, "k"},
        {{0, 1, 0, 0}, "j"},
        {{1, 1, 1, 1}, "1 + i + j + k"},
        {{-1, -1, -1, -1}, "-1 - i - j - k"},
        {(1 - 1_i + 2_j) * (1_j - 1_k), "-2 - 2i - 2k"},  // section 8's worked product
        {1_i * 1_j, "k"},
        {1_j * 1_i, "-k"},
        {{0, 0, 0, -2}, "-2"},
        {{0, 0, 0.5, 0}, "0.5k"},
        {{1e20, 0, 0, 0}, "1e+20i"},
        {{0, 1e-5, 0, 0}, "1e-05j"},
        {{0, 0, 0, 123456789012.0}, "123456789012"},
        {{0, 0, 0, 0.1}, "0.1"},
        {{0, 0, 2.0 / 3.0, 0}, "0.6666666666666666k"},
        {{0, 0, 0, 4.9406564584124654e-324}, "5e-324", "0"},  // fast math: daz
        {{0, 0, 0, -0.0}, "-0", "0"},  // fast math: the sign of a zero
        {{-0.0, 0, 0, 1}, "1 - 0i", "1"},
        {{0, -0.0, 0, 0}, "-0j", "0"},
        {{inf<double>, 0, 0, 0}, "inf i"},
        {{0, 0, -inf<double>, 2}, "2 - inf k"},
        {{0, 0, 0, -inf<double>}, "-inf"},
        {{0, 0, 0, nan_<double>}, "nan"},
        // The sign of a NaN is read from its bits (g++ folds std::signbit to c < 0 under fast math).
        {{0, 0, -nan_<double>, 0}, "-nan k"},
        {{nan_<double>, nan_<double>, nan_<double>, nan_<double>}, "nan + nan i + nan j + nan k"},
    };
    for (const row& r : table) {
        CAPTURE(r.text);
        std::ostringstream os;
        os << r.q;
        if (HAMILTON_TEST_FAST_MATH && r.fast_math_text) {
            // Fast math: daz always gives the short text; a zero's sign may or may not survive.
            const bool daz_row = hamilton::test::is_subnormal(r.q.w);
            CAPTURE(r.fast_math_text);
            CHECK((to_string(r.q) == r.fast_math_text || (!daz_row && to_string(r.q) == r.text)));
            CHECK((os.str() == r.fast_math_text || (!daz_row && os.str() == r.text)));
        } else {
            CHECK(to_string(r.q) == r.text);
            CHECK(os.str() == r.text);
        }
    }
}

TEST_CASE("to_string uses the shortest digits of each precision", "[io]") {
    CHECK(to_string(quatf{0.1f, 0, 0, 1}) == "1 + 0.1i");
    CHECK(to_string(quatf{0, 0, 0, 1.0f / 3.0f}) == "0.33333334");
    CHECK(to_string(quatd{0, 0, 0, 1.0 / 3.0}) == "0.3333333333333333");
    CHECK(to_string(quatl{0, 0, 0, 0.1L}) == "0.1");
    if (std::numeric_limits<long double>::digits == 64)  // x87 extended
        CHECK(to_string(quatl{0, 0, 0, 1.0L / 3.0L}) == "0.33333333333333333334");
    // Fast math (daz): the subnormal reads as 0, which is left out.
    CHECK(to_string(quatf{0, 0, 0, std::numeric_limits<float>::denorm_min()}) ==
          (test::daz_v<float> ? "0" : "1e-45"));
    CHECK(to_string(quatd{0, 0, 0, std::numeric_limits<double>::max()}) == "1.7976931348623157e+308");
}

TEST_CASE("operator<< honours width and ignores precision", "[io]") {
    std::ostringstream os;
    os << std::setprecision(2) << std::fixed << std::setw(12) << quatd{2.5, 0, 0, 1.0 / 3.0} << '|'
       << std::left << std::setw(4) << quatd{1, 0, 0, 0} << '|';
    CHECK(os.str() == "0.3333333333333333 + 2.5i|i   |");
}

TEMPLATE_TEST_CASE("to_chars stays within max_chars and reports a short buffer", "[io]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using lim = std::numeric_limits<T>;
    // The longest texts: four coefficients with all digits, the widest exponent, minus signs.
    const T longest = -std::nextafter(lim::min(), T(1)) * (T(1) + lim::epsilon());
    // Fast math (daz): a subnormal reads as 0 and is left out of the text, so there the longest
    // tiny coefficient is the smallest normal.
    const T tiniest = test::daz_v<T> ? -lim::min() : -lim::denorm_min();
    const quat<T> worst[] = {{longest, longest, longest, longest},
                             {-lim::max() / 3, -lim::max() / 3, -lim::max() / 3, -lim::max() / 3},
                             {-nan_<T>, -inf<T>, tiniest, -lim::min() * 3}};
    for (const quat<T>& q : worst) {
        char buf[max_chars<T>];
        const std::to_chars_result r = to_chars(buf, buf + sizeof buf, q);
        REQUIRE(r.ec == std::errc());
        const std::size_t n = static_cast<std::size_t>(r.ptr - buf);
        CAPTURE(std::string(buf, n));
        CHECK(n <= max_chars<T>);
        CHECK(n > max_chars<T> / 3);  // these are long: the bound is not absurdly loose
        // One character short: value_too_large, ptr == last, as std::to_chars.
        const std::to_chars_result s = to_chars(buf, buf + n - 1, q);
        CHECK(s.ec == std::errc::value_too_large);
        CHECK(s.ptr == buf + n - 1);
    }
    char one[1];
    CHECK(to_chars(one, one + 1, quat<T>{}).ptr == one + 1);
    CHECK(to_chars(one, one, quat<T>{}).ec == std::errc::value_too_large);
}

// --- Reading ---------------------------------------------------------------------------------

TEST_CASE("from_string reads the notation with any spacing and term order", "[io]") {
    struct row { const char* text; quatd q; };
    const row table[] = {
        {"1 + 2.5i - 5.71j", {2.5, -5.71, 0, 1}},
        {"1+2.5i-5.71j", {2.5, -5.71, 0, 1}},
        {"  -5.71j +1 +  2.5i  ", {2.5, -5.71, 0, 1}},
        {"\t1\n+\ti\r", {1, 0, 0, 1}},
        {"i", {1, 0, 0, 0}},
        {"-k", {0, 0, -1, 0}},
        {"+j", {0, 1, 0, 0}},
        {"- j", {0, -1, 0, 0}},
        {"2.5e-3j", {0, 2.5e-3, 0, 0}},
        {"2.5E+3k", {0, 0, 2.5e3, 0}},
        {"1e5i", {1e5, 0, 0, 0}},
        {"3", {0, 0, 0, 3}},
        {"-3.25", {0, 0, 0, -3.25}},
        {"5.", {0, 0, 0, 5}},
        {".5i", {0.5, 0, 0, 0}},
        {"2 i", {2, 0, 0, 0}},
        {"k + j + i + 1", {1, 1, 1, 1}},
        {"-2 - 2i - 2k", {-2, 0, -2, -2}},
        {"0", {0, 0, 0, 0}},
        {"0i", {0, 0, 0, 0}},
        {"007.50", {0, 0, 0, 7.5}},
        {"(1, 2.5, -5.71, 0)", {2.5, -5.71, 0, 1}},  // tuple: real part first (the document's order)
        {"( -1 ,+2,3e1,.5 )", {2, 30, 0.5, -1}},
        {"(0,0,0,1)", {0, 0, 1, 0}},
        {"inf i", {inf<double>, 0, 0, 0}},
        {"infi", {inf<double>, 0, 0, 0}},
        {"-inf", {0, 0, 0, -inf<double>}},
        {"1 - inf k", {0, 0, -inf<double>, 1}},
        {"(inf, -inf, 0, 1)", {-inf<double>, 0, 1, inf<double>}},
        {"4.9406564584124654e-324", {0, 0, 0, std::numeric_limits<double>::denorm_min()}},
        {"3e-324", {0, 0, 0, std::numeric_limits<double>::denorm_min()}},  // rounds up to it
        {"1.7976931348623157e308", {0, 0, 0, std::numeric_limits<double>::max()}},
        {"0.000000000000000000000000000000000000000000000000000000000000000000000000000000001",
         {0, 0, 0, 1e-81}},
    };
    for (const row& r : table) {
        CAPTURE(r.text);
        const parse_result<double> p = from_string(r.text);
        REQUIRE(p.ec == parse_errc::ok);
        REQUIRE(p.value.has_value());
        CHECK(p);
        CHECK(p.offset == std::strlen(r.text));
        CHECK(same_bits(*p.value, r.q));
    }
}

TEST_CASE("from_string keeps the sign of zero and of NaN", "[io]") {
    // The sign read from the bits (test::sign_bit): g++ folds std::signbit to x < 0 under fast math.
    const auto a = from_string("-0");
    REQUIRE(a);
    CHECK(test::sign_bit(a.value->w));
    const auto b = from_string("1 - 0i + 0j");
    REQUIRE(b);
    CHECK(test::sign_bit(b.value->x));
    CHECK(!test::sign_bit(b.value->y));
    CHECK(!test::sign_bit(b.value->z));  // a coordinate left out is +0
    const auto c = from_string("nan - nan k");
    REQUIRE(c);
    CHECK(hamilton::test::is_nan(c.value->w));
    CHECK(!test::sign_bit(c.value->w));
    CHECK(hamilton::test::is_nan(c.value->z));
    CHECK(test::sign_bit(c.value->z));
    const auto d = from_string("(-0, 0, -nan, 1)");
    REQUIRE(d);
    CHECK(test::sign_bit(d.value->w));
    CHECK(hamilton::test::is_nan(d.value->y));
    CHECK(test::sign_bit(d.value->y));
}

TEST_CASE("from_string reads each precision, with float-specific ranges", "[io]") {
    const auto f = from_string<float>("0.1 + 3.4028235e38i - 1e-45j");
    REQUIRE(f);
    CHECK(same_bits(*f.value, quatf{std::numeric_limits<float>::max(), -std::numeric_limits<float>::denorm_min(), 0,
                                    0.1f}));
    // Read as float directly, not through double (double rounding would give the wrong neighbour).
    // 1.00000005960464477550 lies just above the midpoint between 1 and nextafter(1, 2).
    CHECK(from_string<float>("1.00000005960464477550").value == quatf{0, 0, 0, std::nextafter(1.0f, 2.0f)});
    CHECK(from_string<float>("1.0000000596046447").value == quatf{0, 0, 0, 1.0f});
    CHECK(from_string<float>("1e39").ec == parse_errc::out_of_range);
    CHECK(from_string<float>("1e-50").ec == parse_errc::out_of_range);
    CHECK(from_string<double>("1e39").ec == parse_errc::ok);
}

TEST_CASE("long double reads subnormals and its own range", "[io]") {
    using lim = std::numeric_limits<long double>;
    // libstdc++ 12's std::from_chars(long double) returns result_out_of_range for these; ours reads them.
    const auto a = from_string<long double>(to_string(quatl{0, 0, 0, lim::denorm_min()}));
    REQUIRE(a);
    CHECK(a.value->w == lim::denorm_min());
    const long double sub = lim::min() / 3;
    const auto b = from_string<long double>(to_string(quatl{sub, 0, 0, 0}));
    REQUIRE(b);
    CHECK(b.value->x == sub);
    if (lim::digits == 64) {  // x87 extended
        CHECK(from_string<long double>("1.189731495357231765e+4932").value == quatl{0, 0, 0, lim::max()});
        CHECK(from_string<long double>("1e400").value == quatl{0, 0, 0, 1e400L});
        CHECK(from_string<long double>("1e5000").ec == parse_errc::out_of_range);
        CHECK(from_string<long double>("1e-5000").ec == parse_errc::out_of_range);
    }
}

TEST_CASE("the strtod path takes long digit strings and refuses absurd ones", "[io]") {
    // Leading and trailing zeros do not count as significant digits.
    const std::string zeros(3000, '0');
    const auto a = from_string<long double>("0." + zeros + "25e3001");  // 0.25e-3000 * 1e3001
    REQUIRE(a);
    CHECK(a.value->w == 2.5L);
    const auto b = from_string<long double>("25" + zeros + "e-3000i");
    REQUIRE(b);
    CHECK(b.value->x == 25.0L);
    // Exactly max_significant_digits digits are read (and rounded correctly); one more is refused.
    const std::string ones(detail::max_significant_digits, '1');
    const auto c = from_string<long double>("0." + ones);
    REQUIRE(c);
    CHECK(c.value->w == 1.0L / 9.0L);
    const auto d = from_string<long double>("1 + 0." + ones + "1j");
    CHECK(d.ec == parse_errc::too_many_digits);
    CHECK(d.offset == 4);
    // float and double go through std::from_chars where the library has it, which has no limit.
    if (HAMILTON_DETAIL_IO_CHARCONV) CHECK(from_string<double>("0." + ones + "1").value == quatd{0, 0, 0, 1.0 / 9.0});
}

TEST_CASE("bad input gives an error code and the offset of the problem", "[io]") {
    struct row { const char* text; parse_errc ec; std::size_t offset; };
    using e = parse_errc;
    const row table[] = {
        {"", e::empty, 0},
        {"   ", e::empty, 3},
        {"1 + + i", e::missing_number, 4},
        {"1 +", e::missing_number, 3},
        {"-", e::missing_number, 1},
        {"+-1", e::missing_number, 1},
        {"1 - -2", e::missing_number, 4},
        {"2q", e::unexpected_character, 1},
        {"3ii", e::unexpected_character, 2},
        {"ij", e::unexpected_character, 1},
        {"2i3", e::unexpected_character, 2},
        {"1.2.3", e::unexpected_character, 3},
        {"2e", e::unexpected_character, 1},
        {"2e+", e::unexpected_character, 1},
        {"2 e5", e::trailing_characters, 2},
        {".", e::unexpected_character, 0},
        {"q", e::unexpected_character, 0},
        {"@", e::unexpected_character, 0},
        {"I", e::unexpected_character, 0},  // units are lowercase
        {"infinity", e::unexpected_character, 4},
        {"0x1p3", e::unexpected_character, 1},
        {"i j", e::missing_operator, 2},
        {"1 2", e::missing_operator, 2},
        {"1 + 2i 3j", e::missing_operator, 7},
        {"2 inf", e::missing_operator, 2},
        {"1 (2)", e::missing_operator, 2},
        {"1e999", e::out_of_range, 0},
        {"1 + 1e999i", e::out_of_range, 4},
        {"1e-999", e::out_of_range, 0},
        {"2e-324", e::out_of_range, 0},  // nonzero, rounds to zero
        {"(1, 2, 1e400, 4)", e::out_of_range, 7},
        {"2i + 3i", e::repeated_unit, 5},
        {"1 + 2", e::repeated_unit, 4},
        {"k - 0 - k", e::repeated_unit, 8},
        {"1 + i)", e::trailing_characters, 5},
        {"1 + i @", e::trailing_characters, 6},
        {"1 + i,", e::trailing_characters, 5},
        {"1@", e::trailing_characters, 1},
        {"(1, 2, 3, 4) x", e::trailing_characters, 13},
        {"(1, 2, 3, 4)(", e::trailing_characters, 12},
        {"1 \xe2\x88\x92 2i", e::trailing_characters, 2},  // U+2212 MINUS SIGN is not '-'
        {"(1, 2, 3)", e::tuple_size, 8},
        {"(1, 2, 3, 4, 5)", e::tuple_size, 11},
        {"(1, 2, 3, 4", e::missing_parenthesis, 11},
        {"(", e::missing_parenthesis, 1},
        {"(1, -", e::missing_parenthesis, 5},
        {"(1, , 2, 3)", e::missing_number, 4},
        {"(1, 2i, 3, 4)", e::unexpected_character, 5},
        {"(1 2, 3, 4)", e::unexpected_character, 3},
        {"(1 + 2i)", e::unexpected_character, 3},
        {"(i, 1, 2, 3)", e::unexpected_character, 1},
    };
    for (const row& r : table) {
        CAPTURE(r.text);
        const std::size_t n = std::strlen(r.text);
        const parse_result<double> p = from_string(std::string_view(r.text, n));
        CHECK(p.ec == r.ec);
        CHECK(p.offset == r.offset);
        CHECK(!p);
        CHECK(!p.value.has_value());
        CHECK(describe(p.ec) != describe(parse_errc::ok));
        // from_chars: the same error, ptr at the problem, and the destination untouched.
        const quatd sentinel{-7.25, 1e300, -0.0, 42};
        quatd q = sentinel;
        const from_chars_result c = from_chars(r.text, r.text + n, q);
        CHECK(c.ec == r.ec);
        CHECK(c.ptr == r.text + r.offset);
        CHECK(same_bits(q, sentinel));
        // The same for the other precisions (the codes do not depend on T here).
        quatf qf{1, 2, 3, 4};
        CHECK(from_chars(r.text, r.text + n, qf).ec == r.ec);
        CHECK(same_bits(qf, quatf{1, 2, 3, 4}));
    }
}

TEST_CASE("from_chars reads the whole range and writes only on success", "[io]") {
    const char text[] = "1 + 2i - 3k";
    quatd q{9, 9, 9, 9};
    const from_chars_result r = from_chars(text, text + sizeof text - 1, q);
    CHECK(r);
    CHECK(r.ptr == text + sizeof text - 1);
    CHECK(q == quatd{2, 0, -3, 1});
    // A range that stops inside the text reads only that part: "1 + 2" repeats the real part.
    quatd s{9, 9, 9, 9};
    const from_chars_result t = from_chars(text, text + 5, s);
    CHECK(t.ec == parse_errc::repeated_unit);
    CHECK(s == quatd{9, 9, 9, 9});
    // No terminating NUL is needed or read.
    char nonul[2] = {'-', 'k'};
    quatd u;
    CHECK(from_chars(nonul, nonul + 2, u));
    CHECK(u == quatd{0, 0, -1, 0});
}

// --- Round trips -----------------------------------------------------------------------------

TEMPLATE_TEST_CASE("to_string then from_string gives back the same bits", "[io][roundtrip]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    test::rng g(0x10'2024u + sizeof(T));
    for (int n = 0; n < 20000; ++n) {
        const quat<T> q = random_text_quat<T>(g);
        const std::string s = to_string(q);
        const parse_result<T> p = from_string<T>(s);
        CAPTURE(s);
        REQUIRE(p.ec == parse_errc::ok);
        REQUIRE(same_bits(*p.value, q));
        REQUIRE(s.size() <= max_chars<T>);
    }
}

TEMPLATE_TEST_CASE("the tuple form round-trips too", "[io][roundtrip]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    test::rng g(77);
    char buf[4 * (detail::max_number_chars<T> + 8)];
    for (int n = 0; n < 2000; ++n) {
        const quat<T> q = random_text_quat<T>(g);
        // Build "(w, x, y, z)" from the single-coordinate texts.
        std::string s = "(";
        const T c[4] = {q.w, q.x, q.y, q.z};
        for (int i = 0; i < 4; ++i) {
            const std::to_chars_result r = to_chars(buf, buf + sizeof buf, quat<T>{0, 0, 0, c[i]});
            std::string t(buf, r.ptr);
            if (t == "0" && test::sign_bit(c[i])) t = "-0";
            s += t + (i < 3 ? ", " : ")");
        }
        CAPTURE(s);
        const parse_result<T> p = from_string<T>(s);
        REQUIRE(p.ec == parse_errc::ok);
        REQUIRE(same_bits(*p.value, q));
    }
}

TEMPLATE_TEST_CASE("the printf/strtod fallback round-trips the same bits", "[io][roundtrip][fallback]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    test::rng g(4242);
    char buf[detail::max_number_chars<T> + 1];
    for (int n = 0; n < 3000; ++n) {
        const T v = std::fabs(random_real<T>(g));
        if (!hamilton::test::is_finite(v)) continue;
        const std::to_chars_result w = detail::write_real_printf(buf, buf + sizeof buf, v);
        REQUIRE(w.ec == std::errc());
        const std::string s(buf, w.ptr);
        CAPTURE(s);
        REQUIRE(detail::scan_number(buf, w.ptr) == w.ptr);
        T back{};
        if (test::daz_v<T> && test::is_subnormal(v)) {
            // Fast math (daz): strtod's subnormal result reads as 0, and a nonzero text that reads
            // as 0 is out of range.
            REQUIRE(detail::read_real_strto(buf, w.ptr, back) == parse_errc::out_of_range);
        } else {
            REQUIRE(detail::read_real_strto(buf, w.ptr, back) == parse_errc::ok);
            REQUIRE(back == v);
            REQUIRE(test::sign_bit(back) == test::sign_bit(v));
        }
#if HAMILTON_DETAIL_IO_CHARCONV
        // Where both exist, the fallback writes as few significant digits as std::to_chars.
        char ref[detail::max_number_chars<T> + 1];
        const std::to_chars_result r = std::to_chars(ref, ref + sizeof ref, v);
        auto digits = [](const char* a, const char* b) {
            int d = 0, lead = 1;
            for (; a != b && *a != 'e'; ++a) {
                if (*a == '.') continue;
                if (*a != '0') lead = 0;
                d += !lead;
            }
            return d;
        };
        const int ours = digits(buf, w.ptr), theirs = digits(ref, r.ptr);
        CAPTURE(std::string(ref, r.ptr));
        // Trailing zeros that %g drops but to_chars keeps in fixed notation ("1e+20" vs "100000...").
        // Fast math (daz): std::to_chars compares the subnormal with 0 and writes "0", where printf
        // reads its bits and writes its digits.
        const bool daz_zero = test::daz_v<T> && test::is_subnormal(v) && std::string(ref, r.ptr) == "0";
        REQUIRE((daz_zero || ours <= std::max(theirs, 1)));
#endif
    }
    // Shortest, not max_digits10: "%.17g" of 0.1 would be 0.10000000000000001.
    auto text = [&](T v) { return std::string(buf, detail::write_real_printf(buf, buf + sizeof buf, v).ptr); };
    CHECK(text(static_cast<T>(0.1L)) == "0.1");
    CHECK(text(static_cast<T>(1e23L)) == "1e+23");
    CHECK(text(T(0)) == "0");
    const char* two_thirds = std::is_same_v<T, float>    ? "0.6666667"
                             : std::is_same_v<T, double> ? "0.6666666666666666"
                                                         : "0.6666666666666666667";
    if (std::numeric_limits<T>::digits == 64) CHECK(text(T(2) / T(3)) == two_thirds);  // x87 long double
    if (!std::is_same_v<T, long double>) CHECK(text(T(2) / T(3)) == two_thirds);
}

TEMPLATE_TEST_CASE("the strtod reader agrees with strtod on the raw text, and with std::from_chars",
                   "[io][fallback]", HAMILTON_ALL_REAL_TYPES) {
    // read_real_strto rewrites the digits as "<integer>e<exponent>" first; the value must be the one
    // the C library gives for the text as written (C locale here), and std::from_chars's where
    // the library has it (float and double; libstdc++'s long double one rejects subnormals).
    using T = TestType;
    test::rng g(99);
    char text[64];
    int subnormal = 0, out_of_range = 0, daz_subnormal = 0;
    for (int n = 0; n < 20000; ++n) {
        // Random digits, point and exponent around the type's range (including its edges).
        const int len = static_cast<int>(g() % 25) + 1;
        int k = 0;
        const int point = static_cast<int>(g() % static_cast<std::uint64_t>(len + 1));
        for (int i = 0; i < len; ++i) {
            if (i == point) text[k++] = '.';
            text[k++] = static_cast<char>('0' + g() % 10);
        }
        const int emax = std::numeric_limits<T>::max_exponent10 + std::numeric_limits<T>::max_digits10 + 30;
        const long long ex = static_cast<long long>(g() % static_cast<std::uint64_t>(2 * emax + 1)) - emax;
        k += std::snprintf(text + k, sizeof text - static_cast<std::size_t>(k), "e%lld", ex);
        CAPTURE(std::string(text, static_cast<std::size_t>(k)));
        T a{};
        const parse_errc ours = detail::read_real_strto(text, text + k, a);
        char* end = nullptr;
        const T direct = detail::strto<T>(text, &end);
        REQUIRE(end == text + k);
        bool nonzero_digits = false;
        for (const char* c = text; *c != 'e'; ++c) nonzero_digits |= *c >= '1' && *c <= '9';
        if (hamilton::test::is_inf(direct) || (direct == T(0) && nonzero_digits)) {
            REQUIRE(ours == parse_errc::out_of_range);
            ++out_of_range;
            // Fast math (daz): strtod's subnormal result compares equal to 0 here.
            daz_subnormal += test::daz_v<T> && test::is_subnormal(direct);
        } else {
            REQUIRE(ours == parse_errc::ok);
            REQUIRE(a == direct);
            subnormal += std::fpclassify(a) == FP_SUBNORMAL;
        }
#if HAMILTON_DETAIL_IO_CHARCONV
        if constexpr (!std::is_same_v<T, long double>) {
            T b{};
            const std::from_chars_result theirs = std::from_chars(text, text + k, b);
            REQUIRE(theirs.ptr == text + k);
            if (test::daz_v<T> && test::is_subnormal(b)) {
                // Fast math (daz): from_chars builds the subnormal from the digits; ours is out of range
                // (above).
                REQUIRE(theirs.ec == std::errc());
                REQUIRE(ours == parse_errc::out_of_range);
            } else {
                REQUIRE((theirs.ec == std::errc::result_out_of_range) == (ours == parse_errc::out_of_range));
                if (ours == parse_errc::ok) REQUIRE(a == b);
            }
        }
#endif
    }
    // Fast math (daz): the subnormal texts are the out-of-range ones whose strtod value is subnormal.
    CHECK((test::daz_v<T> ? daz_subnormal : subnormal) > 20);
    CHECK(out_of_range > 50);  // both ends of the exponent range are reached
    T z{};
    const std::string_view zero = "0.000e-99999";
    CHECK(detail::read_real_strto(zero.data(), zero.data() + zero.size(), z) == parse_errc::ok);
    CHECK(z == T(0));
}

TEST_CASE("printf's locale decimal point is put back to '.'", "[io][fallback]") {
    char a[] = "1,5e+20";
    CHECK(detail::fix_decimal_point(a, 7, ",") == 7);
    CHECK(std::string(a, 7) == "1.5e+20");
    char b[] = "12\xd9\xab" "25";  // U+066B ARABIC DECIMAL SEPARATOR, two bytes
    const std::size_t n = detail::fix_decimal_point(b, 6, "\xd9\xab");
    CHECK(std::string(b, n) == "12.25");
    char c[] = "3.25";
    CHECK(detail::fix_decimal_point(c, 4, ".") == 4);
    CHECK(std::string(c, 4) == "3.25");
}

TEST_CASE("random text never crashes the parser, and what it accepts reads back the same", "[io][fuzz]") {
    test::rng g(31337);
    const char alphabet[] = "0123456789.eE+-ijknaf(),  \t@1i";
    char s[24];
    int accepted = 0;
    for (int n = 0; n < 30000; ++n) {
        const std::size_t len = g() % sizeof s;
        for (std::size_t i = 0; i < len; ++i) s[i] = alphabet[g() % (sizeof alphabet - 1)];
        const std::string_view text(s, len);
        CAPTURE(std::string(text));
        const parse_result<double> p = from_string(text);
        REQUIRE(p.offset <= len);
        REQUIRE(p.value.has_value() == (p.ec == parse_errc::ok));
        if (!p) continue;
        ++accepted;
        const auto again = from_string(to_string(*p.value));
        REQUIRE(again);
        REQUIRE(same_bits(*again.value, *p.value));
        // The stream reader accepts the same text with the same value and leaves only whitespace.
        std::istringstream is{std::string(text)};
        quatd q{5, 5, 5, 5};
        REQUIRE(static_cast<bool>(is >> q));
        REQUIRE(same_bits(q, *p.value));
        REQUIRE((is >> std::ws).eof());
    }
    CHECK(accepted > 500);
}

// --- Streams ---------------------------------------------------------------------------------

TEST_CASE("operator>> reads successive quaternions from a stream", "[io][stream]") {
    // A sign after whitespace continues the quaternion, even across a line break: "j\n- 2.5e-3 i".
    std::istringstream is("1 + 2i - 3k  (1, 2, 3, 4)\ni j\n-2.5e-3 i + 1\n 5 k\t-0");
    quatd a, b, c, d, e, f;
    REQUIRE(static_cast<bool>(is >> a >> b >> c >> d >> e));
    CHECK(a == quatd{2, 0, -3, 1});
    CHECK(b == quatd{2, 3, 4, 1});
    CHECK(c == quatd{1, 0, 0, 0});
    CHECK(d == quatd{-2.5e-3, 1, 0, 1});
    CHECK(e == quatd{0, 0, 5, -0.0});
    CHECK(test::sign_bit(e.w));  // from the bits: g++ folds std::signbit to x < 0 under fast math
    CHECK(!(is >> f));
    CHECK(is.eof());
    quatd g{1, 2, 3, 4};
    CHECK(!(is >> g));
    CHECK(g == quatd{1, 2, 3, 4});
}

TEST_CASE("operator>> sets failbit and leaves the value alone on bad input", "[io][stream]") {
    const char* bad[] = {"", "   ", "1 + + i", "2q", "3ii", "1e999", "2i + 3i", "(1, 2, 3)", "@", "(1, 2, 3, 4"};
    for (const char* text : bad) {
        CAPTURE(text);
        std::istringstream is(text);
        quatf q{1, 2, 3, 4};
        is >> q;
        CHECK(is.fail());
        CHECK(same_bits(q, quatf{1, 2, 3, 4}));
    }
    // A text longer than the stream reader's buffer fails instead of being cut.
    const std::string long_text = "0." + std::string(detail::max_stream_chars, '0') + "1e1000i";
    std::istringstream is(long_text);
    quatd q{1, 2, 3, 4};
    is >> q;
    CHECK(is.fail());
    CHECK(q == quatd{1, 2, 3, 4});
    // The same text in a string is fine: 10^-1025 * 10^1000.
    const auto p = from_string(long_text);
    REQUIRE(p);
    CHECK(p.value->x == 1e-25);
}

TEST_CASE("operator>> stops before what cannot continue the notation", "[io][stream]") {
    std::istringstream is("1 + 2i, 3j; (0, 0, 0, 1)x");
    quatd a, b, c;
    char comma = 0, semi = 0, x = 0;
    REQUIRE(static_cast<bool>(is >> a >> comma >> b >> semi >> c >> x));
    CHECK(a == quatd{2, 0, 0, 1});
    CHECK(comma == ',');
    CHECK(b == quatd{0, 3, 0, 0});
    CHECK(semi == ';');
    CHECK(c == quatd{0, 0, 1, 0});
    CHECK(x == 'x');
    // noskipws: leading whitespace is not skipped, so nothing is read.
    std::istringstream ws(" 1");
    quatd d{1, 2, 3, 4};
    ws >> std::noskipws >> d;
    CHECK(ws.fail());
    CHECK(d == quatd{1, 2, 3, 4});
}

// --- The fuzz seed corpus -------------------------------------------------------------------

TEST_CASE("the seed corpus: valid_* files parse and invalid_* files are rejected", "[io][fuzz]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(__FILE__).parent_path() / "fuzz" / "corpus";
    std::error_code ec;
    int valid = 0, invalid = 0;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const bool want_ok = name.rfind("valid_", 0) == 0;
        if (!want_ok && name.rfind("invalid_", 0) != 0) continue;  // other seeds: the fuzzer's own
        std::ifstream in(it->path(), std::ios::binary);
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        CAPTURE(name, text);
        // Each precision: long double holds every valid seed; float and double some of them.
        const auto l = from_string<long double>(text);
        CHECK(static_cast<bool>(l) == want_ok);
        if (want_ok) {
            const auto again = from_string<long double>(to_string(*l.value));
            REQUIRE(again);
            CHECK(same_bits(*again.value, *l.value));
        }
        (want_ok ? valid : invalid) += 1;
    }
    CHECK(!ec);
    CHECK(valid >= 20);
    CHECK(invalid >= 20);
}

// --- GLM ------------------------------------------------------------------------------------

TEST_CASE("GLM's to_string is lossy (printf %f), ours reads back the same bits", "[io][glm]") {
    // glm::to_string(quat) in gtx/string_cast prints each component with "%f": six decimals, so a
    // small rotation prints as the identity, and GLM has no parser to read text back at all.
    const quatd small{1e-7, 0, 0, 1};
    const std::string glm_text = glm::to_string(test::to_glm(small));
    CHECK(glm_text == "dquat(1.000000, {0.000000, 0.000000, 0.000000})");
    CHECK(to_string(small) == "1 + 1e-07i");
    const auto back = from_string(to_string(small));
    REQUIRE(back);
    CHECK(*back.value == small);
    // And it prints every digit of a large component's binary value, in fixed notation.
    CHECK(glm::to_string(test::to_glm(quatf{0, 0, 0, 1e20f})) ==
          "quat(100000002004087734272.000000, {0.000000, 0.000000, 0.000000})");
    CHECK(to_string(quatf{0, 0, 0, 1e20f}) == "1e+20");
}
