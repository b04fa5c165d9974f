// SPDX-License-Identifier: MIT
// The 4×4 symmetric eigen-solver (detail/sym_eigen4.hpp) on its own, average_rotation and
// align_vectors (estimation.hpp): closed forms, matrices reconstructed as V Λ Vᵀ in long double,
// brute-force optimality checks in long double, and an independent long double reference
// (the polar factor by Newton's iteration) for the alignment.
#include "support/rotation_support.hpp"

#include <hamilton/estimation.hpp>

#include <vector>

using namespace hamilton;
using namespace hamilton::test;

namespace {

using L = long double;

/// The 4×4 matrix of left multiplication by p (q -> p q), in index order w, x, y, z: orthogonal for
/// a unit p. Products of left and right multiplications cover every rotation of R⁴.
void left_matrix(const quat<L>& p, L (&m)[4][4]) {
    const L r[4][4] = {{p.w, -p.x, -p.y, -p.z}, {p.x, p.w, -p.z, p.y}, {p.y, p.z, p.w, -p.x}, {p.z, -p.y, p.x, p.w}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] = r[i][j];
}
void right_matrix(const quat<L>& q, L (&m)[4][4]) {  // p -> p q
    const L r[4][4] = {{q.w, -q.x, -q.y, -q.z}, {q.x, q.w, q.z, -q.y}, {q.y, -q.z, q.w, q.x}, {q.z, q.y, -q.x, q.w}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m[i][j] = r[i][j];
}

/// A random orthogonal V (columns are the eigenvectors) and A = V diag(lambda) Vᵀ in long double.
struct spectral_case {
    L v[4][4];
    L lambda[4];
    L a[4][4];
};
spectral_case make_case(rng& g, const L (&lambda)[4]) {
    spectral_case c{};
    L lm[4][4], rm[4][4];
    left_matrix(normalize(random_quat<L>(g)), lm);
    right_matrix(normalize(random_quat<L>(g)), rm);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            L s = 0;
            for (int k = 0; k < 4; ++k) s += lm[i][k] * rm[k][j];
            c.v[i][j] = s;
        }
    for (int i = 0; i < 4; ++i) c.lambda[i] = lambda[i];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            L s = 0;
            for (int k = 0; k < 4; ++k) s += c.v[i][k] * lambda[k] * c.v[j][k];
            c.a[i][j] = s;
        }
    return c;
}

/// max over k of |A v_k - λ_k v_k| and max |V^T V - I|, in long double, for a result in T.
template <class T>
std::pair<L, L> residuals(const L (&a)[4][4], const detail::sym_eigen4_result<T>& e) {
    L res = 0, orth = 0;
    for (int k = 0; k < 4; ++k) {
        for (int i = 0; i < 4; ++i) {
            L s = 0;
            for (int j = 0; j < 4; ++j) s += a[i][j] * static_cast<L>(e.vectors[k][j]);
            res = std::max(res, std::fabs(s - static_cast<L>(e.values[k]) * static_cast<L>(e.vectors[k][i])));
        }
        for (int l = 0; l < 4; ++l) {
            L d = 0;
            for (int i = 0; i < 4; ++i) d += static_cast<L>(e.vectors[k][i]) * static_cast<L>(e.vectors[l][i]);
            orth = std::max(orth, std::fabs(d - (k == l ? 1 : 0)));
        }
    }
    return {res, orth};
}

template <class T>
void round_to(const L (&a)[4][4], T (&out)[4][4]) {
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i][j] = static_cast<T>(a[i][j]);
}

}  // namespace

