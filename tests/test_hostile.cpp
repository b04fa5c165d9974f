// SPDX-License-Identifier: MIT
// Hostile values for every public function: ±0, subnormals, the largest and smallest finite values,
// ±inf, NaN, non-unit and zero quaternions, zero and parallel vectors. Each row of a table is one
// call and the result its header documents (or, where none was documented, the one now documented
// there). Runs under ASan+UBSan in the test-sanitize preset with no report.
// A row that breaks a unit_* precondition (a zero or infinite "unit" quaternion) checks the answer
// the function gives with assertions off: HAMILTON_ASSERT records here instead of aborting, and
// tests/test_preconditions.cpp checks that each such precondition check fires.
#include "support/record_assert.hpp"
#include "support/support.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/frames.hpp>
#include <hamilton/interpolation.hpp>
#include <hamilton/io.hpp>

#include <cstring>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

using namespace hamilton;

namespace {

/// The hostile values of one type. In fast-math builds they are read at run time (test::opaque), as
/// a program reads its data: clang folds arithmetic on a NaN or infinity it can see to anything.
#if HAMILTON_TEST_FAST_MATH
#define HAMILTON_TEST_HOSTILE(v) static inline const T v = hamilton::test::opaque
#else
#define HAMILTON_TEST_HOSTILE(v) static constexpr T v =
#endif
template <class T>
struct h {
    HAMILTON_TEST_HOSTILE(inf)(std::numeric_limits<T>::infinity());
    HAMILTON_TEST_HOSTILE(nan)(std::numeric_limits<T>::quiet_NaN());
    HAMILTON_TEST_HOSTILE(max)(std::numeric_limits<T>::max());
    HAMILTON_TEST_HOSTILE(min)(std::numeric_limits<T>::min());          // smallest normal
    HAMILTON_TEST_HOSTILE(den)(std::numeric_limits<T>::denorm_min());   // smallest subnormal
    HAMILTON_TEST_HOSTILE(nz)(-T(0));
};
#undef HAMILTON_TEST_HOSTILE

/// Same value, bit for bit up to NaN payloads: signed zeros differ, NaN equals NaN.
template <class T>
bool same(T a, T b) {
    if (hamilton::test::is_nan(a) || hamilton::test::is_nan(b)) return hamilton::test::is_nan(a) && hamilton::test::is_nan(b);
    return a == b && std::signbit(a) == std::signbit(b);
}
/// Same value, with -0 == +0 (where a header documents a zero but not its sign).
template <class T>
bool equal(T a, T b) {
    if (hamilton::test::is_nan(a) || hamilton::test::is_nan(b)) return hamilton::test::is_nan(a) && hamilton::test::is_nan(b);
    return a == b;
}

template <class T>
std::string show(T v) {
    std::ostringstream s;
    s.precision(std::numeric_limits<T>::max_digits10);
    s << v;
    return s.str();
}
template <class T>
std::string show(const quat<T>& q) {
    return "(x " + show(q.x) + ", y " + show(q.y) + ", z " + show(q.z) + ", w " + show(q.w) + ")";
}
template <class T>
std::string show(const vec3<T>& v) {
    return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}
template <class T>
std::string show(const mat3<T>& m) {
    return "[" + show(m.column(0)) + " " + show(m.column(1)) + " " + show(m.column(2)) + "]";
}
template <class T>
std::string show(const std::optional<T>& o) {
    return o ? show(*o) : std::string("nullopt");
}

// Fast math (HAMILTON_TEST_FAST_MATH builds) breaks some IEEE claims by design; each such row names
// the reason and checks its fast-math expectation instead, in those builds only:
//  - recip: 1/sqrt(x) becomes rsqrt(x) and one Newton step (g++, float), x / y may become x · (1/y):
//    a result that IEEE gives exactly (a unit component, an identity) may be an ulp off.
//  - daz: flush-to-zero and denormals-are-zero: a subnormal input reads as 0 (and a product whose
//    exact value is subnormal is 0), so the row gets the documented answer for a zero input.
constexpr bool fast_math = HAMILTON_TEST_FAST_MATH != 0;
constexpr const char* recip = "recip: rsqrt + Newton / reciprocal";
constexpr const char* daz = "daz: the subnormal input reads as 0";
inline std::string fm(const char* why, const std::string& call) {
    return "fast math (" + std::string(why) + "): " + call;
}
using hamilton::test::daz_v;  // denormals-are-zero: fast math on SSE float and double
/// Each component 0 or subnormal: what a denormals-are-zero build reads as the zero vector.
template <class T>
bool reads_as_zero(T v) {
    return std::fabs(v) < std::numeric_limits<T>::min();
}

/// One row: the call, what it returned, what is documented, and whether they agree.
struct row {
    std::string call, got, want;
    bool ok;
};

template <class T>
struct table {
    std::vector<row> rows;

