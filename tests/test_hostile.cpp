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

/// The hostile values of one type.
template <class T>
struct h {
    static constexpr T inf = std::numeric_limits<T>::infinity();
    static constexpr T nan = std::numeric_limits<T>::quiet_NaN();
    static constexpr T max = std::numeric_limits<T>::max();
    static constexpr T min = std::numeric_limits<T>::min();          // smallest normal
    static constexpr T den = std::numeric_limits<T>::denorm_min();   // smallest subnormal
    static constexpr T nz = -T(0);
};

/// Same value, bit for bit up to NaN payloads: signed zeros differ, NaN equals NaN.
template <class T>
bool same(T a, T b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return a == b && std::signbit(a) == std::signbit(b);
}
/// Same value, with -0 == +0 (where a header documents a zero but not its sign).
template <class T>
bool equal(T a, T b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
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

/// One row: the call, what it returned, what is documented, and whether they agree.
struct row {
    std::string call, got, want;
    bool ok;
};

template <class T>
struct table {
    std::vector<row> rows;

    // Exact results (signed zeros compared unless `signs` is false).
    void is(const char* call, T got, T want, bool signs = true) {
        rows.push_back({call, show(got), show(want), signs ? same(got, want) : equal(got, want)});
    }
    void is(const char* call, const quat<T>& got, const quat<T>& want, bool signs = false) {
        auto eq = [&](T a, T b) { return signs ? same(a, b) : equal(a, b); };
        rows.push_back({call, show(got), show(want),
                        eq(got.x, want.x) && eq(got.y, want.y) && eq(got.z, want.z) && eq(got.w, want.w)});
    }
    void is(const char* call, const vec3<T>& got, const vec3<T>& want, bool signs = false) {
        auto eq = [&](T a, T b) { return signs ? same(a, b) : equal(a, b); };
        rows.push_back({call, show(got), show(want), eq(got.x, want.x) && eq(got.y, want.y) && eq(got.z, want.z)});
    }
    void is(const char* call, const std::optional<quat<T>>& got, const std::optional<quat<T>>& want) {
        const bool ok = got.has_value() == want.has_value() &&
                        (!got || (equal(got->x, want->x) && equal(got->y, want->y) &&
                                  equal(got->z, want->z) && equal(got->w, want->w)));
        rows.push_back({call, show(got), show(want), ok});
    }
    // Within `ulps` of a long double reference, in ulps of the reference's magnitude.
    void near(const char* call, const quat<T>& got, const quat<long double>& want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    void near(const char* call, const vec3<T>& got, const vec3<long double>& want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    void near(const char* call, T got, long double want, double ulps) {
        const double e = hamilton::test::error_ulps(got, want);
        rows.push_back({call, show(got), show(want) + " within " + show(ulps) + " ulps", e <= ulps});
    }
    void all_nan(const char* call, const quat<T>& got) {
        rows.push_back({call, show(got), "all NaN",
                        std::isnan(got.x) && std::isnan(got.y) && std::isnan(got.z) && std::isnan(got.w)});
    }
    void all_nan(const char* call, const vec3<T>& got) {
        rows.push_back({call, show(got), "all NaN", std::isnan(got.x) && std::isnan(got.y) && std::isnan(got.z)});
    }
    void all_nan(const char* call, const mat3<T>& got) {
        bool ok = true;
        for (T e : got.data) ok = ok && std::isnan(e);
        rows.push_back({call, show(got), "all NaN", ok});
    }
    template <class V>
    void that(const char* call, const V& got, const char* want, bool ok) {
        rows.push_back({call, show(got), want, ok});
    }
};

template <class T>
bool finite(const quat<T>& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
template <class T>
bool finite(const vec3<T>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
template <class T>
bool finite(const mat3<T>& m) {
    for (T e : m.data)
        if (!std::isfinite(e)) return false;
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
    t.is("normalize(inf_x)", normalize(inf_x), Q{1, 0, 0, 0});
    t.near("normalize(inf, -inf, 0, 1)", normalize(inf_mix), quat<L>{std::sqrt(0.5L), -std::sqrt(0.5L), 0, 0}, 1);
    t.near("normalize(max4)", normalize(max4), quat<L>{0.5L, 0.5L, 0.5L, 0.5L}, 1);
    t.near("normalize(3 den, 4 den, 0, 0)", normalize(den34), quat<L>{0.6L, 0.8L, 0, 0}, 2);
    t.is("normalize(min, 0, 0, 0)", normalize(min_x), Q{1, 0, 0, 0});
    t.is("try_normalize(zero)", try_normalize(zero), std::nullopt);
    t.is("try_normalize(nan_x)", try_normalize(nan_x), std::nullopt);
    t.is("try_normalize(inf_x)", try_normalize(inf_x), Q{1, 0, 0, 0});
    t.is("try_normalize(min, 0, 0, 0)", try_normalize(min_x), Q{1, 0, 0, 0});

    // inverse: zero and NaN -> NaN (try_: nullopt); infinite -> zero; no spurious over/underflow.
    t.all_nan("inverse(zero)", inverse(zero));
    t.all_nan("inverse(-zero)", inverse(nzero));
    t.all_nan("inverse(nan_x)", inverse(nan_x));
    t.is("inverse(inf_w)", inverse(inf_w), zero);
    t.is("inverse(inf_mix)", inverse(inf_mix), zero);
    t.is("inverse(min, 0, 0, 0) = -1/min i", inverse(min_x), Q{-1 / H::min, 0, 0, 0});
    t.is("inverse(max real) = 1/max, not 0", inverse(Q::real(H::max)), Q::real(1 / H::max));
    t.near("inverse(max/2 x4)", inverse(half_max4),
           quat<L>{-0.5L / H::max, -0.5L / H::max, -0.5L / H::max, 0.5L / H::max}, 2);
    t.is("try_inverse(zero)", try_inverse(zero), std::nullopt);
    t.is("try_inverse(nan_w)", try_inverse(nan_w), std::nullopt);
    t.is("try_inverse(inf_x)", try_inverse(inf_x), zero);
    t.is("inverse(identity)", inverse(one), Q{H::nz, H::nz, H::nz, 1}, true);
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
    t.near("log(-inf) = inf + pi i", log(ninf_w) - Q{0, 0, 0, H::inf}, quat<L>{pi, 0, 0, 0}, 1);
    t.near("log(max4) is finite: ln(2 max) + pi/3 (i+j+k)/sqrt3", log(max4),
           quat<L>{pi / 3 / std::sqrt(3.0L), pi / 3 / std::sqrt(3.0L), pi / 3 / std::sqrt(3.0L),
                   std::log(2.0L) + std::log(static_cast<L>(H::max))},
           2);
    t.near("log(den i) = ln den + pi/2 i", log(den_x), quat<L>{pi / 2, 0, 0, std::log(static_cast<L>(H::den))}, 2);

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
    t.near("sqrt(den real)", sqrt(den_w), quat<L>{0, 0, 0, std::sqrt(static_cast<L>(H::den))}, 1);
    t.near("sqrt(-den real) = sqrt(den) i", sqrt(-den_w), quat<L>{std::sqrt(static_cast<L>(H::den)), 0, 0, 0}, 1);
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
    t.near("normalize(3 den, 4 den, 0)", normalize(den34), vec3<L>{0.6L, 0.8L, 0}, 2);
    t.is("normalize(den, 0, 0)", normalize(V{H::den, 0, 0}), x);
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
    t.near("from_axis_angle(den axis, pi)", from_axis_angle(V{H::den, 0, 0}, hamilton::pi<T>), quat<L>{1, 0, 0, 0}, 1);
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
    t.near("rotate_sandwich(den_q, x)", rotate_sandwich(den_q, x), vec3<L>(rotate(normalize(quat<L>(den_q)), vec3<L>{1, 0, 0})), 8);
    t.is("rotate_about(q, c, c) = c", rotate_about(z90, v123, v123), v123);

    t.all_nan("to_mat3(zero)", to_mat3(zero));
    t.all_nan("to_mat3(nan)", to_mat3(nan_x));
    t.all_nan("to_mat3(inf)", to_mat3(inf_w));
    t.that("to_mat3(max4) is a rotation", to_mat3(max4), "a rotation matrix", is_rotation(to_mat3(max4)));
    t.that("to_mat3(den_q) is a rotation", to_mat3(den_q), "a rotation matrix", is_rotation(to_mat3(den_q)));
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
    t.near("to_axis_angle(den i).angle = pi", to_axis_angle(Q{H::den, 0, 0, 0}).angle, pi, 1);

    const M refl{V{-1, 0, 0}, y, V{0, 0, 1}}, zero_col{x, vz, V{0, 0, 1}};
    t.is("try_from_mat3(reflection)", try_from_mat3(refl), std::nullopt);
    t.is("try_from_mat3(zero column)", try_from_mat3(zero_col), std::nullopt);
    t.is("try_from_mat3(nan entry)", try_from_mat3(M{V{H::nan, 0, 0}, y, V{0, 0, 1}}), std::nullopt);
    t.is("try_from_mat3(inf entry)", try_from_mat3(M{V{H::inf, 0, 0}, y, V{0, 0, 1}}), std::nullopt);
    t.all_nan("from_mat3(reflection)", from_mat3(refl));
    t.all_nan("from_mat3(zero matrix)", from_mat3(M{vz, vz, vz}));
    t.is("from_mat3(diag(max)) = identity", from_mat3(M{V{H::max, 0, 0}, V{0, H::max, 0}, V{0, 0, H::max}}), one);
    t.is("from_mat3(diag(den)) = identity", from_mat3(M{V{H::den, 0, 0}, V{0, H::den, 0}, V{0, 0, H::den}}), one);

    t.is("from_to(zero, v) = identity", from_to(vz, x), one, true);
    t.is("from_to(u, zero) = identity", from_to(x, vz), one, true);
    t.all_nan("from_to(nan, v)", from_to(nan_v, x));
    t.is("from_to(u, 2u) = identity (parallel)", from_to(V{1, 2, 3}, V{2, 4, 6}), one);
    t.is("from_to(x, -x) = half turn about z (x × y)", from_to(x, V{-1, 0, 0}), Q{0, 0, 1, 0});
    {
        const V u{1, 2, 3}, v = T(-3) * u;  // antiparallel, not axis-aligned
        const Q q = from_to(u, v);
        t.near("rotate(from_to(u, -3u), û) = -û (antiparallel)", rotate(q, normalize(u)), vec3<L>(normalize(vec3<L>(v))), 4);
    }
    t.near("from_to(max, max) = 60 degrees about (1, -1, 1)/sqrt3",
           from_to(V{H::max, H::max, 0}, V{0, H::max, H::max}),
           quat<L>{0.5L / std::sqrt(3.0L), -0.5L / std::sqrt(3.0L), 0.5L / std::sqrt(3.0L), std::sqrt(3.0L) / 2}, 4);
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
               std::isnan(r.angles.a0) && std::isnan(r.angles.a1) && std::isnan(r.angles.a2) && !r.gimbal_lock);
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
               std::isnan(c.angles.a0) && std::isnan(c.angles.a1) && std::isnan(c.angles.a2));
        const yaw_pitch_roll<T> y = to_yaw_pitch_roll(Q{0, 0, 0, 0});
        t.that("to_yaw_pitch_roll(zero): NaN angles", Q(y.yaw, y.pitch, y.roll, T(0)), "NaN angles",
               std::isnan(y.yaw) && std::isnan(y.pitch) && std::isnan(y.roll));
    }
    t.all_nan("from_unity_euler_deg(nan)", from_unity_euler_deg(vec3<T>{H::nan, 0, 0}));
    t.all_nan("to_unity_euler_deg(zero)", to_unity_euler_deg(zero));
    t.all_nan("from_blender_euler(nan)", from_blender_euler(vec3<T>{0, H::nan, 0}));
    t.all_nan("to_blender_euler(nan)", to_blender_euler(nan_x));
    t.all_nan("from_unreal_rotator(nan)", from_unreal_rotator(unreal_rotator<T>{0, 0, H::nan}));
    {
        const unreal_rotator<T> u = to_unreal_rotator(inf_w);
        t.that("to_unreal_rotator(inf): NaN angles", Q(u.pitch, u.yaw, u.roll, T(0)), "NaN angles",
               std::isnan(u.pitch) && std::isnan(u.yaw) && std::isnan(u.roll));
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
           std::isnan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).x) ||
               std::isnan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).y) ||
               std::isnan(convert(V{H::nan, 0, 0}, coordinate_systems::unity, coordinate_systems::blender).z));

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