TEMPLATE_TEST_CASE("sym_eigen4: closed forms", "[estimation][eigen]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    {  // Diagonal: values sorted descending, unit vectors; ties keep coordinate order.
        const T a[4][4] = {{1, 0, 0, 0}, {0, 5, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, -2}};
        const auto e = detail::sym_eigen4(a);
        CHECK(e.values[0] == T(5));
        CHECK(e.values[1] == T(1));
        CHECK(e.values[2] == T(1));
        CHECK(e.values[3] == T(-2));
        CHECK(e.vectors[0][1] == T(1));
        CHECK(e.vectors[1][0] == T(1));  // the tie between coordinates 0 and 2: 0 first
        CHECK(e.vectors[2][2] == T(1));
    }
    {  // The all-ones matrix: eigenvalues 4, 0, 0, 0; dominant vector (1, 1, 1, 1) / 2.
        T a[4][4];
        for (auto& r : a)
            for (T& x : r) x = T(1);
        const auto e = detail::sym_eigen4(a);
        CHECK(std::fabs(e.values[0] - T(4)) <= 8 * eps<T>);
        for (int k = 1; k < 4; ++k) CHECK(std::fabs(e.values[k]) <= 8 * eps<T>);
        for (int i = 0; i < 4; ++i) CHECK(std::fabs(std::fabs(e.vectors[0][i]) - T(0.5)) <= 8 * eps<T>);
    }
    {  // A 2×2 block [[2, 1], [1, 2]] ⊕ [[0, 3], [3, 0]]: eigenvalues 3, 3, 1, -3.
        const T a[4][4] = {{2, 1, 0, 0}, {1, 2, 0, 0}, {0, 0, 0, 3}, {0, 0, 3, 0}};
        const auto e = detail::sym_eigen4(a);
        CHECK(std::fabs(e.values[0] - T(3)) <= 8 * eps<T>);
        CHECK(std::fabs(e.values[1] - T(3)) <= 8 * eps<T>);
        CHECK(std::fabs(e.values[2] - T(1)) <= 8 * eps<T>);
        CHECK(std::fabs(e.values[3] + T(3)) <= 8 * eps<T>);
        // The eigenvector of -3 is (0, 0, 1, -1) / sqrt 2 up to sign.
        CHECK(std::fabs(std::fabs(e.vectors[3][2]) - T(0.70710678118654752440L)) <= 8 * eps<T>);
        CHECK(std::fabs(e.vectors[3][2] + e.vectors[3][3]) <= 8 * eps<T>);
    }
    {  // Zero matrix: zero values, identity vectors.
        const T a[4][4] = {};
        const auto e = detail::sym_eigen4(a);
        for (int k = 0; k < 4; ++k) {
            CHECK(e.values[k] == T(0));
            CHECK(e.vectors[k][k] == T(1));
        }
    }
    {  // Non-finite: all NaN.
        T a[4][4] = {};
        a[1][2] = a[2][1] = std::numeric_limits<T>::infinity();
        const auto e = detail::sym_eigen4(a);
        CHECK(hamilton::test::is_nan(e.values[0]));
        CHECK(hamilton::test::is_nan(e.vectors[3][3]));
    }
}

TEMPLATE_TEST_CASE("sym_eigen4: random A = V diag(lambda) V^T reconstructed in long double", "[estimation][eigen]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    rng g(201);
    L worst_res = 0, worst_orth = 0, worst_val = 0;
    for (int i = 0; i < 500; ++i) {
        L lambda[4];
        // Spread, clustered, tied and huge/tiny spectra.
        for (L& l : lambda) l = uniform<L>(g, -10, 10);
        if (i % 5 == 1) lambda[1] = lambda[0];
        if (i % 5 == 2) lambda[2] = lambda[0] * (1 + 1e-7L);
        if (i % 5 == 3)
            for (L& l : lambda) l *= i % 2 ? 1e30L : 1e-30L;
        const spectral_case c = make_case(g, lambda);
        T a[4][4];
        round_to(c.a, a);
        L a_rounded[4][4];
        L norm = 0;
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) {
                a_rounded[r][k] = a[r][k];
                norm = std::max(norm, std::fabs(a_rounded[r][k]));
            }
        const auto e = detail::sym_eigen4(a);
        const auto rs = residuals(a_rounded, e);
        worst_res = std::max(worst_res, rs.first / (norm * eps<T>));
        worst_orth = std::max(worst_orth, rs.second / eps<T>);
        // Eigenvalues (Weyl: within |A - A_T| of the exact ones, a few ε |A|), sorted descending.
        L sorted[4] = {lambda[0], lambda[1], lambda[2], lambda[3]};
        std::sort(sorted, sorted + 4, [](L x, L y) { return x > y; });
        for (int k = 0; k < 4; ++k) worst_val = std::max(worst_val, std::fabs(static_cast<L>(e.values[k]) - sorted[k]) / (norm * eps<T>));
        for (int k = 0; k + 1 < 4; ++k) CHECK(e.values[k] >= e.values[k + 1]);
    }
    INFO("residual " << worst_res << " eps |A|, orthogonality " << worst_orth << " eps, values " << worst_val << " eps |A|");
    CHECK(worst_res <= 16);
    CHECK(worst_orth <= 16);
    CHECK(worst_val <= 16);
}