    // Exact results (signed zeros compared unless `signs` is false).
    void is(const std::string& call, T got, T want, bool signs = true) {
        rows.push_back({call, show(got), show(want), signs ? same(got, want) : equal(got, want)});
    }
    void is(const std::string& call, const quat<T>& got, const quat<T>& want, bool signs = false) {
        auto eq = [&](T a, T b) { return signs ? same(a, b) : equal(a, b); };
        rows.push_back({call, show(got), show(want),
                        eq(got.x, want.x) && eq(got.y, want.y) && eq(got.z, want.z) && eq(got.w, want.w)});
    }
    void is(const std::string& call, const vec3<T>& got, const vec3<T>& want, bool signs = false) {
        auto eq = [&](T a, T b) { return signs ? same(a, b) : equal(a, b); };
        rows.push_back({call, show(got), show(want), eq(got.x, want.x) && eq(got.y, want.y) && eq(got.z, want.z)});
    }
    void is(const std::string& call, const std::optional<quat<T>>& got, const std::optional<quat<T>>& want) {
        const bool ok = got.has_value() == want.has_value() &&
                        (!got || (equal(got->x, want->x) && equal(got->y, want->y) &&
                                  equal(got->z, want->z) && equal(got->w, want->w)));
        rows.push_back({call, show(got), show(want), ok});
    }
    // Within `ulps` of a long double reference, in ulps of the reference's magnitude.
    void near(const std::string& call, const quat<T>& got, const quat<long double>& want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    void near(const std::string& call, const vec3<T>& got, const vec3<long double>& want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    void near(const std::string& call, T got, long double want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    // An exact IEEE claim whose fast-math expectation is the same value within `ulps` (recip).
    void exact(const std::string& call, const quat<T>& got, const quat<T>& want, double ulps, bool signs = false) {
        if (fast_math) near(fm(recip, call), got, quat<long double>(want), ulps);
        else is(call, got, want, signs);
    }
    void exact(const std::string& call, T got, T want, double ulps) {
        if (fast_math) near(fm(recip, call), got, static_cast<long double>(want), ulps);
        else is(call, got, want);
    }
    void exact(const std::string& call, const std::optional<quat<T>>& got, const quat<T>& want, double ulps) {
        if (fast_math) {
            if (got) near(fm(recip, call), *got, quat<long double>(want), ulps);
            else that(fm(recip, call), want, "a value", false);
        } else {
            is(call, got, want);
        }
    }
    void all_nan(const std::string& call, const quat<T>& got) {
        rows.push_back({call, show(got), "all NaN",
                        hamilton::test::is_nan(got.x) && hamilton::test::is_nan(got.y) && hamilton::test::is_nan(got.z) && hamilton::test::is_nan(got.w)});
    }
    void all_nan(const std::string& call, const vec3<T>& got) {
        rows.push_back({call, show(got), "all NaN", hamilton::test::is_nan(got.x) && hamilton::test::is_nan(got.y) && hamilton::test::is_nan(got.z)});
    }
    void all_nan(const std::string& call, const mat3<T>& got) {
        bool ok = true;
        for (T e : got.data) ok = ok && hamilton::test::is_nan(e);
        rows.push_back({call, show(got), "all NaN", ok});
    }
    template <class V>
    void that(const std::string& call, const V& got, const char* want, bool ok) {
        rows.push_back({call, show(got), want, ok});
    }
};

template <class T>
bool finite(const quat<T>& q) {
    return hamilton::test::is_finite(q.x) && hamilton::test::is_finite(q.y) && hamilton::test::is_finite(q.z) && hamilton::test::is_finite(q.w);
}
template <class T>
bool finite(const vec3<T>& v) {
    return hamilton::test::is_finite(v.x) && hamilton::test::is_finite(v.y) && hamilton::test::is_finite(v.z);
}
template <class T>
bool finite(const mat3<T>& m) {
    for (T e : m.data)
        if (!hamilton::test::is_finite(e)) return false;
    return true;
}
/// A finite rotation matrix (orthonormal columns, determinant +1) to a few ulps.
template <class T>
bool is_rotation(const mat3<T>& m) {
    if (!finite(m)) return false;
    const T tol = T(16) * std::numeric_limits<T>::epsilon();
    const mat3<T> p = transpose(m) * m;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 3; ++c)
            if (std::fabs(p(r, c) - (r == c ? T(1) : T(0))) > tol) return false;
    return std::fabs(determinant(m) - T(1)) <= tol;
}

template <class T>
void check(const table<T>& t) {
    for (const row& r : t.rows) {
        INFO(r.call << "\n  returned   " << r.got << "\n  documented " << r.want);
        CHECK(r.ok);
    }
}

// ---------------------------------------------------------------------------------------------
// quat.hpp: arithmetic, division, length, normalize, inverse.
template <class T>
table<T> quat_table() {
    using H = h<T>;
    using Q = quat<T>;
    using L = long double;
    table<T> t;
    const Q zero{0, 0, 0, 0}, nzero{H::nz, H::nz, H::nz, H::nz}, one{};
    const Q nan_w{0, 0, 0, H::nan}, nan_x{H::nan, 0, 0, 1};
    const Q inf_w{0, 0, 0, H::inf}, inf_x{H::inf, 0, 0, 0}, inf_mix{H::inf, -H::inf, 0, 1}, inf_nan{H::inf, H::nan, 0, 0};
    const Q max4{H::max, H::max, H::max, H::max}, half_max4{H::max / 2, H::max / 2, H::max / 2, H::max / 2};
    const Q min_x{H::min, 0, 0, 0}, den34{3 * H::den, 4 * H::den, 0, 0}, q1234{1, 2, 3, 4};

    // Division by a zero scalar or a zero quaternion is a NaN quaternion, from every side.
    t.all_nan("q / 0", q1234 / T(0));
    t.all_nan("q / -0", q1234 / H::nz);
    t.all_nan("2 / zero", T(2) / zero);
    t.all_nan("q / zero", q1234 / zero);
    t.all_nan("right_divide(q, zero)", right_divide(q1234, zero));
    t.all_nan("left_divide(zero, q)", left_divide(zero, q1234));
    t.all_nan("right_divide(q, nan)", right_divide(q1234, nan_w));
    // Exact ==: -0 == 0, NaN != NaN.
    t.that("zero == -zero", zero, "true", zero == nzero);
    t.that("nan_w == nan_w", nan_w, "false", !(nan_w == nan_w));
    t.that("nan_w != nan_w", nan_w, "true", nan_w != nan_w);
    t.is("conjugate(-zero)", conjugate(nzero), Q{0, 0, 0, H::nz}, true);
    // from_wxyz places each component, NaN, infinity and -0 included, in its named field.
    t.is("from_wxyz(nan, 0, 0, 0)", from_wxyz(H::nan, T(0), T(0), T(0)), nan_w);
    t.is("from_wxyz(0, inf, 0, 0)", from_wxyz(T(0), H::inf, T(0), T(0)), inf_x);
    t.is("from_wxyz(-0, -0, -0, -0)", from_wxyz(H::nz, H::nz, H::nz, H::nz), nzero, true);

    // length: no overflow or underflow anywhere in range; +inf for infinite, NaN for NaN.
    t.is("length(zero)", length(zero), T(0));
    t.is("length(-zero)", length(nzero), T(0), false);
    t.is("length(identity)", length(one), T(1));
    t.is("length(nan_w)", length(nan_w), H::nan);
    t.is("length(nan_x)", length(nan_x), H::nan);
    t.is("length(inf_w)", length(inf_w), H::inf);
    t.is("length(inf_mix)", length(inf_mix), H::inf);
    t.is("length(inf, nan)", length(inf_nan), H::nan);
    t.is("length(max4) (|q| = 2 max overflows)", length(max4), H::inf);
    t.near("length(max/2 x4) = max", length(half_max4), static_cast<L>(H::max), 1);
    t.is("length(min, 0, 0, 0)", length(min_x), H::min);
    t.is("length(3 den, 4 den, 0, 0) = 5 den", length(den34), 5 * H::den);
    t.is("length_squared(den34) underflows (documented)", length_squared(den34), T(0));

    // normalize: zero -> identity, NaN -> NaN, infinite -> direction of the infinite components.
    t.is("normalize(zero)", normalize(zero), one, true);
    t.is("normalize(-zero)", normalize(nzero), one, true);
    t.all_nan("normalize(nan_w)", normalize(nan_w));
    t.all_nan("normalize(inf, nan)", normalize(inf_nan));
    t.exact("normalize(inf_x)", normalize(inf_x), Q{1, 0, 0, 0}, 1);
    t.near("normalize(inf, -inf, 0, 1)", normalize(inf_mix), quat<L>{std::sqrt(0.5L), -std::sqrt(0.5L), 0, 0}, 1);
    t.near("normalize(max4)", normalize(max4), quat<L>{0.5L, 0.5L, 0.5L, 0.5L}, 1);
    if (daz_v<T>) t.is(fm(daz, "normalize(3 den, 4 den, 0, 0) = identity (zero q)"), normalize(den34), one);
    else t.near("normalize(3 den, 4 den, 0, 0)", normalize(den34), quat<L>{0.6L, 0.8L, 0, 0}, 2);
    t.exact("normalize(min, 0, 0, 0)", normalize(min_x), Q{1, 0, 0, 0}, 1);
    t.is("try_normalize(zero)", try_normalize(zero), std::nullopt);
    t.is("try_normalize(nan_x)", try_normalize(nan_x), std::nullopt);
    t.exact("try_normalize(inf_x)", try_normalize(inf_x), Q{1, 0, 0, 0}, 1);
    t.exact("try_normalize(min, 0, 0, 0)", try_normalize(min_x), Q{1, 0, 0, 0}, 1);

    // inverse: zero and NaN -> NaN (try_: nullopt); infinite -> zero; no spurious over/underflow.
    t.all_nan("inverse(zero)", inverse(zero));
    t.all_nan("inverse(-zero)", inverse(nzero));
    t.all_nan("inverse(nan_x)", inverse(nan_x));
    t.is("inverse(inf_w)", inverse(inf_w), zero);
    t.is("inverse(inf_mix)", inverse(inf_mix), zero);
    t.exact("inverse(min, 0, 0, 0) = -1/min i", inverse(min_x), Q{-1 / H::min, 0, 0, 0}, 1);
    t.is("inverse(max real) = 1/max, not 0", inverse(Q::real(H::max)), Q::real(1 / H::max));
    if (daz_v<T>) {  // the exact result, 2^-129 (float), is subnormal
        const Q r = inverse(half_max4);
        t.that(fm(daz, "inverse(max/2 x4) = 0 (subnormal result)"), r, "reads as 0",
               reads_as_zero(r.x) && reads_as_zero(r.y) && reads_as_zero(r.z) && reads_as_zero(r.w));
    } else {
        t.near("inverse(max/2 x4)", inverse(half_max4),
               quat<L>{-0.5L / H::max, -0.5L / H::max, -0.5L / H::max, 0.5L / H::max}, 2);
    }
    t.is("try_inverse(zero)", try_inverse(zero), std::nullopt);
    t.is("try_inverse(nan_w)", try_inverse(nan_w), std::nullopt);
    t.is("try_inverse(inf_x)", try_inverse(inf_x), zero);
    t.exact("inverse(identity)", inverse(one), Q{H::nz, H::nz, H::nz, 1}, 1, true);
    return t;
}

// ---------------------------------------------------------------------------------------------
// functions.hpp: exp, log, pow, sqrt.
template <class T>
table<T> functions_table() {
    using H = h<T>;
    using Q = quat<T>;
    using L = long double;
    table<T> t;
    const L pi = hamilton::pi<L>;
    const Q zero{0, 0, 0, 0}, nzero{H::nz, H::nz, H::nz, H::nz}, one{};
    const Q nan_w{0, 0, 0, H::nan}, nan_x{H::nan, 0, 0, 1};
    const Q inf_w{0, 0, 0, H::inf}, ninf_w{0, 0, 0, -H::inf}, inf_x{H::inf, 0, 0, 0};
    const Q max4{H::max, H::max, H::max, H::max}, max_x{H::max, 0, 0, 0};
    const Q den_x{H::den, 0, 0, 0}, den_w{0, 0, 0, H::den}, neg4{0, 0, 0, -4};

    // exp
    t.is("exp(zero)", exp(zero), one, true);
    t.is("exp(-zero)", exp(nzero), Q{H::nz, H::nz, H::nz, 1}, true);
    t.is("exp(-inf) = 0", exp(ninf_w), zero);
    t.is("exp(+inf) = +inf", exp(inf_w), Q{0, 0, 0, H::inf}, true);
    t.is("exp(12000 real): inf + 0i, no NaN", exp(Q::real(T(12000))), Q{0, 0, 0, H::inf}, true);
    t.is("exp(max real) = +inf", exp(Q::real(H::max)), Q{0, 0, 0, H::inf});
    t.is("exp(-max real) = 0", exp(Q::real(-H::max)), zero);
    t.all_nan("exp(inf i)", exp(inf_x));
    t.all_nan("exp(nan_w)", exp(nan_w));
    t.all_nan("exp(nan_x)", exp(nan_x));
    t.is("exp(den i) = 1 + den i (no 0/0)", exp(den_x), Q{H::den, 0, 0, 1}, true);
    t.that("exp(max i) is a finite unit", exp(max_x), "finite, |q| = 1",
           finite(exp(max_x)) && std::fabs(length(exp(max_x)) - T(1)) <= 4 * test::eps<T>);

    // log
    t.is("log(identity) = 0", log(one), zero);
    t.is("log(zero) = -inf", log(zero), Q{0, 0, 0, -H::inf});
    t.is("log(-zero) = -inf", log(nzero), Q{0, 0, 0, -H::inf});
    t.near("log(-4) = ln 4 + pi i", log(neg4), quat<L>{pi, 0, 0, std::log(4.0L)}, 2);
    t.near("log(-1) = pi i", log(Q::real(-1)), quat<L>{pi, 0, 0, 0}, 1);
    t.all_nan("log(nan_w)", log(nan_w));
    t.all_nan("log(nan_x)", log(nan_x));
    t.is("log(+inf) = +inf", log(inf_w), Q{0, 0, 0, H::inf});
    t.is("log(-inf): real part +inf", log(ninf_w).w, H::inf);
    t.near("log(-inf): vector part pi i", vector_part(log(ninf_w)), vec3<L>{pi, 0, 0}, 1);
    t.near("log(max4) is finite: ln(2 max) + pi/3 (i+j+k)/sqrt3", log(max4),
           quat<L>{pi / 3 / std::sqrt(3.0L), pi / 3 / std::sqrt(3.0L), pi / 3 / std::sqrt(3.0L),
                   std::log(2.0L) + std::log(static_cast<L>(H::max))},
           2);
    if (daz_v<T>) t.is(fm(daz, "log(den i) = log(0) = -inf"), log(den_x), Q{0, 0, 0, -H::inf});
    else t.near("log(den i) = ln den + pi/2 i", log(den_x), quat<L>{pi / 2, 0, 0, std::log(static_cast<L>(H::den))}, 2);

    // pow
    t.is("pow(nan, 0) = 1", pow(nan_x, 0), one, true);
    t.is("pow(zero, 0) = 1", pow(zero, 0), one, true);
    t.is("pow(inf, 0) = 1", pow(inf_w, 0), one, true);
    t.is("pow(q, 1) = q", pow(Q{1, -2, 3, -4}, 1), Q{1, -2, 3, -4}, true);
    t.is("pow(zero, 2) = 0", pow(zero, 2), zero);
    t.is("pow(zero, 0.5) = 0", pow(zero, T(0.5)), zero);
    t.is("pow(zero, -1) = +inf", pow(zero, -1), Q{0, 0, 0, H::inf});
    t.all_nan("pow(q, nan)", pow(Q{1, 2, 3, 4}, H::nan));
    t.all_nan("pow(nan, 2)", pow(nan_w, 2));
    t.near("pow(-4, 0.5) = 2i (as sqrt)", pow(neg4, T(0.5)), quat<L>{2, 0, 0, 0}, 2);
    t.near("pow(identity, 1e30) = 1", pow(one, T(1e30)), quat<L>{0, 0, 0, 1}, 0);
    t.that("pow(max4, 0.5) is finite", pow(max4, T(0.5)), "finite", finite(pow(max4, T(0.5))));
    t.near("pow(max4, 0.5) = sqrt(max4)", pow(max4, T(0.5)), quat<L>(sqrt(max4)), 8);

    // sqrt
    t.is("sqrt(zero) = 0", sqrt(zero), zero);
    t.is("sqrt(-zero) = 0", sqrt(nzero), zero);
    t.is("sqrt(-4) = 2i", sqrt(neg4), Q{2, 0, 0, 0});
    t.is("sqrt(-1) = i", sqrt(Q::real(-1)), Q{1, 0, 0, 0});
    t.is("sqrt(4) = 2", sqrt(Q::real(4)), Q{0, 0, 0, 2});
    t.all_nan("sqrt(nan_w)", sqrt(nan_w));
    t.all_nan("sqrt(nan_x)", sqrt(nan_x));
    t.is("sqrt(+inf) = +inf", sqrt(inf_w), Q{0, 0, 0, H::inf});
    t.is("sqrt(-inf) = inf i", sqrt(ninf_w), Q{H::inf, 0, 0, 0});
    t.is("sqrt(inf i) = inf (1 + i)", sqrt(inf_x), Q{H::inf, 0, 0, H::inf});
    if (daz_v<T>) {
        t.is(fm(daz, "sqrt(den real) = sqrt(0) = 0"), sqrt(den_w), zero);
        t.is(fm(daz, "sqrt(-den real) = sqrt(0) = 0"), sqrt(-den_w), zero);
    } else {
        t.near("sqrt(den real)", sqrt(den_w), quat<L>{0, 0, 0, std::sqrt(static_cast<L>(H::den))}, 1);
        t.near("sqrt(-den real) = sqrt(den) i", sqrt(-den_w), quat<L>{std::sqrt(static_cast<L>(H::den)), 0, 0, 0}, 1);
    }
    {
        // |q| = 2 max, angle pi/3: sqrt(2 max) (cos pi/6 + (i + j + k)/sqrt3 sin pi/6).
        const L r = std::sqrt(2.0L) * std::sqrt(static_cast<L>(H::max)), c = r / (2 * std::sqrt(3.0L));
        t.near("sqrt(max4)", sqrt(max4), quat<L>{c, c, c, r * std::sqrt(3.0L) / 2}, 2);
    }
    return t;
}

// ---------------------------------------------------------------------------------------------
// vec3.hpp, mat3.hpp, mat4.hpp.
template <class T>
table<T> vector_table() {
    using H = h<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const V zero{}, nzero{H::nz, H::nz, H::nz}, x{1, 0, 0}, v123{1, 2, 3};
    const V nan_v{H::nan, 0, 0}, inf_v{H::inf, -H::inf, 0}, inf_nan{H::inf, H::nan, 0};
    const V max3{H::max, H::max, H::max}, den34{3 * H::den, 4 * H::den, 0};

    t.is("length(zero)", length(zero), T(0));
    t.is("length(nan)", length(nan_v), H::nan);
    t.is("length(inf, -inf, 0)", length(inf_v), H::inf);
    t.is("length(inf, nan, 0)", length(inf_nan), H::nan);
    t.is("length(max3) (sqrt(3) max overflows)", length(max3), H::inf);
    t.near("length(max/2, max/2, 0)", length(V{H::max / 2, H::max / 2, 0}),
           static_cast<L>(H::max) / 2 * std::sqrt(2.0L), 1);
    t.is("length(3 den, 4 den, 0) = 5 den", length(den34), 5 * H::den);
    t.is("normalize(zero) = zero", normalize(zero), zero, true);
    t.is("normalize(-zero) = -zero", normalize(nzero), nzero, true);
    t.all_nan("normalize(nan)", normalize(nan_v));
    t.all_nan("normalize(inf, nan, 0)", normalize(inf_nan));
    t.near("normalize(inf, -inf, 0)", normalize(inf_v), vec3<L>{std::sqrt(0.5L), -std::sqrt(0.5L), 0}, 1);
    t.near("normalize(max3)", normalize(max3), vec3<L>{1 / std::sqrt(3.0L), 1 / std::sqrt(3.0L), 1 / std::sqrt(3.0L)}, 1);
    if (daz_v<T>) {  // the zero vector, returned as given (its subnormal bits may stay)
        const V n1 = normalize(den34), n2 = normalize(V{H::den, 0, 0});
        t.that(fm(daz, "normalize(3 den, 4 den, 0) = the zero vector"), n1, "reads as 0",
               reads_as_zero(n1.x) && reads_as_zero(n1.y) && reads_as_zero(n1.z));
        t.that(fm(daz, "normalize(den, 0, 0) = the zero vector"), n2, "reads as 0",
               reads_as_zero(n2.x) && reads_as_zero(n2.y) && reads_as_zero(n2.z));
    } else {
        t.near("normalize(3 den, 4 den, 0)", normalize(den34), vec3<L>{0.6L, 0.8L, 0}, 2);
        t.is("normalize(den, 0, 0)", normalize(V{H::den, 0, 0}), x);
    }
    t.is("cross(v, v) = 0 (parallel)", cross(v123, v123), zero);
    t.is("cross(v, -2v) = 0 (antiparallel)", cross(v123, T(-2) * v123), zero);
    t.is("cross(zero, v) = 0", cross(zero, v123), zero);
    t.is("dot(zero, v) = 0", dot(zero, v123), T(0));
    t.is("dot(nan, v) = nan", dot(nan_v, v123), H::nan);
    t.is("determinant(identity)", determinant(mat3<T>{}), T(1));
    t.is("transpose(identity)", transpose(mat3<T>{}).column(1), V{0, 1, 0});
    t.is("mat3 * zero", mat3<T>{} * zero, zero);
    t.is("transform_point(identity, v)", transform_point(mat4<T>{}, v123), v123);
    return t;
}

// ---------------------------------------------------------------------------------------------
// rotation.hpp.
template <class T>
table<T> rotation_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const Q zero{0, 0, 0, 0}, one{}, nan_x{H::nan, 0, 0, 1}, inf_w{0, 0, 0, H::inf}, max4{H::max, H::max, H::max, H::max};
    const Q den_q{H::den, 0, 0, 2 * H::den};
    const V vz{}, x{1, 0, 0}, v123{1, 2, 3}, nan_v{H::nan, 0, 0};
    const Q z90 = from_axis_angle(V{0, 0, 1}, hamilton::pi<T> / 2);

    t.is("from_axis_angle(zero axis, 1) = identity", from_axis_angle(vz, T(1)), one, true);
    t.is("from_axis_angle(x, 0) = identity", from_axis_angle(x, T(0)), one, true);
    t.is("from_axis_angle(x, -0) = identity", from_axis_angle(x, H::nz), one);
    t.all_nan("from_axis_angle(nan axis, 1)", from_axis_angle(nan_v, T(1)));
    t.all_nan("from_axis_angle(x, nan)", from_axis_angle(x, H::nan));
    t.all_nan("from_axis_angle(x, inf)", from_axis_angle(x, H::inf));
    if (daz_v<T>) t.is(fm(daz, "from_axis_angle(den axis, pi) = identity (zero axis)"), from_axis_angle(V{H::den, 0, 0}, hamilton::pi<T>), one);
    else t.near("from_axis_angle(den axis, pi)", from_axis_angle(V{H::den, 0, 0}, hamilton::pi<T>), quat<L>{1, 0, 0, 0}, 1);
    t.near("from_axis_angle(max axis, pi)", from_axis_angle(V{H::max, H::max, 0}, hamilton::pi<T>),
           quat<L>{std::sqrt(0.5L), std::sqrt(0.5L), 0, 0}, 1);

    t.is("rotate(identity, v) = v", rotate(one, v123), v123, true);
    t.is("rotate(q, zero) = zero", rotate(z90, vz), vz);
    t.all_nan("rotate(q, nan)", rotate(z90, V{H::nan, H::nan, H::nan}));
    t.all_nan("rotate(nan, v)", rotate(Q{H::nan, H::nan, H::nan, H::nan}, v123));
    // The fast form's intermediate 2 (u × v) stays finite for |v| <= max / 4.
    t.near("rotate(z90, (max/4, 0, 0))", rotate(z90, V{H::max / 4, 0, 0}), vec3<L>{0, static_cast<L>(H::max) / 4, 0}, 4);
    t.is("rotate(z90, (den, 0, 0)) = (0, den, 0)", rotate(z90, V{H::den, 0, 0}), V{0, H::den, 0});
    // A zero "unit" quaternion gives v back (documented: v + |q|² (R v - v)).
    t.is("rotate(zero, v) = v", rotate(zero, v123), v123);
    t.all_nan("rotate_sandwich(zero, v)", rotate_sandwich(zero, v123));
    t.near("rotate_sandwich(max4, x)", rotate_sandwich(max4, x), vec3<L>{0, 1, 0}, 8);
    if (daz_v<T>) t.all_nan(fm(daz, "rotate_sandwich(den_q, x) = NaN (zero q)"), rotate_sandwich(den_q, x));
    else t.near("rotate_sandwich(den_q, x)", rotate_sandwich(den_q, x), vec3<L>(rotate(normalize(quat<L>(den_q)), vec3<L>{1, 0, 0})), 8);
    t.is("rotate_about(q, c, c) = c", rotate_about(z90, v123, v123), v123);

    t.all_nan("to_mat3(zero)", to_mat3(zero));
    t.all_nan("to_mat3(nan)", to_mat3(nan_x));
    t.all_nan("to_mat3(inf)", to_mat3(inf_w));
    t.that("to_mat3(max4) is a rotation", to_mat3(max4), "a rotation matrix", is_rotation(to_mat3(max4)));
    if (daz_v<T>) t.all_nan(fm(daz, "to_mat3(den_q) = NaN (zero q)"), to_mat3(den_q));
    else t.that("to_mat3(den_q) is a rotation", to_mat3(den_q), "a rotation matrix", is_rotation(to_mat3(den_q)));
    t.that("to_mat3(2 z90) = to_mat3(z90)", to_mat3(z90 * T(2)), "to_mat3(z90)",
           hamilton::test::error_ulps(to_mat3(z90 * T(2)) * v123, vec3<L>(to_mat3(z90) * v123)) <= 4);
    t.all_nan("to_mat4(zero).linear()", to_mat4(zero, v123).linear());
    t.is("to_mat4(zero, t) keeps t", to_mat4(zero, v123).translation(), v123);
    return t;
}

// ---------------------------------------------------------------------------------------------
// rotation.hpp: queries and constructions (to_axis_angle, from_mat3, from_to, look_rotation,
// angle_between, same_rotation, swing_twist).
template <class T>
table<T> rotation_query_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using M = mat3<T>;
    using L = long double;
    table<T> t;
    const L pi = hamilton::pi<L>;
    const Q zero{0, 0, 0, 0}, one{}, nan_x{H::nan, 0, 0, 1}, max4{H::max, H::max, H::max, H::max};
    const V vz{}, x{1, 0, 0}, y{0, 1, 0}, nan_v{H::nan, 0, 0};

