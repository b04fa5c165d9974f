// SPDX-License-Identifier: MIT
// format.hpp: std::formatter for quat, vec3, mat3, mat4. Where the standard library has no <format>
// (g++ 12's libstdc++, C++17), one test checks that the header knows it and says so; the formatter
// itself runs in the test-clang19 preset (clang++-19, libc++-19, C++20).
#include "support/support.hpp"

#include <hamilton/format.hpp>

#include <cstdio>

#if HAMILTON_HAS_FORMAT
#include <format>
#include <string>
#endif

using namespace hamilton;
using namespace hamilton::test;
using namespace hamilton::literals;

#if !HAMILTON_HAS_FORMAT

TEST_CASE("format.hpp is inactive exactly where the standard library has no std::format", "[format]") {
    // The header's test, not a silent pass: HAMILTON_HAS_FORMAT is 0 only without __cpp_lib_format
    // or below C++20; where both exist the other branch of this file is compiled instead.
#if defined(__cpp_lib_format) && __cplusplus >= 202002L
    FAIL("__cpp_lib_format is defined in C++20, but format.hpp set HAMILTON_HAS_FORMAT to 0");
#else
    CHECK_FALSE(HAMILTON_HAS_FORMAT);
    std::printf("test_format: std::format is not available here (__cplusplus = %ld, __cpp_lib_format %s); "
                "the formatter tests run in the test-clang19 preset\n",
                static_cast<long>(__cplusplus),
#if defined(__cpp_lib_format)
                "defined"
#else
                "not defined"
#endif
    );
#endif
}

#else

namespace {
template <class T>
std::string component(T v, const char* spec) {
    return std::vformat(spec, std::make_format_args(v));
}
}  // namespace

TEMPLATE_TEST_CASE("std::format(\"{}\", q) is to_string(q), character for character", "[format][io]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(71);
    for (int n = 0; n < 2000; ++n) {
        const quat<T> q = random_quat<T>(g, T(1000));
        CHECK(std::format("{}", q) == to_string(q));
        // And it reads back bit for bit, so the digits are the shortest that round-trip.
        const parse_result<T> back = from_string<T>(std::format("{}", q));
        REQUIRE(back);
        CHECK(*back.value == q);
    }
    const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
    CHECK(std::format("{}", quat<T>{}) == "1");
    CHECK(std::format("{}", quat<T>{0, 0, 0, 0}) == "0");
    CHECK(std::format("{}", quat<T>{0, 0, 0, T(-0.0)}) == "-0");
    CHECK(std::format("{}", quat<T>{1, 0, -1, 0}) == "i - k");
    CHECK(std::format("{}", quat<T>{inf, 0, nan, T(-2.5)}) == to_string(quat<T>{inf, 0, nan, T(-2.5)}));
}

TEST_CASE("std::format of a quat: the document's values", "[format][document]") {
    CHECK(std::format("{}", 1 + 2.5_i - 5.71_j) == "1 + 2.5i - 5.71j");
    CHECK(std::format("{}", quatf(1 - 1_i + 2_j)) == "1 - i + 2j");
    CHECK(std::format("{}", quatd{0.1, 0, 0, 0.3}) == "0.3 + 0.1i");
    CHECK(std::format("{}", quatf{0.1f, 0, 0, 0.3f}) == "0.3 + 0.1i");
}

TEMPLATE_TEST_CASE("{:.p}, {:.pf}, {:.pe} write each coefficient as std::format writes a real", "[format]",
                   HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(72);
    for (const char* spec : {"{:.3}", "{:.1}", "{:.9}", "{:.2f}", "{:.0f}", "{:.4e}", "{:g}", "{:.5g}", "{:e}"}) {
        for (int n = 0; n < 300; ++n) {
            const quat<T> q = random_quat<T>(g, T(1e4));
            // The reference: the notation assembled from std::format of each coefficient.
            std::string want = component(q.w, spec);
            auto term = [&](T c, const char* unit) {
                want += std::signbit(c) ? " - " : " + ";
                want += component(std::fabs(c), spec) + unit;
            };
            term(q.x, "i");
            term(q.y, "j");
            term(q.z, "k");
            CHECK(std::vformat(spec, std::make_format_args(q)) == want);
        }
    }
}