namespace {

/// Σ wᵢ (q · qᵢ)² in long double: what the Markley mean maximizes over unit q.
template <class T>
L mean_objective(const quat<T>& q, const std::vector<quat<T>>& qs, const std::vector<T>& w) {
    const quat<L> u = normalize(quat<L>(q));
    L s = 0;
    for (std::size_t i = 0; i < qs.size(); ++i) {
        const L d = dot(u, quat<L>(qs[i]));
        s += (w.empty() ? L(1) : static_cast<L>(w[i])) * d * d;
    }
    return s;
}

}  // namespace

TEMPLATE_TEST_CASE("average_rotation: closed forms and sign invariance", "[estimation][average]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(202);
    for (int i = 0; i < 200; ++i) {
        // Two rotations, weights w1, w2: the maximizer in their plane, φ from q1 toward q2 with
        // tan 2φ = w2 sin 2α / (w1 + w2 cos 2α), α the 4-D angle between them (dot >= 0 side).
        const quat<T> q1 = random_unit<T>(g);
        quat<T> q2 = random_unit<T>(g);
        const T w[2] = {uniform<T>(g, T(0.1), T(2)), uniform<T>(g, T(0.1), T(2))};
        const quat<L> a(q1), b0(q2);
        const quat<L> b = dot(a, b0) < 0 ? -b0 : b0;
        const L alpha = std::acos(std::min<L>(1, dot(a, b)));
        const quat<L> e2 = normalize(b - dot(a, b) * a);
        const L phi = std::atan2(w[1] * std::sin(2 * alpha), w[0] + w[1] * std::cos(2 * alpha)) / 2;
        const quat<L> want = std::cos(phi) * a + std::sin(phi) * e2;
        const quat<T> qs[2] = {q1, i % 2 ? -q2 : q2};
        const quat<T> got = average_rotation(qs, w, 2);
        CHECK(rotation_distance(got, want) <= 64 * eps<T> / std::max<L>(std::sin(2 * alpha), L(0.05)));
        CHECK(got.w >= T(0));
    }
    // Equal weights, one axis: the mean of rotations by 0.1, 0.2, 0.3 about z is 0.2 about z.
    const vec3<T> z{0, 0, 1};
    const quat<T> three[3] = {from_axis_angle(z, T(0.1)), -from_axis_angle(z, T(0.2)), from_axis_angle(z, T(0.3))};
    CHECK(rotation_distance(average_rotation(three, static_cast<const T*>(nullptr), 3),
                            from_axis_angle(vec3<L>{0, 0, 1}, 0.2L)) <= 8 * eps<T>);
    // Sign invariance: flipping any qᵢ gives bitwise the same M, so the same result.
    std::vector<quat<T>> qs(50), flipped(50);
    for (std::size_t i = 0; i < qs.size(); ++i) {
        qs[i] = random_unit<T>(g);
        flipped[i] = g() & 1 ? -qs[i] : qs[i];
    }
    CHECK(average_rotation(qs.data(), static_cast<const T*>(nullptr), qs.size()) ==
          average_rotation(flipped.data(), static_cast<const T*>(nullptr), flipped.size()));
    // Weights scale out: w and 1e30 w agree to rounding (exact power-of-two rescaling inside).
    std::vector<T> w1(50), w2(50);
    for (std::size_t i = 0; i < 50; ++i) {
        w1[i] = uniform<T>(g, T(0), T(1));
        w2[i] = w1[i] * T(1e30);
    }
    CHECK(rotation_distance(average_rotation(qs.data(), w1.data(), 50), average_rotation(qs.data(), w2.data(), 50)) <=
          64 * eps<T>);
}