    const axis_angle<T> aa_zero = to_axis_angle(zero), aa_nan = to_axis_angle(nan_x), aa_neg = to_axis_angle(Q::real(-2));
    t.is("to_axis_angle(zero).angle = 0", aa_zero.angle, T(0));
    t.is("to_axis_angle(zero).axis = +x", aa_zero.axis, x);
    t.is("to_axis_angle(-2).angle = 0", aa_neg.angle, T(0));
    t.is("to_axis_angle(nan).angle", aa_nan.angle, H::nan);
    t.all_nan("to_axis_angle(nan).axis", aa_nan.axis);
    t.near("to_axis_angle(max4).angle = 2 pi / 3 (the scale cancels)", to_axis_angle(max4).angle, 2 * pi / 3, 2);
    if (daz_v<T>) t.is(fm(daz, "to_axis_angle(den i).angle = 0 (zero q)"), to_axis_angle(Q{H::den, 0, 0, 0}).angle, T(0));
    else t.near("to_axis_angle(den i).angle = pi", to_axis_angle(Q{H::den, 0, 0, 0}).angle, pi, 1);

    const M refl{V{-1, 0, 0}, y, V{0, 0, 1}}, zero_col{x, vz, V{0, 0, 1}};
    t.is("try_from_mat3(reflection)", try_from_mat3(refl), std::nullopt);
    t.is("try_from_mat3(zero column)", try_from_mat3(zero_col), std::nullopt);
    t.is("try_from_mat3(nan entry)", try_from_mat3(M{V{H::nan, 0, 0}, y, V{0, 0, 1}}), std::nullopt);
    t.is("try_from_mat3(inf entry)", try_from_mat3(M{V{H::inf, 0, 0}, y, V{0, 0, 1}}), std::nullopt);
    t.all_nan("from_mat3(reflection)", from_mat3(refl));
    t.all_nan("from_mat3(zero matrix)", from_mat3(M{vz, vz, vz}));
    t.exact("from_mat3(diag(max)) = identity", from_mat3(M{V{H::max, 0, 0}, V{0, H::max, 0}, V{0, 0, H::max}}), one, 1);
    if (daz_v<T>) t.all_nan(fm(daz, "from_mat3(diag(den)) = NaN (zero matrix)"), from_mat3(M{V{H::den, 0, 0}, V{0, H::den, 0}, V{0, 0, H::den}}));
    else t.is("from_mat3(diag(den)) = identity", from_mat3(M{V{H::den, 0, 0}, V{0, H::den, 0}, V{0, 0, H::den}}), one);