TEST_CASE("{:.3} is significant digits, {:.3f} digits after the point", "[format]") {
    const quatd q{0.0012345, -2, 0, 3.14159};
    CHECK(std::format("{:.3}", q) == "3.14 + 0.00123i - 2j");
    CHECK(std::format("{:.3f}", q) == "3.142 + 0.001i - 2.000j");
    CHECK(std::format("{:.2e}", q) == "3.14e+00 + 1.23e-03i - 2.00e+00j");
    // The coefficient 1 on a unit is left out only when exactly 1, like to_string.
    CHECK(std::format("{:.3}", quatd{1.0001, 0, 0, 0}) == "1i");
    CHECK(std::format("{:.3}", quatd{1, 0, 0, 0}) == "i");
    CHECK(std::format("{:.3}", quatd{0, 0, 0, 0}) == "0");
    CHECK(std::format("{:.2f}", quatd{0, 0, 0, -0.0}) == "-0.00");
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(std::format("{:.3}", quatd{inf, -nan, 0, -inf}) == "-inf + inf i - nan j");
    // long double: against hand-computed text (20 significant digits exceed double's 17).
    CHECK(std::format("{:.20}", quatl::real(1.0L / 3)) == "0.33333333333333333334");
    CHECK(std::format("{}", quatl::real(1.0L / 3)) == to_string(quatl::real(1.0L / 3)));
}

TEMPLATE_TEST_CASE("std::format of vec3, mat3, mat4: components as a real is written", "[format][vec3][matrix]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    CHECK(std::format("{}", vec3<T>{1, T(-2.5), T(-0.0)}) == "(1, -2.5, -0)");
    CHECK(std::format("{:.2f}", vec3<T>{1, T(-2.5), 0}) == "(1.00, -2.50, 0.00)");
    // Rows top to bottom: m(0, 1) is the second number, although storage is column-major.
    mat3<T> m;
    m(0, 1) = 5;
    m(2, 0) = T(0.25);
    CHECK(std::format("{}", m) == "[[1, 5, 0], [0, 1, 0], [0.25, 0, 1]]");
    mat4<T> t(mat3<T>{}, vec3<T>{7, 8, 9});
    CHECK(std::format("{}", t) == "[[1, 0, 0, 7], [0, 1, 0, 8], [0, 0, 1, 9], [0, 0, 0, 1]]");
    CHECK(std::format("{:.1e}", mat3<T>{}) ==
          "[[1.0e+00, 0.0e+00, 0.0e+00], [0.0e+00, 1.0e+00, 0.0e+00], [0.0e+00, 0.0e+00, 1.0e+00]]");
    // Shortest round-trip digits: each component reads back.
    rng g(73);
    for (int n = 0; n < 200; ++n) {
        const quat<T> r = random_quat<T>(g);
        const vec3<T> v{r.x, r.y, r.z};
        CHECK(std::format("{}", v) == "(" + to_string(quat<T>{0, 0, 0, v.x}) + ", " +
                                          to_string(quat<T>{0, 0, 0, v.y}) + ", " +
                                          to_string(quat<T>{0, 0, 0, v.z}) + ")");
    }
}

#if defined(__cpp_exceptions)
TEST_CASE("a spec outside [.precision][e|f|g] is a format_error", "[format]") {
    const quatf q{};
    for (const char* bad : {"{:10}", "{:x}", "{:+}", "{:#}", "{:.}", "{:.3a}", "{:.101}", "{:L}"}) {
        INFO(bad);
        CHECK_THROWS_AS(std::vformat(bad, std::make_format_args(q)), std::format_error);
    }
}
#endif

#endif