TEMPLATE_TEST_CASE("average_rotation: brute-force optimality in long double", "[estimation][average]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(203);
    for (int trial = 0; trial < 40; ++trial) {
        // A cluster around a random centre with up to 0.5 rad noise, random weights.
        const quat<T> centre = random_unit<T>(g);
        const std::size_t n = 3 + static_cast<std::size_t>(g() % 30);
        std::vector<quat<T>> qs(n);
        std::vector<T> w(n);
        for (std::size_t i = 0; i < n; ++i) {
            qs[i] = normalize(centre * from_rotation_vector(random_vec3<T>(g, T(0.3))));
            if (g() & 1) qs[i] = -qs[i];
            w[i] = uniform<T>(g, T(0), T(3));
        }
        const quat<T> m = average_rotation(qs.data(), w.data(), n);
        const L best = mean_objective(m, qs, w);
        // No perturbation in any of 200 directions, at 1e-3 .. 1e-1 rad, does better.
        for (int k = 0; k < 200; ++k) {
            const L step = std::pow(10.0L, uniform<L>(g, -3, -1));
            const quat<L> p = normalize(quat<L>(m)) * from_rotation_vector(normalize(random_vec3<L>(g)) * step);
            CHECK(mean_objective(quat<T>(p), qs, w) <= best + 16 * eps<T> * static_cast<L>(n));
        }
        CHECK(m.w >= T(0));
        CHECK(std::fabs(length(m) - T(1)) <= 4 * eps<T>);
    }
}

TEMPLATE_TEST_CASE("average_rotation: degenerate input has the stated results", "[estimation][average]",
                   HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    const quat<T> x_half{1, 0, 0, 0};
    const quat<T> two[2] = {quat<T>{}, x_half};
    const T zero[2] = {0, 0}, neg[2] = {1, -1}, nanw[2] = {1, nan_v<T>}, infw[2] = {1, inf_v<T>};
    CHECK_THAT((average_rotation(two, static_cast<const T*>(nullptr), 0)), is_exactly(quat<T>{}));
    CHECK_THAT((average_rotation(two, zero, 2)), is_exactly(quat<T>{}));
    CHECK(all_nan(average_rotation(two, neg, 2)));
    CHECK(all_nan(average_rotation(two, nanw, 2)));
    CHECK(all_nan(average_rotation(two, infw, 2)));
    // A tie (identity and a half turn, equal weight): the mean nearest the identity, the identity.
    CHECK_THAT((average_rotation(two, static_cast<const T*>(nullptr), 2)), is_exactly(quat<T>{}));
    // A tie that does not contain the identity: two half turns about x and y; the tied space is
    // spanned by i and j, orthogonal to 1, so the first eigenvector is returned: some unit
    // combination of i and j (every one is a mean).
    const quat<T> xy[2] = {x_half, quat<T>{0, 1, 0, 0}};
    const quat<T> m = average_rotation(xy, static_cast<const T*>(nullptr), 2);
    CHECK(std::fabs(m.x * m.x + m.y * m.y - T(1)) <= 8 * eps<T>);
    CHECK(m.z == T(0));
    CHECK(m.w == T(0));
    // One sample: itself (canonical sign).
    const quat<T> one = normalize(quat<T>{1, 2, 3, -4});
    CHECK(rotation_distance(average_rotation(&one, static_cast<const T*>(nullptr), 1), one) <= 8 * eps<T>);
    CHECK(average_rotation(&one, static_cast<const T*>(nullptr), 1).w > T(0));
    // A zero quaternion does not count; a NaN one poisons the mean.
    const quat<T> with_zero[2] = {one, quat<T>{0, 0, 0, 0}};
    CHECK(rotation_distance(average_rotation(with_zero, static_cast<const T*>(nullptr), 2), one) <= 8 * eps<T>);
    const quat<T> with_nan[2] = {one, quat<T>{nan_v<T>, 0, 0, 1}};
    CHECK(all_nan(average_rotation(with_nan, static_cast<const T*>(nullptr), 2)));
}