    t.is("from_to(zero, v) = identity", from_to(vz, x), one, true);
    t.is("from_to(u, zero) = identity", from_to(x, vz), one, true);
    t.all_nan("from_to(nan, v)", from_to(nan_v, x));
    t.exact("from_to(u, 2u) = identity (parallel)", from_to(V{1, 2, 3}, V{2, 4, 6}), one, 1);
    t.exact("from_to(x, -x) = half turn about z (x × y)", from_to(x, V{-1, 0, 0}), Q{0, 0, 1, 0}, 1);
    {
        const V u{1, 2, 3}, v = T(-3) * u;  // antiparallel, not axis-aligned
        const Q q = from_to(u, v);
        t.near("rotate(from_to(u, -3u), û) = -û (antiparallel)", rotate(q, normalize(u)), vec3<L>(normalize(vec3<L>(v))), 4);
    }
    t.near("from_to(max, max) = 60 degrees about (1, -1, 1)/sqrt3",
           from_to(V{H::max, H::max, 0}, V{0, H::max, H::max}),
           quat<L>{0.5L / std::sqrt(3.0L), -0.5L / std::sqrt(3.0L), 0.5L / std::sqrt(3.0L), std::sqrt(3.0L) / 2}, 4);
    if (daz_v<T>)
        t.is(fm(daz, "from_to(den x, den y) = identity (zero vectors)"), from_to(V{H::den, 0, 0}, V{0, H::den, 0}), one);
    else
        t.near("from_to(den x, den y) = 90 degrees about z", from_to(V{H::den, 0, 0}, V{0, H::den, 0}),
               quat<L>{0, 0, std::sqrt(0.5L), std::sqrt(0.5L)}, 2);

    t.is("look_rotation(zero forward) = identity", look_rotation(vz, y, look_axis::minus_z), one, true);
    t.all_nan("look_rotation(nan, up)", look_rotation(nan_v, y, look_axis::minus_z));
    {
        const Q q = look_rotation(V{0, 2, 0}, y, look_axis::minus_z);  // forward parallel to up
        t.that("look_rotation(forward parallel to up) = from_to(-z, forward), w >= 0", q, "from_to(-z, +y)",
               q.w >= T(0) && test::error_ulps(rotate(q, V{0, 0, -1}), vec3<L>{0, 1, 0}) <= 4);
        const Q r = look_rotation(V{0, 0, 1}, vz, look_axis::minus_z);  // zero up
        t.that("look_rotation(+z, zero up) = from_to(-z, +z), w >= 0", r, "a half turn with w >= 0",
               r.w >= T(0) && test::error_ulps(rotate(r, V{0, 0, -1}), vec3<L>{0, 0, 1}) <= 4);
    }

    const Q a = normalize(Q{1, 2, 3, 4});
    t.is("angle_between(a, -a) = 0", angle_between(a, -a), T(0));
    t.is("angle_between(a, nan)", angle_between(a, nan_x), H::nan);
    t.that("same_rotation(a, -a, 0)", a, "true", same_rotation(a, -a, T(0)));
    t.that("same_rotation(a, nan, 1)", nan_x, "false", !same_rotation(a, nan_x, T(1)));
    t.that("same_rotation(nan, nan, inf)", nan_x, "false", !same_rotation(nan_x, nan_x, H::inf));

    const swing_twist_parts<T> st_zero = swing_twist(a, vz), st_perp = swing_twist(Q{1, 0, 0, 0}, V{0, 0, 1}),
                               st_nan = swing_twist(nan_x, x);
    t.is("swing_twist(q, zero axis).twist = identity", st_zero.twist, one, true);
    t.is("swing_twist(q, zero axis).swing = q", st_zero.swing, a, true);
    t.is("swing_twist(half turn about x, z).twist = identity", st_perp.twist, one, true);
    t.is("swing_twist(half turn about x, z).swing = q", st_perp.swing, Q{1, 0, 0, 0});
    t.all_nan("swing_twist(nan, x).swing", st_nan.swing);
    t.all_nan("swing_twist(nan, x).twist", st_nan.twist);
    return t;
}

// ---------------------------------------------------------------------------------------------
// interpolation.hpp.
template <class T>
table<T> interpolation_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const Q a = normalize(Q{1, 2, 3, 4}), b = normalize(Q{-2, 1, 0, 3}), nan_x{H::nan, 0, 0, 1}, one{};
    t.is("slerp(a, a, 0.3) = a", slerp(a, a, T(0.3)), a, true);
    t.is("slerp(a, -a, 0.3) = a (shortest arc: the same rotation)", slerp(a, -a, T(0.3)), a, true);
    t.is("slerp(a, b, 0) = a", slerp(a, b, T(0)), a, true);
    t.all_nan("slerp(a, nan, 0.5)", slerp(a, nan_x, T(0.5)));
    t.all_nan("slerp(a, a, nan)", slerp(a, a, H::nan));
    t.all_nan("slerp(a, b, nan)", slerp(a, b, H::nan));
    {
        // b = -a exactly: the documented full turn a (cos pi t + k sin pi t).
        const L h = 0.5L * hamilton::pi<L>;
        const quat<L> al(a);
        t.near("slerp_no_flip(a, -a, 0.5) = a k", slerp_no_flip(a, -a, T(0.5)),
               al * quat<L>{0, 0, std::sin(h), std::cos(h)}, 2);
    }
    t.is("nlerp_no_flip(a, -a, 0.5) = identity (zero blend)", nlerp_no_flip(a, -a, T(0.5)), one, true);
    t.all_nan("nlerp(a, nan, 0.5)", nlerp(a, nan_x, T(0.5)));
    t.all_nan("squad(a, nan, a, a, 0.5)", squad(a, nan_x, a, a, T(0.5)));
    t.is("squad(a, b, sa, sb, 0) = a", squad(a, b, squad_tangent(a, a, b), squad_tangent(a, b, b), T(0)), a);
    t.near("squad_tangent(a, a, a) = a", squad_tangent(a, a, a), quat<L>(a), 4);
    t.all_nan("squad_tangent(a, nan, a)", squad_tangent(a, nan_x, a));
    t.near("integrate_world_angular_velocity(a, 0, 1) = a", integrate_world_angular_velocity(a, V{}, T(1)), quat<L>(a), 2);
    t.near("integrate_local_angular_velocity(a, w, 0) = a", integrate_local_angular_velocity(a, V{1, 2, 3}, T(0)), quat<L>(a), 2);
    t.all_nan("integrate_world_angular_velocity(a, nan, 1)", integrate_world_angular_velocity(a, V{H::nan, 0, 0}, T(1)));
    return t;
}

// ---------------------------------------------------------------------------------------------
// euler.hpp.
template <class T>
table<T> euler_table() {
    using H = h<T>;
    using Q = quat<T>;
    using L = long double;
    using E = euler_angles<T>;
    table<T> t;
    const Q zero{0, 0, 0, 0}, one{}, nan_x{H::nan, 0, 0, 1}, inf_w{0, 0, 0, H::inf}, max4{H::max, H::max, H::max, H::max};
    for (const Q& q : {zero, nan_x, inf_w}) {
        const euler_result<T> r = to_euler(q, euler_order::zyx, euler_frame::intrinsic);
        t.that("to_euler(zero, inf or nan): NaN angles, no lock", quat<T>(r.angles.a0, r.angles.a1, r.angles.a2, T(0)),
               "NaN angles, gimbal_lock false",
               hamilton::test::is_nan(r.angles.a0) && hamilton::test::is_nan(r.angles.a1) && hamilton::test::is_nan(r.angles.a2) && !r.gimbal_lock);
    }
    const euler_result<T> id = to_euler(one, euler_order::zxz, euler_frame::intrinsic);
    t.that("to_euler(identity, zxz): lock at a1 = 0", quat<T>(id.angles.a0, id.angles.a1, id.angles.a2, T(0)),
           "(0, 0, 0), gimbal_lock", id.gimbal_lock && id.angles.a0 == T(0) && id.angles.a1 == T(0) && id.angles.a2 == T(0));
    {
        // Any non-zero magnitude: max4 has the angles of normalize(max4).
        const euler_result<T> big = to_euler(max4, euler_order::xyz, euler_frame::intrinsic);
        const euler_result<T> unit = to_euler(normalize(max4), euler_order::xyz, euler_frame::intrinsic);
        t.near("to_euler(max4).a0 = to_euler(normalize(max4)).a0", big.angles.a0, unit.angles.a0, 2);
        t.near("to_euler(max4).a1 = to_euler(normalize(max4)).a1", big.angles.a1, unit.angles.a1, 2);
        const Q q = normalize(Q{1, 2, 3, 4});
        const euler_result<T> p = to_euler(q, euler_order::yxz, euler_frame::extrinsic),
                              m = to_euler(-q, euler_order::yxz, euler_frame::extrinsic);
        // The same angles to rounding (a few ulps: atan2 of negated arguments rounds differently).
        const T tol = 8 * test::eps<T>;
        t.that("to_euler(-q) = to_euler(q) to rounding", q, "the same angles within 8 eps",
               std::fabs(p.angles.a0 - m.angles.a0) <= tol && std::fabs(p.angles.a1 - m.angles.a1) <= tol &&
                   std::fabs(p.angles.a2 - m.angles.a2) <= tol);
    }
    {
        const euler_result<T> c = to_euler_closest(nan_x, euler_order::zyx, euler_frame::intrinsic, E{1, 2, 3});
        t.that("to_euler_closest(nan, ...): NaN angles", Q(c.angles.a0, c.angles.a1, c.angles.a2, T(0)), "NaN angles",
               hamilton::test::is_nan(c.angles.a0) && hamilton::test::is_nan(c.angles.a1) && hamilton::test::is_nan(c.angles.a2));
        const yaw_pitch_roll<T> y = to_yaw_pitch_roll(Q{0, 0, 0, 0});
        t.that("to_yaw_pitch_roll(zero): NaN angles", Q(y.yaw, y.pitch, y.roll, T(0)), "NaN angles",
               hamilton::test::is_nan(y.yaw) && hamilton::test::is_nan(y.pitch) && hamilton::test::is_nan(y.roll));
    }
    t.all_nan("from_unity_euler_deg(nan)", from_unity_euler_deg(vec3<T>{H::nan, 0, 0}));
    t.all_nan("to_unity_euler_deg(zero)", to_unity_euler_deg(zero));
    t.all_nan("from_blender_euler(nan)", from_blender_euler(vec3<T>{0, H::nan, 0}));
    t.all_nan("to_blender_euler(nan)", to_blender_euler(nan_x));
    t.all_nan("from_unreal_rotator(nan)", from_unreal_rotator(unreal_rotator<T>{0, 0, H::nan}));
    {
        const unreal_rotator<T> u = to_unreal_rotator(inf_w);
        t.that("to_unreal_rotator(inf): NaN angles", Q(u.pitch, u.yaw, u.roll, T(0)), "NaN angles",
               hamilton::test::is_nan(u.pitch) && hamilton::test::is_nan(u.yaw) && hamilton::test::is_nan(u.roll));
    }
    t.all_nan("from_euler(nan, 0, 0)", from_euler(E{H::nan, 0, 0}, euler_order::xyz, euler_frame::intrinsic));
    t.all_nan("from_euler(inf, 0, 0)", from_euler(E{H::inf, 0, 0}, euler_order::xyz, euler_frame::intrinsic));
    t.is("from_euler(0, 0, 0) = identity", from_euler(E{}, euler_order::zyx, euler_frame::extrinsic), one);
    t.near("from_euler(-0, pi/2, 0) at lock", from_euler(E{H::nz, hamilton::pi<T> / 2, 0}, euler_order::xyz, euler_frame::intrinsic),
           quat<L>{0, std::sqrt(0.5L), 0, std::sqrt(0.5L)}, 2);
    return t;
}