namespace {

using lmat = L[3][3];

/// The polar factor of B (the orthogonal matrix nearest B) by Newton's iteration X <- (X + X^-T) / 2
/// in long double: independent of the quaternion eigen-solver. For det B > 0 it is the Wahba optimum.
void polar(const lmat& b, lmat& x) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) x[i][j] = b[i][j];
    for (int it = 0; it < 100; ++it) {
        // X^-T = cofactor(X) / det X.
        const L c[3][3] = {{x[1][1] * x[2][2] - x[1][2] * x[2][1], x[1][2] * x[2][0] - x[1][0] * x[2][2], x[1][0] * x[2][1] - x[1][1] * x[2][0]},
                           {x[0][2] * x[2][1] - x[0][1] * x[2][2], x[0][0] * x[2][2] - x[0][2] * x[2][0], x[0][1] * x[2][0] - x[0][0] * x[2][1]},
                           {x[0][1] * x[1][2] - x[0][2] * x[1][1], x[0][2] * x[1][0] - x[0][0] * x[1][2], x[0][0] * x[1][1] - x[0][1] * x[1][0]}};
        const L det = x[0][0] * c[0][0] + x[0][1] * c[0][1] + x[0][2] * c[0][2];
        L change = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                const L nx = (x[i][j] + c[i][j] / det) / 2;
                change = std::max(change, std::fabs(nx - x[i][j]));
                x[i][j] = nx;
            }
        if (change < 1e-30L) break;
    }
}

/// Σ wᵢ |aᵢ - R(q) bᵢ|² in long double.
template <class T>
L align_cost(const quat<L>& q, const std::vector<vec3<T>>& a, const std::vector<vec3<T>>& b, const std::vector<T>& w) {
    const quat<L> u = normalize(q);
    L s = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (w.empty() ? L(1) : static_cast<L>(w[i])) * length_squared(vec3<L>(a[i]) - rotate(u, vec3<L>(b[i])));
    return s;
}

}  // namespace

TEMPLATE_TEST_CASE("align_vectors: exact data, noisy data against the polar factor, brute-force optimality",
                   "[estimation][align]", HAMILTON_REAL_TYPES) {
    using T = TestType;
    rng g(204);
    for (int trial = 0; trial < 60; ++trial) {
        const quat<T> truth = random_unit<T>(g);
        const std::size_t n = 3 + static_cast<std::size_t>(g() % 40);
        const T noise = trial % 3 == 0 ? T(0) : T(0.05);
        std::vector<vec3<T>> a(n), b(n);
        std::vector<T> w(n);
        for (std::size_t i = 0; i < n; ++i) {
            b[i] = random_vec3<T>(g, T(2));
            a[i] = vec3<T>(rotate(quat<L>(truth), vec3<L>(b[i]))) + random_vec3<T>(g, noise);
            w[i] = uniform<T>(g, T(0.1), T(2));
        }
        const bool weighted = trial % 2 == 1;
        const alignment<T> r = align_vectors(a.data(), b.data(), weighted ? w.data() : nullptr, n);
        const std::vector<T> none;
        const std::vector<T>& ww = weighted ? w : none;
        INFO("trial " << trial << " n " << n);
        CHECK(r.rotation.w >= T(0));
        if (noise == T(0)) CHECK(rotation_distance(r.rotation, truth) <= 64 * eps<T>);
        // The reference: R = polar(Σ w a bᵀ) in long double, as a quaternion (long double from_mat3).
        lmat bm = {}, x;
        for (std::size_t i = 0; i < n; ++i) {
            const L wi = ww.empty() ? L(1) : static_cast<L>(ww[i]);
            const vec3<L> ai(a[i]), bi(b[i]);
            const L av[3] = {ai.x, ai.y, ai.z}, bv[3] = {bi.x, bi.y, bi.z};
            for (int p = 0; p < 3; ++p)
                for (int q = 0; q < 3; ++q) bm[p][q] += wi * av[p] * bv[q];
        }
        polar(bm, x);
        const quat<L> want = from_mat3(from_rows(vec3<L>{x[0][0], x[0][1], x[0][2]}, vec3<L>{x[1][0], x[1][1], x[1][2]},
                                                 vec3<L>{x[2][0], x[2][1], x[2][2]}));
        CHECK(rotation_distance(r.rotation, want) <= 256 * eps<T>);
        // rssd as scipy defines it, against the long double residuals of our rotation.
        const L cost = align_cost(quat<L>(r.rotation), a, b, ww);
        CHECK(std::fabs(static_cast<L>(r.rssd) - std::sqrt(cost)) <= 64 * eps<T> * (1 + std::sqrt(cost)));
        // No perturbation lowers the cost (beyond rounding of the cost itself).
        L scale = 0;
        for (std::size_t i = 0; i < n; ++i) scale += length_squared(vec3<L>(a[i])) + length_squared(vec3<L>(b[i]));
        for (int k = 0; k < 100; ++k) {
            const L step = std::pow(10.0L, uniform<L>(g, -4, -1));
            const quat<L> p = quat<L>(r.rotation) * from_rotation_vector(normalize(random_vec3<L>(g)) * step);
            CHECK(align_cost(p, a, b, ww) >= cost - 64 * eps<T> * scale);
        }
    }
}

TEMPLATE_TEST_CASE("align_vectors: degenerate input has the stated results", "[estimation][align]", HAMILTON_ALL_REAL_TYPES) {
    using T = TestType;
    using V = vec3<T>;
    const V x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    // n = 0: identity, rssd 0.
    const alignment<T> none = align_vectors(&x, &x, static_cast<const T*>(nullptr), 0);
    CHECK_THAT((none.rotation), is_exactly(quat<T>{}));
    CHECK(none.rssd == T(0));
    // One pair: the shortest arc from b to a (as scipy), rssd = | |a| - |b| |.
    const V a1 = V{1, 2, 2}, b1 = V{0, 0, 6};
    const alignment<T> one = align_vectors(&a1, &b1, static_cast<const T*>(nullptr), 1);
    CHECK(rotation_distance(one.rotation, from_to(b1, a1)) <= 8 * eps<T>);
    CHECK(std::fabs(one.rssd - T(3)) <= 16 * eps<T>);
    // Collinear pairs (parallel and antiparallel, mixed lengths): still the shortest arc b̂ -> â.
    const V ac[3] = {y * T(2), y * T(-1), y * T(0.5)}, bc[3] = {z, z * T(-3), z * T(2)};
    const alignment<T> col = align_vectors(ac, bc, static_cast<const T*>(nullptr), 3);
    CHECK(rotation_distance(col.rotation, from_to(z, y)) <= 64 * eps<T>);
    // Antiparallel single pair: a half turn (any perpendicular axis is optimal).
    const V mx = -x;
    const alignment<T> anti = align_vectors(&x, &mx, static_cast<const T*>(nullptr), 1);
    CHECK(std::fabs(to_axis_angle(anti.rotation).angle - detail::pi<T>) <= 16 * eps<T>);
    CHECK(length(rotate(anti.rotation, mx) - x) <= 16 * eps<T>);
    // Zero vectors: no rotation information; identity, rssd = sqrt(Σ |a|² + |b|²).
    const V zero{};
    const alignment<T> zz = align_vectors(&zero, &x, static_cast<const T*>(nullptr), 1);
    CHECK_THAT((zz.rotation), is_exactly(quat<T>{}));
    CHECK(zz.rssd == T(1));
    // Zero weights: as if the pair were absent; all zero: identity and rssd 0.
    const V a2[2] = {x, y}, b2[2] = {y, z};
    const T w_zero[2] = {0, 0}, w_half[2] = {1, 0};
    CHECK_THAT((align_vectors(a2, b2, w_zero, 2).rotation), is_exactly(quat<T>{}));
    CHECK(align_vectors(a2, b2, w_zero, 2).rssd == T(0));
    CHECK(rotation_distance(align_vectors(a2, b2, w_half, 2).rotation, from_to(y, x)) <= 8 * eps<T>);
    // Invalid weights and non-finite vectors: NaN.
    const T w_neg[2] = {1, -1}, w_nan[2] = {1, nan_v<T>}, w_inf[2] = {1, inf_v<T>};
    for (const T* w : {w_neg, w_nan, w_inf}) {
        const alignment<T> r = align_vectors(a2, b2, w, 2);
        CHECK(all_nan(r.rotation));
        CHECK(hamilton::test::is_nan(r.rssd));
    }
    const V bad[2] = {x, V{inf_v<T>, 0, 0}};
    CHECK(all_nan(align_vectors(a2, bad, static_cast<const T*>(nullptr), 2).rotation));
    // Two orthogonal pairs determine the rotation: x -> y, y -> z is the 120° turn about (1,1,1).
    const alignment<T> two = align_vectors(b2, a2, static_cast<const T*>(nullptr), 2);
    CHECK(rotation_distance(two.rotation, from_axis_angle(vec3<L>{1, 1, 1}, 2 * detail::pi<L> / 3)) <= 16 * eps<T>);
    CHECK(two.rssd <= 16 * eps<T>);
}