// ---------------------------------------------------------------------------------------------
// frames.hpp, batch.hpp, io.hpp.
template <class T>
table<T> frames_batch_io_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const Q z90 = from_axis_angle(V{0, 0, 1}, hamilton::pi<T> / 2);
    // Coordinate conversions only permute and negate: hostile values pass through exactly.
    const V odd{H::nz, H::inf, H::den};
    const V c = convert(convert(odd, coordinate_systems::unity, coordinate_systems::opengl), coordinate_systems::opengl, coordinate_systems::unity);
    t.is("convert round trip of (-0, inf, den) is exact", c, odd, true);
    t.that("convert(nan) is NaN", convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender), "one NaN component",
           hamilton::test::is_nan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).x) ||
               hamilton::test::is_nan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).y) ||
               hamilton::test::is_nan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).z));

    {
        // Quaternions convert exactly too: (w, det(M) M v), so -0, inf and NaN keep their places.
        const Q q{H::nz, H::inf, H::den, T(0.5)};
        const Q back = convert(convert(q, coordinate_systems::unreal, coordinate_systems::gltf),
                               coordinate_systems::gltf, coordinate_systems::unreal);
        t.is("convert(quat) round trip of (-0, inf, den, 0.5) is exact", back, q, true);
        const coordinate_system bad{signed_axis::pos_x, signed_axis::neg_x, signed_axis::pos_z};
        t.that("is_valid(right and up on one axis) is false", q, "false", !is_valid(bad));
        t.that("orientation_sign(invalid) is 0", q, "0", orientation_sign(bad) == 0);
    }
    {
        // Axial vectors flip with the handedness, exactly; hostile components keep their magnitude.
        const V w{H::nz, H::inf, H::den};
        const V a = convert_axial(w, coordinate_systems::unity, coordinate_systems::blender);
        const V back = convert_axial(a, coordinate_systems::blender, coordinate_systems::unity);
        t.is("convert_axial round trip of (-0, inf, den) is exact", back, w, true);
    }
    // io: to_chars into a buffer that is too small reports it and claims nothing written.
    {
        char small[4];
        const std::to_chars_result r = to_chars(small, small + sizeof small, Q{H::max, 1, 2, 3});
        t.that("to_chars(4-char buffer) = value_too_large", Q{H::max, 1, 2, 3}, "errc::value_too_large, ptr = last",
               r.ec == std::errc::value_too_large && r.ptr == small + sizeof small);
        std::istringstream in("1 + 2i + 2i");
        Q q{1, 2, 3, 4};
        in >> q;
        t.is("operator>> reject leaves q unchanged", q, Q{1, 2, 3, 4}, true);
        t.that("operator>> reject sets failbit", q, "failbit", in.fail());
    }
    // batch: zero points is a no-op; zero q gives NaN (to_mat3); hostile points follow rotate.
    V in[3] = {V{1, 0, 0}, V{H::den, 0, 0}, V{H::max / 4, 0, 0}}, out[3] = {V{7, 7, 7}, V{7, 7, 7}, V{7, 7, 7}};
    rotate(z90, in, out, 0);
    t.is("batch rotate(q, in, out, 0) writes nothing", out[0], V{7, 7, 7}, true);
    rotate(z90, in, out, 3);
    t.near("batch rotate(z90, x)", out[0], vec3<L>{0, 1, 0}, 4);
    t.near("batch rotate(z90, (max/4, 0, 0))", out[2], vec3<L>{0, static_cast<L>(H::max) / 4, 0}, 4);
    rotate(Q{0, 0, 0, 0}, in, out, 3);
    t.all_nan("batch rotate(zero q, x)", out[0]);
    {
        const Q qs[2] = {Q{H::nan, 0, 0, 1}, z90};
        rotate(qs, in, out, 2);
        t.all_nan("batch rotate(pairs: nan q, x)", out[0]);
        t.near("batch rotate(pairs: z90, den x) = den y", out[1], vec3<L>{0, static_cast<L>(H::den), 0}, 1);
        T ix[1] = {1}, iy[1] = {0}, iz[1] = {0}, ox[1], oy[1], oz[1];
        rotate(Q{0, 0, 0, 0}, ix, iy, iz, ox, oy, oz, 1);
        t.all_nan("batch rotate(SoA: zero q, x)", V{ox[0], oy[0], oz[0]});
    }

    // io: hostile values survive to_string and back; out-of-range text is an error, not a value.
    for (const Q& q : {Q{H::nz, H::nz, H::nz, H::nz}, Q{H::den, -H::den, H::max, -H::max},
                       Q{H::inf, -H::inf, H::min, 0}, Q{H::nan, 0, 0, 1}}) {
        const parse_result<T> r = from_string<T>(to_string(q));
        const bool ok = r.value && same(r.value->x, q.x) && same(r.value->y, q.y) && same(r.value->z, q.z) &&
                        same(r.value->w, q.w);
        t.that("from_string(to_string(q)) == q (signs and NaN kept)", q, "the same quaternion", ok);
    }
    const parse_result<T> over = from_string<T>("1e99999");
    t.that("from_string(\"1e99999\") = out_of_range", Q{}, "out_of_range at 0",
           !over.value && over.ec == parse_errc::out_of_range && over.offset == 0);
    Q keep{1, 2, 3, 4};
    const std::string_view repeated = "2i + 3i";
    const from_chars_result fr = from_chars(repeated.data(), repeated.data() + repeated.size(), keep);
    t.is("from_chars reject leaves the destination unchanged", keep, Q{1, 2, 3, 4}, true);
    t.that("from_chars(\"2i + 3i\") = repeated_unit", keep, "repeated_unit", fr.ec == parse_errc::repeated_unit);
    return t;
}

}  // namespace

TEMPLATE_TEST_CASE("hostile values: quat.hpp", "[hostile][quat]", HAMILTON_ALL_REAL_TYPES) {
    check(quat_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: functions.hpp", "[hostile][functions]", HAMILTON_ALL_REAL_TYPES) {
    check(functions_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: vec3.hpp, mat3.hpp, mat4.hpp", "[hostile][vec3]", HAMILTON_ALL_REAL_TYPES) {
    check(vector_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: rotation.hpp", "[hostile][rotation]", HAMILTON_ALL_REAL_TYPES) {
    check(rotation_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: rotation.hpp queries", "[hostile][rotation]", HAMILTON_ALL_REAL_TYPES) {
    check(rotation_query_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: interpolation.hpp", "[hostile][interpolation]", HAMILTON_ALL_REAL_TYPES) {
    check(interpolation_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: euler.hpp", "[hostile][euler]", HAMILTON_ALL_REAL_TYPES) {
    check(euler_table<TestType>());
}
TEMPLATE_TEST_CASE("hostile values: frames.hpp, batch.hpp, io.hpp", "[hostile][frames][batch][io]", HAMILTON_ALL_REAL_TYPES) {
    check(frames_batch_io_table<TestType>());
}

// ---------------------------------------------------------------------------------------------
// dualquat.hpp: NaN, infinity, zero and non-unit parts, huge translations, degenerate blends.
namespace {

template <class T>
bool all_nan_dq(const dualquat<T>& d) {
    return hamilton::test::all_nan(d.real) && hamilton::test::all_nan(d.dual);
}

template <class T>
table<T> dualquat_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using D = dualquat<T>;
    using L = long double;
    table<T> t;
    const Q zero{0, 0, 0, 0}, nan_x{H::nan, 0, 0, 1}, inf_w{0, 0, 0, H::inf};
    const Q z90 = from_axis_angle(V{0, 0, 1}, detail::pi<T> / 2);
    const D id, nan_real{nan_x, zero}, nan_dual{Q{}, Q{0, H::nan, 0, 0}}, zero_real{zero, Q{1, 2, 3, 4}};
    const D m = from_rotation_translation(z90, V{1, 2, 3});

    // Construction: q is normalized inside; a zero q gives the pure translation; NaN propagates.
    t.is("from_rotation_translation(3 z90, t).real = z90", from_rotation_translation(z90 * T(3), V{1, 2, 3}).real, normalize(z90 * T(3)));
    t.is("from_rotation_translation(zero, t).real = 1", from_rotation_translation(zero, V{1, 2, 3}).real, Q{});
    t.is("from_rotation_translation(zero, t).dual = (t/2, 0)", from_rotation_translation(zero, V{2, 4, 6}).dual, Q{1, 2, 3, 0});
    t.all_nan("from_rotation_translation(nan q, t).real", from_rotation_translation(nan_x, V{1, 2, 3}).real);
    t.all_nan("from_rotation_translation(q, nan t).dual", from_rotation_translation(z90, V{H::nan, 0, 0}).dual);
    // Parts: translation needs a non-zero finite real part.
    t.all_nan("translation(zero real)", translation(zero_real));
    t.all_nan("translation(inf real)", translation(D{inf_w, zero}));
    t.all_nan("translation(nan real)", translation(nan_real));
    t.near("translation(2 m) = translation(m)", translation(m * T(2)), vec3<L>{1, 2, 3}, 4);
    if (daz_v<T>) t.all_nan(fm(daz, "translation(m scaled by min) = NaN (the real part's subnormal products are 0)"), translation(m * H::min));
    else t.near("translation(m scaled by min)", translation(m * H::min), vec3<L>{1, 2, 3}, 4);
    t.is("rotation(zero real) = 1", rotation(zero_real), Q{});
    // Huge translations: no overflow up to max / 8.
    const V huge{H::max / 8, 0, 0};
    t.is("translation(from_translation(max/8 x))", translation(from_translation(huge)), huge);
    t.near("transform_point(z90 then max/8 x, x)", transform_point(from_rotation_translation(z90, huge), V{1, 0, 0}),
           vec3<L>{(L)H::max / 8, 1, 0}, 4);
    t.that("is_unit(z90 then max/8 x)", from_rotation_translation(z90, huge).real, "true",
           is_unit(from_rotation_translation(z90, huge)));
    // normalize: identity for a zero real part, NaN for NaN, direction for an infinite real part.
    t.that("normalize(zero real) = identity", zero_real.real, "identity", normalize(zero_real) == id);
    t.that("normalize(nan real) = all NaN", nan_x, "all NaN", all_nan_dq(normalize(nan_real)));
    t.that("normalize(nan dual) = all NaN", nan_dual.dual, "all NaN", all_nan_dq(normalize(nan_dual)));
    t.exact("normalize(inf w, dual 1234).real = 1", normalize(D{inf_w, Q{1, 2, 3, 4}}).real, Q{}, 1);
    t.is("normalize(inf w, dual 1234).dual = 0", normalize(D{inf_w, Q{1, 2, 3, 4}}).dual, zero);
    const D bad{m.real * T(1e6), m.dual * T(1e6) + m.real * T(3e5)};
    t.that("normalize(1e6 m + dual along real) is unit", bad.real, "is_unit", is_unit(normalize(bad)));
    t.near("normalize(1e6 m + dual along real) keeps the translation", translation(normalize(bad)), vec3<L>{1, 2, 3}, 16);
    const D tiny{m.real * H::min, m.dual * H::min};
    t.that("normalize(m * min) is unit", tiny.real, "is_unit", is_unit(normalize(tiny)));
    t.that("is_unit(nan) = false", nan_x, "false", !is_unit(nan_real));
    t.that("is_unit(2 m) = false", m.real, "false", !is_unit(m * T(2)));
    // inverse: NaN for a zero or NaN real part; any other real part works.
    t.all_nan("inverse(zero real).real", inverse(zero_real).real);
    t.all_nan("inverse(nan real).real", inverse(nan_real).real);
    t.near("inverse(2 m) * (2 m) = 1 (real)", (inverse(m * T(2)) * (m * T(2))).real, quat<L>{}, 8);
    // Matrices.
    t.all_nan("to_mat4(zero real) linear part", to_mat4(zero_real).linear());
    t.all_nan("to_mat4(nan real) linear part", to_mat4(nan_real).linear());
    mat4<T> mm = to_mat4(m);
    auto nullopt_for = [&](const char* call, std::size_t r, std::size_t c, T v) {
        mat4<T> x = mm;
        x(r, c) = v;
        t.that(call, Q{}, "nullopt", !try_from_mat4(x).has_value());
    };
    nullopt_for("try_from_mat4(nan entry)", 1, 2, H::nan);
    nullopt_for("try_from_mat4(inf translation)", 0, 3, H::inf);
    if (daz_v<T>) {
        mat4<T> x = mm;
        x(3, 1) = H::den;
        t.that(fm(daz, "try_from_mat4(projective row den) = m (the row reads as 0 0 0 1)"), Q{}, "a value", try_from_mat4(x).has_value());
    } else {
        nullopt_for("try_from_mat4(projective row)", 3, 1, H::den);
    }
    nullopt_for("try_from_mat4(bottom-right 0)", 3, 3, 0);
    nullopt_for("try_from_mat4(scale 2 in x)", 0, 0, mm(0, 0) * 2 + T(1));
    t.that("try_from_mat4(zero linear part)", Q{}, "nullopt", !try_from_mat4(mat4<T>(mat3<T>{V{}, V{}, V{}})).has_value());
    t.that("from_mat4(nan entry) = all NaN", Q{}, "all NaN", all_nan_dq(from_mat4(mat4<T>(mat3<T>{V{H::nan, 0, 0}, V{}, V{}}))));
    mat4<T> far = mat4<T>(mat3<T>{}, huge);
    t.that("try_from_mat4(translation max/8) works", huge, "the translation",
           try_from_mat4(far).has_value() && translation(*try_from_mat4(far)) == huge);
    // Screws.
    const screw<T> sid = to_screw(id);
    t.that("to_screw(identity) = +x, 0, 0, 0", sid.axis, "+x, 0, 0, 0",
           sid.axis == V{1, 0, 0} && sid.angle == 0 && sid.pitch == 0 && sid.moment == V{});
    const screw<T> str = to_screw(from_translation(V{0, 0, -2}));
    t.that("to_screw(translation -2z) = -z, 0, 2, 0", str.axis, "-z, 0, 2, 0",
           str.axis == V{0, 0, -1} && str.angle == 0 && str.pitch == 2 && str.moment == V{});
    t.is("to_screw(nan).angle", to_screw(nan_real).angle, H::nan);
    t.that("from_screw(zero axis) = identity", V{}, "identity", from_screw(screw<T>{V{}, T(1), T(2), V{1, 0, 0}}) == id);
    t.all_nan("from_screw(nan angle).real", from_screw(screw<T>{V{1, 0, 0}, H::nan, 0, V{}}).real);
    // sclerp: NaN propagates; zero real parts normalize to the identity; equal ends stay.
    t.that("sclerp(m, nan, 0.5) = all NaN", nan_x, "all NaN", all_nan_dq(sclerp(m, nan_real, T(0.5))));
    t.that("sclerp(m, m, nan t) = all NaN", m.real, "all NaN", all_nan_dq(sclerp(m, m, H::nan)));
    t.that("sclerp(zero real, zero real, 0.5) = identity", zero, "identity", sclerp(zero_real, zero_real, T(0.5)) == id);
    t.near("sclerp(m, m, 0.5).real = m.real", sclerp(m, m, T(0.5)).real, quat<L>(m.real), 4);
    t.near(fast_math ? fm(recip, "sclerp(1, translation max/8, 0.5): half way") : std::string("sclerp(1, translation max/8, 0.5): half way"),
           translation(sclerp(id, from_translation(huge), T(0.5))), vec3<L>{(L)H::max / 16, 0, 0}, fast_math ? 4 : 1);
    // blend: n = 0, zero and cancelling weights give the identity; NaN or infinite weights give NaN.
    const D two[2] = {m, from_translation(V{1, 0, 0})};
    const T w0[2] = {0, 0}, wc[2] = {1, -1}, wn[2] = {H::nan, 1}, wi[2] = {H::inf, 1}, wden[2] = {H::den, 0};
    t.that("blend(n = 0) = identity", m.real, "identity", blend(two, w0, 0) == id);
    t.that("blend(zero weights) = identity", m.real, "identity", blend(two, w0, 2) == id);
    const D same[2] = {m, m};
    t.that("blend(m, m; 1, -1) = identity", m.real, "identity", blend(same, wc, 2) == id);
    t.that("blend(nan weight) = all NaN", m.real, "all NaN", all_nan_dq(blend(two, wn, 2)));
    t.that("blend(inf weight) = all NaN", m.real, "all NaN", all_nan_dq(blend(two, wi, 2)));
    if (daz_v<T>) t.exact(fm(daz, "blend(m; subnormal weight) = identity (zero weights)"), blend(two, wden, 2).real, Q{}, 1);
    else t.near("blend(m; subnormal weight) = m", blend(two, wden, 2).real, quat<L>(m.real), 4);
    // skin_points: a NaN bone moves only the vertices it influences.
    const D palette[2] = {m, nan_real};
    const bone_influence<T> inf[2] = {{{0, 0, 0, 0}, {1, 0, 0, 0}}, {{1, 0, 0, 0}, {1, 0, 0, 0}}};
    const V in[2] = {V{1, 0, 0}, V{1, 0, 0}};
    V out[2];
    skin_points(palette, 2, inf, in, out, 2);
    t.near("skin_points(m bone)", out[0], vec3<L>{1, 3, 3}, 4);
    t.all_nan("skin_points(nan bone)", out[1]);
    // A bone index out of range (asserted; recorded here) reads no memory and gives an all-NaN point.
    const bone_influence<T> stray{{0, 5, 0, 0}, {T(0.5), T(0.5), 0, 0}};
    t.all_nan("skin_point(bone index 5 of 2) = all NaN", skin_point(palette, 2, stray, in[0]));
    return t;
}

}  // namespace

TEMPLATE_TEST_CASE("hostile values: dualquat.hpp", "[hostile][dualquat]", HAMILTON_ALL_REAL_TYPES) {
    check(dualquat_table<TestType>());
}

// ---------------------------------------------------------------------------------------------
// Rotation vectors, canonical (rotation.hpp); angular velocity, rotate_towards, the rotation spline
// (interpolation.hpp); average_rotation, align_vectors (estimation.hpp); try_decompose_trs
// (decompose.hpp).
#include <hamilton/decompose.hpp>
#include <hamilton/estimation.hpp>

namespace {

template <class T>
table<T> motion_estimation_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const Q a = normalize(Q{1, 2, 3, 4}), nan_x{H::nan, 0, 0, 1}, one{}, zero{0, 0, 0, 0};
    const V vnan{H::nan, 0, 0}, vinf{H::inf, 0, 0}, vzero{};

    // Rotation vectors.
    t.is("from_rotation_vector(0) = identity", from_rotation_vector(vzero), one, true);
    t.is("from_rotation_vector(-0) = identity", from_rotation_vector(V{H::nz, H::nz, H::nz}), Q{H::nz, H::nz, H::nz, 1}, true);
    t.all_nan("from_rotation_vector(nan)", from_rotation_vector(vnan));
    t.all_nan("from_rotation_vector(inf)", from_rotation_vector(vinf));
    t.near("from_rotation_vector((den, 0, 0)) = (den/2, 0, 0, 1)", from_rotation_vector(V{4 * H::den, 0, 0}),
           quat<L>{2 * static_cast<L>(H::den), 0, 0, 1}, 1);
    {
        // |v| = max: finite, a unit quaternion (the angle wraps).
        const Q q = from_rotation_vector(V{H::max, 0, 0});
        t.that("from_rotation_vector((max, 0, 0)) is unit", q, "finite, |q| = 1 within 4 eps",
               finite(q) && std::fabs(length(q) - T(1)) <= 4 * std::numeric_limits<T>::epsilon());
    }
    t.is("to_rotation_vector(identity) = 0", to_rotation_vector(one), vzero, true);
    t.is("to_rotation_vector(zero quaternion) = 0", to_rotation_vector(zero), vzero, true);
    t.is("to_rotation_vector(-identity) = 0", to_rotation_vector(-one), vzero);
    t.all_nan("to_rotation_vector(nan)", to_rotation_vector(nan_x));
    t.is("to_rotation_vector(-i) = (pi, 0, 0) (half turn: canonical sign)", to_rotation_vector(Q{-1, 0, 0, 0}),
         V{detail::pi<T>, 0, 0});
    t.near("to_rotation_vector(max4) = to_rotation_vector(normalize(max4))", to_rotation_vector(Q{H::max, H::max, H::max, H::max}),
           vec3<L>(to_rotation_vector(normalize(Q{1, 1, 1, 1}))), 4);
    if (daz_v<T>)
        t.is(fm(daz, "to_rotation_vector((den, 0, 0, 1)) = 0"), to_rotation_vector(Q{H::den, 0, 0, 1}), V{});
    else
        t.near("to_rotation_vector((den, 0, 0, 1)) = (2 den, 0, 0)", to_rotation_vector(Q{H::den, 0, 0, 1}),
               vec3<L>{2 * static_cast<L>(H::den), 0, 0}, 0.5);
    t.near("to_rotation_vector((den, 0, 0, min)) = (pi, 0, 0) (w tiny, not zero)", to_rotation_vector(Q{H::min, 0, 0, H::den}),
           vec3<L>{detail::pi<L>, 0, 0}, 2);
    t.near("to_rotation_vector((inf, 0, 0, 1)) = (pi, 0, 0) (the direction's half turn)",
           to_rotation_vector(Q{H::inf, 0, 0, 1}), vec3<L>{detail::pi<L>, 0, 0}, 1);
    t.near("to_rotation_vector((-inf, 0, 0, inf)) = (-pi/2, 0, 0)", to_rotation_vector(Q{-H::inf, 0, 0, H::inf}),
           vec3<L>{-detail::pi<L> / 2, 0, 0}, 1);

    // canonical.
    t.is("canonical(-identity) = identity", canonical(-one), one, true);
    t.is("canonical((0, -1, 0, -0)) = (-0, 1, -0, 0)", canonical(Q{0, -1, 0, H::nz}), Q{H::nz, 1, H::nz, 0}, true);
    t.is("canonical(zero) = zero", canonical(zero), zero, true);
    t.all_nan("canonical(nan)", canonical(nan_x));
    t.is("canonical((-inf, 0, 0, 0)) = (inf, -0, -0, -0)", canonical(Q{-H::inf, 0, 0, 0}), Q{H::inf, H::nz, H::nz, H::nz}, true);

    // Angular velocity.
    t.is("world_angular_velocity(a, a, 0) = 0", world_angular_velocity(a, a, T(0)), vzero, true);
    t.is("world_angular_velocity(a, b, 0) = 0 (dt = 0)", world_angular_velocity(a, one, T(0)), vzero, true);
    t.is("local_angular_velocity(a, b, -0) = 0", local_angular_velocity(a, one, H::nz), vzero, true);
    t.all_nan("world_angular_velocity(a, nan, 1)", world_angular_velocity(a, nan_x, T(1)));
    t.all_nan("local_angular_velocity(a, a, nan)", local_angular_velocity(a, a, H::nan));
    t.is("world_angular_velocity(a, b, inf) = 0", world_angular_velocity(a, one, H::inf), vzero);
    t.is("world_angular_velocity(a, -a, 1) = 0 (the same orientation)", world_angular_velocity(a, -a, T(1)), vzero);
    t.is("local_angular_velocity(a, -a, 1) = 0", local_angular_velocity(a, -a, T(1)), vzero);
    {
        const V w = world_angular_velocity(one, Q{0, 0, 1, 0}, H::den);  // a half turn in the smallest time
        if (daz_v<T>) t.is(fm(daz, "world_angular_velocity(1, k, den) = 0 (dt = 0)"), w, V{});
        else t.that("world_angular_velocity(1, k, den) overflows to inf", w, "(0, 0, +inf)", w.z == H::inf && w.x == T(0));
    }

    // rotate_towards.
    t.is("rotate_towards(a, b, inf) = b", rotate_towards(one, a, H::inf), a, true);
    t.is("rotate_towards(a, a, -1) = a", rotate_towards(a, a, T(-1)), a, true);
    t.is("rotate_towards(a, b, 0) = a (no step)", rotate_towards(one, a, T(0)), slerp(one, a, T(0)), true);
    t.all_nan("rotate_towards(a, b, nan)", rotate_towards(one, a, H::nan));
    t.all_nan("rotate_towards(nan, b, 1)", rotate_towards(nan_x, a, T(1)));
    t.near("rotate_towards(1, a, -inf) is pi from a", angle_between(rotate_towards(one, a, -H::inf), a), detail::pi<L>, 8);

    // Rotation spline.
    {
        const Q keys[3] = {one, a, Q{0, 0, 1, 0}};
        const T times[3] = {0, 1, 2}, dup[3] = {0, 1, 1};
        t.is("rotation_spline(n = 0) = identity", rotation_spline(keys, times, 0, T(0.5)), one, true);
        t.is("rotation_spline(t = -inf) = first key", rotation_spline(keys, times, 3, -H::inf), one, true);
        t.is("rotation_spline(t = +inf) = last key", rotation_spline(keys, times, 3, H::inf), keys[2], true);
        t.all_nan("rotation_spline(t = nan)", rotation_spline(keys, times, 3, H::nan));
        t.is("rotation_spline(repeated time) = the later key at it", rotation_spline(keys, dup, 3, T(1)), keys[2], true);
        const Q nk[3] = {one, nan_x, a};
        t.all_nan("rotation_spline(nan key)", rotation_spline(nk, times, 3, T(0.5)));
    }

    // average_rotation.
    {
        const Q qs[3] = {a, -a, zero};
        const T w_neg[3] = {1, -1, 1}, w_nan[3] = {1, H::nan, 1}, w_inf[3] = {1, H::inf, 1}, w_zero[3] = {0, 0, 0},
                w_max[3] = {H::max, H::max, H::max}, w_den[3] = {H::den, H::den, 0};
        t.exact("average_rotation(n = 0) = identity", average_rotation(qs, nullptr, 0), one, 1, true);
        t.exact("average_rotation(zero weights) = identity", average_rotation(qs, w_zero, 3), one, 1, true);
        t.all_nan("average_rotation(negative weight)", average_rotation(qs, w_neg, 3));
        t.all_nan("average_rotation(nan weight)", average_rotation(qs, w_nan, 3));
        t.all_nan("average_rotation(inf weight)", average_rotation(qs, w_inf, 3));
        t.near("average_rotation(a, -a, 0) = canonical(a)", average_rotation(qs, nullptr, 3), quat<L>(canonical(a)), 4);
        t.near("average_rotation(weights max) = canonical(a)", average_rotation(qs, w_max, 3), quat<L>(canonical(a)), 4);
        if (daz_v<T>) t.exact(fm(daz, "average_rotation(weights den) = identity (zero weights)"), average_rotation(qs, w_den, 3), one, 1);
        else t.near("average_rotation(weights den) = canonical(a)", average_rotation(qs, w_den, 3), quat<L>(canonical(a)), 4);
        const Q big[2] = {a * H::max, a};
        t.all_nan("average_rotation(|q| = 2 max: M overflows)", average_rotation(big, nullptr, 2));
        const Q with_nan[2] = {a, nan_x};
        t.all_nan("average_rotation(nan sample)", average_rotation(with_nan, nullptr, 2));
    }

    // align_vectors.
    {
        const V x{1, 0, 0}, y{0, 1, 0};
        const V av[2] = {x, y}, bv[2] = {y, V{-1, 0, 0}};
        const T w_neg[2] = {1, -1}, w_zero[2] = {0, 0};
        const alignment<T> r0 = align_vectors(av, bv, nullptr, 0);
        t.exact("align_vectors(n = 0) = identity", r0.rotation, one, 1, true);
        t.is("align_vectors(n = 0).rssd = 0", r0.rssd, T(0));
        t.exact("align_vectors(zero weights) = identity", align_vectors(av, bv, w_zero, 2).rotation, one, 1, true);
        t.all_nan("align_vectors(negative weight)", align_vectors(av, bv, w_neg, 2).rotation);
        t.is("align_vectors(negative weight).rssd = nan", align_vectors(av, bv, w_neg, 2).rssd, H::nan);
        const V zs[2] = {vzero, vzero};
        t.exact("align_vectors(zero vectors) = identity", align_vectors(zs, bv, nullptr, 2).rotation, one, 1, true);
        t.near("align_vectors(zero vectors).rssd = sqrt(sum |b|^2)", align_vectors(zs, bv, nullptr, 2).rssd,
               std::sqrt(2.0L), 1);
        const V nv[2] = {x, vnan}, iv[2] = {x, vinf};
        t.all_nan("align_vectors(nan vector)", align_vectors(nv, bv, nullptr, 2).rotation);
        t.all_nan("align_vectors(inf vector)", align_vectors(iv, bv, nullptr, 2).rotation);
        // x -> y and y -> -x (b to a: y -> x, -x -> y): the quarter turn about -z, exactly determined.
        t.near("align_vectors(quarter turn about -z)", align_vectors(av, bv, nullptr, 2).rotation,
               quat<L>{0, 0, -std::sqrt(0.5L), std::sqrt(0.5L)}, 8);
        const V tiny[2] = {x * (4096 * H::den), y * (4096 * H::den)}, tinyb[2] = {y * (4096 * H::den), V{-1, 0, 0} * (4096 * H::den)};
        t.exact("align_vectors(subnormal vectors: products underflow) = identity", align_vectors(tiny, tinyb, nullptr, 2).rotation, one, 1);
    }

    // try_decompose_trs.
    {
        mat4<T> m;
        // Exact in IEEE; within an ulp under fast math (recip: the column lengths).
        const double exact_ulps = fast_math ? 1 : 0;
        auto same_v = [&](const V& got, const V& want) { return test::error_ulps(got, vec3<L>(want)) <= exact_ulps; };
        auto same_q = [&](const Q& got, const Q& want) { return test::error_ulps(got, quat<L>(want)) <= exact_ulps; };
        t.that(fast_math ? fm(recip, "try_decompose_trs(identity)") : std::string("try_decompose_trs(identity)"), Q{},
               "T 0, R identity, S 1",
               try_decompose_trs(m) && same_q(try_decompose_trs(m)->rotation, one) && same_v(try_decompose_trs(m)->scale, V{1, 1, 1}));
        for (T bad : {H::nan, H::inf, -H::inf}) {
            m = mat4<T>{};
            m(0, 3) = bad;
            t.that("try_decompose_trs(non-finite translation) = nullopt", bad, "nullopt", !try_decompose_trs(m));
        }
        m = mat4<T>{};
        m(3, 3) = H::nz;
        t.that("try_decompose_trs(m33 = -0) = nullopt", m(3, 3), "nullopt", !try_decompose_trs(m));
        m = mat4<T>{};
        m(3, 0) = H::den;
        if (daz_v<T>) t.that(fm(daz, "try_decompose_trs(bottom row den 0 0 1) = a value (reads as 0 0 0 1)"), m(3, 0), "a value", try_decompose_trs(m).has_value());
        else t.that("try_decompose_trs(bottom row den 0 0 1) = nullopt", m(3, 0), "nullopt", !try_decompose_trs(m));
        m = mat4<T>{};
        m(0, 0) = m(1, 1) = m(2, 2) = H::den;
        if (daz_v<T>)
            t.that(fm(daz, "try_decompose_trs(scale den) = nullopt (zero columns)"), m(0, 0), "nullopt", !try_decompose_trs(m));
        else
            t.that("try_decompose_trs(scale den) = scale den", m(0, 0), "scale (den, den, den), R identity",
                   try_decompose_trs(m) && try_decompose_trs(m)->scale == V{H::den, H::den, H::den} &&
                       try_decompose_trs(m)->rotation == one);
        m = mat4<T>{};
        m(0, 0) = m(1, 1) = m(2, 2) = H::max;
        if (fast_math && try_decompose_trs(m))  // |column| = sqrt(max²·s²)/s: rsqrt + Newton under clang
            t.near(fm(recip, "try_decompose_trs(scale max) = scale max"), try_decompose_trs(m)->scale,
                   vec3<L>{(L)H::max, (L)H::max, (L)H::max}, 1);
        else
            t.that("try_decompose_trs(scale max) = scale max", m(0, 0), "scale (max, max, max)",
                   try_decompose_trs(m) && try_decompose_trs(m)->scale == V{H::max, H::max, H::max});
        m = mat4<T>{};
        m(0, 0) = T(0);
        t.that("try_decompose_trs(zero column) = nullopt", m(0, 0), "nullopt", !try_decompose_trs(m));
        m = mat4<T>{};
        m(0, 0) = T(-1);
        t.that(fast_math ? fm(recip, "try_decompose_trs(mirror x) = scale (-1, 1, 1), R identity")
                         : std::string("try_decompose_trs(mirror x) = scale (-1, 1, 1), R identity"),
               m(0, 0), "scale (-1, 1, 1)",
               try_decompose_trs(m) && same_v(try_decompose_trs(m)->scale, V{-1, 1, 1}) && same_q(try_decompose_trs(m)->rotation, one));
        t.that("try_decompose_trs(m, nan tolerance) = nullopt", m(0, 0), "nullopt", !try_decompose_trs(mat4<T>{}, H::nan));
    }
    return t;
}

}  // namespace

TEMPLATE_TEST_CASE("hostile values: rotation vectors, motion, estimation, decomposition", "[hostile][motion][estimation]",
                   HAMILTON_ALL_REAL_TYPES) {
    check(motion_estimation_table<TestType>());
}

// ---------------------------------------------------------------------------------------------
// Limits and hostile inputs found by the engine-builds review: each row failed before its fix.
namespace {

template <class T>
table<T> review_table() {
    using H = h<T>;
    using Q = quat<T>;
    using V = vec3<T>;
    using L = long double;
    table<T> t;
    const Q one{}, i{1, 0, 0, 0}, two = Q::real(2), half = Q::real(T(0.5)), zero{0, 0, 0, 0};
    const Q unit = normalize(Q{1, 2, 3, 4});

    // Parser: the exponent is read exactly, whatever the number of digits before it (the strtod path
    // is what long double, libc++ and Apple clang take).
    {
        const std::string big = "0." + std::string(999999, '0') + "1e10000000";  // 1e9000000
        const std::string small = "1" + std::string(1000000, '0') + "e-10000000";  // 1e-9000000
        const parse_result<T> b = from_string<T>(big), s = from_string<T>(small);
        t.that("from_string(\"0.<999999 zeros>1e10000000\") = out_of_range", Q{}, "out_of_range",
               !b.value && b.ec == parse_errc::out_of_range);
        t.that("from_string(\"1<10^6 zeros>e-10000000\") = out_of_range", Q{}, "out_of_range",
               !s.value && s.ec == parse_errc::out_of_range);
        const std::string fine = "0." + std::string(999999, '0') + "1e1000000";  // 1
        const parse_result<T> f = from_string<T>(fine);
        t.is("from_string(\"0.<999999 zeros>1e1000000\") = 1", f.value.value_or(zero), one, true);
    }

    // look_rotation: +Y goes toward up's direction for an infinite, a max-sized and a subnormal up.
    {
        const V y{0, 1, 0}, fwd{0, 0, -1};
        const Q a = look_rotation(V{1, 0, 0}, V{0, 0, H::inf}, look_axis::minus_z);
        t.near("look_rotation(x, (0, 0, inf)): +Y -> z", rotate(a, y), vec3<L>{0, 0, 1}, 4);
        const Q b = look_rotation(V{1, 0, 0}, V{0, H::max, H::max}, look_axis::minus_z);
        const L r = std::sqrt(0.5L);
        t.near("look_rotation(x, max (0, 1, 1)): +Y -> (0, 1, 1)/sqrt2", rotate(b, y), vec3<L>{0, r, r}, 4);
        const V f{T(0.6), T(0.8), 0};
        const vec3<L> fl(f), ul{1, -1, 7};
        const vec3<L> fu = fl / length(fl), perp = ul - dot(ul, fu) * fu;  // +Y goes to up's part perpendicular to forward
        const Q c = look_rotation(f, V{H::den, -H::den, 7 * H::den}, look_axis::minus_z);
        // Under fast math the subnormal up reads as zero (denormals-are-zero): the documented
        // parallel/zero-up answer, from_to(-Z, forward), which still looks along forward.
        t.near("look_rotation((0.6, 0.8, 0), den (1, -1, 7)): -Z -> forward", rotate(c, fwd), fu, 8);
        if (!daz_v<T>)
            t.near("look_rotation((0.6, 0.8, 0), den (1, -1, 7)): +Y -> up perpendicular to forward", rotate(c, y),
                   perp / length(perp), 8);
        else
            t.is(fm(daz, "look_rotation((0.6, 0.8, 0), den (1, -1, 7)) = from_to(-Z, forward)"), c,
                 look_rotation(f, V{}, look_axis::minus_z));
    }

    // pow at the limits: the magnitude is std::pow(|q|, t); the angle t phi has no limit, so the
    // direction at t = +-inf is the real axis (std::pow(-1, +-inf) = 1 does the same).
    t.is("pow(1, inf) = 1", pow(one, H::inf), one, true);
    t.is("pow(1, -inf) = 1", pow(one, -H::inf), one, true);
    t.is("pow(i, inf) = 1", pow(i, H::inf), one);
    t.is("pow(-1, -inf) = 1", pow(-one, -H::inf), one);
    t.is("pow(2, inf) = inf", pow(two, H::inf), Q::real(H::inf));
    t.is("pow(2, -inf) = 0", pow(two, -H::inf), zero);
    t.is("pow(0.5, inf) = 0", pow(half, H::inf), zero);
    t.is("pow(0.5, -inf) = inf", pow(half, -H::inf), Q::real(H::inf));
    t.is("pow(2 unit, inf) = inf", pow(unit * T(2), H::inf), Q::real(H::inf));
    t.is("pow(zero, inf) = 0", pow(zero, H::inf), zero);
    t.is("pow(zero, -inf) = inf", pow(zero, -H::inf), Q::real(H::inf));
    {
        // A unit q to a huge power: t phi overflows T; the angle is reduced first, so the result is
        // finite (its angle has no correct digits at that size, only its length). i, j and -1 have
        // length exactly 1; normalize(1, 2, 3, 4) is 1 only to rounding, so its length^max is 0 or inf.
        for (const Q& u : {i, Q{0, 1, 0, 0}, -one}) {
            const Q p = pow(u, H::max), m = pow(u, -H::max);
            t.that("pow(exactly unit q, +-max) is finite and unit", p, "finite, |q| = 1 to 4 ulps",
                   finite(p) && finite(m) && std::fabs(static_cast<L>(length(p)) - 1) <= 4 * static_cast<L>(std::numeric_limits<T>::epsilon()) &&
                       std::fabs(static_cast<L>(length(m)) - 1) <= 4 * static_cast<L>(std::numeric_limits<T>::epsilon()));
        }
        const Q p = pow(unit, H::max);
        t.that("pow(normalize(1, 2, 3, 4), max) has no NaN", p, "no NaN component",
               !hamilton::test::is_nan(p.x) && !hamilton::test::is_nan(p.y) && !hamilton::test::is_nan(p.z) && !hamilton::test::is_nan(p.w));
    }

    // The integrators: finite for finite input, whatever the size of omega dt; dt = 0 is q.
    {
        const V huge{H::max, H::max / 2, 0};
        for (const Q& r : {integrate_world_angular_velocity(unit, huge, T(1)),
                           integrate_local_angular_velocity(unit, huge, T(1)),
                           integrate_world_angular_velocity(unit, V{0, 0, T(1e30)}, T(1e30)),
                           integrate_local_angular_velocity(unit, V{H::max, 0, 0}, H::max)})
            t.that("integrate_*_angular_velocity(huge omega dt) is finite and unit", r, "finite, unit",
                   finite(r) && std::fabs(static_cast<L>(length(r)) - 1) <= 4 * static_cast<L>(std::numeric_limits<T>::epsilon()));
        t.is("integrate_world_angular_velocity(q, (inf, 0, 0), 0) = normalize(q)", integrate_world_angular_velocity(unit, V{H::inf, 0, 0}, T(0)), normalize(unit));
        t.is("integrate_local_angular_velocity(q, (inf, 0, 0), 0) = normalize(q)", integrate_local_angular_velocity(unit, V{H::inf, 0, 0}, T(0)), normalize(unit));
        t.is("integrate_world_angular_velocity(q, (1, 2, 3), 0) = normalize(q)", integrate_world_angular_velocity(unit, V{1, 2, 3}, T(0)), normalize(unit));
    }

    // squad_tangent with a zero key: tests/test_assertions.cpp (a zero cur breaks its unit precondition).

    // to_euler_closest with a NaN reference: no nearest triple exists; the principal to_euler.
    {
        const euler_angles<T> nan_ref{H::nan, 0, 0};
        for (euler_order o : {euler_order::zyx, euler_order::zxz}) {
            const euler_result<T> c = to_euler_closest(unit, o, euler_frame::intrinsic, nan_ref);
            const euler_result<T> p = to_euler(unit, o, euler_frame::intrinsic);
            t.that("to_euler_closest(q, NaN reference) = to_euler(q)", unit, "to_euler(q)",
                   same(c.angles.a0, p.angles.a0) && same(c.angles.a1, p.angles.a1) &&
                       same(c.angles.a2, p.angles.a2) && c.gimbal_lock == p.gimbal_lock);
        }
    }
    return t;
}

}  // namespace

TEMPLATE_TEST_CASE("hostile values: limits found by review", "[hostile][review]", HAMILTON_ALL_REAL_TYPES) {
    check(review_table<TestType>());
}
