// SPDX-License-Identifier: MIT
// The one reference arithmetic of the tests and the accuracy tool: every public function written
// again, straightforwardly, in a wider type R, from the same (exactly representable) inputs. R is
// long double for float and double inputs and __float128 (libquadmath, HAMILTON_ACCURACY_QUAD=1) for
// long double inputs where the compiler has it. The formulas are the textbook closed forms (the
// document's product formula, polar forms), not hamilton's algorithms, chosen only to be well
// conditioned in R: the extra bits of R (11 over double, 49 over long double) make R's own rounding
// negligible next to an ulp of T. Lengths are scaled by a power of two, which is exact, so no square
// leaves R's range and, where none would, the result is that of the unscaled formula.
// The tests call it on quat<long double> through thin adapters (support.hpp, namespace reference).
#pragma once

#include <cmath>
#include <type_traits>

#include <hamilton/hamilton.hpp>

#if HAMILTON_ACCURACY_QUAD
// Declared here rather than through <quadmath.h>, which clang++ 14 cannot find (it lives in GCC's
// private include directory); the library itself links on both compilers.
extern "C" {
__float128 sqrtq(__float128);
__float128 sinq(__float128);
__float128 cosq(__float128);
__float128 atan2q(__float128, __float128);
__float128 expq(__float128);
__float128 logq(__float128);
__float128 log1pq(__float128);
__float128 fabsq(__float128);
__float128 powq(__float128, __float128);
__float128 asinq(__float128);
__float128 frexpq(__float128, int*);
__float128 ldexpq(__float128, int);
}
#endif

namespace hamilton::ref_math {

#if HAMILTON_ACCURACY_QUAD
using wide = __float128;
inline constexpr const char* wide_name = "__float128 (libquadmath)";
#else
using wide = long double;
inline constexpr const char* wide_name = "long double (no __float128: long double rows compare like with like)";
#endif

/// The reference type for inputs of type T.
template <class T>
using ref_t = std::conditional_t<std::is_same_v<T, long double>, wide, long double>;

// The math of R, overloaded so that templates call one name.
inline long double r_sqrt(long double x) { return std::sqrt(x); }
inline long double r_sin(long double x) { return std::sin(x); }
inline long double r_cos(long double x) { return std::cos(x); }
inline long double r_atan2(long double y, long double x) { return std::atan2(y, x); }
inline long double r_exp(long double x) { return std::exp(x); }
inline long double r_log(long double x) { return std::log(x); }
inline long double r_log1p(long double x) { return std::log1p(x); }
inline long double r_pow(long double x, long double y) { return std::pow(x, y); }
inline long double r_abs(long double x) { return std::fabs(x); }
inline long double r_asin(long double x) { return std::asin(x); }
inline long double r_frexp(long double x, int* e) { return std::frexp(x, e); }
inline long double r_ldexp(long double x, int e) { return std::ldexp(x, e); }
#if HAMILTON_ACCURACY_QUAD
inline __float128 r_sqrt(__float128 x) { return sqrtq(x); }
inline __float128 r_sin(__float128 x) { return sinq(x); }
inline __float128 r_cos(__float128 x) { return cosq(x); }
inline __float128 r_atan2(__float128 y, __float128 x) { return atan2q(y, x); }
inline __float128 r_exp(__float128 x) { return expq(x); }
inline __float128 r_log(__float128 x) { return logq(x); }
inline __float128 r_log1p(__float128 x) { return log1pq(x); }
inline __float128 r_pow(__float128 x, __float128 y) { return powq(x, y); }
inline __float128 r_abs(__float128 x) { return fabsq(x); }
inline __float128 r_asin(__float128 x) { return asinq(x); }
inline __float128 r_frexp(__float128 x, int* e) { return frexpq(x, e); }
inline __float128 r_ldexp(__float128 x, int e) { return ldexpq(x, e); }
#endif
template <class R>
R r_pi() {
    return r_atan2(R(0), R(-1));
}
template <class R>
R r_max(R a, R b) {
    return a < b ? b : a;
}

/// A vector and a quaternion in R (hamilton's own types accept only float, double, long double).
template <class R>
struct rv {
    R x{0}, y{0}, z{0};
};
template <class R>
struct rq {
    R x{0}, y{0}, z{0}, w{1};
};
template <class R>
struct rm3 {
    rv<R> c[3];  // columns
};

template <class R, class T>
rq<R> widen(const quat<T>& q) {
    return {R(q.x), R(q.y), R(q.z), R(q.w)};
}
template <class R, class T>
rv<R> widen(const vec3<T>& v) {
    return {R(v.x), R(v.y), R(v.z)};
}

template <class R> rv<R> operator+(rv<R> a, rv<R> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class R> rv<R> operator-(rv<R> a, rv<R> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class R> rv<R> operator*(rv<R> a, R s) { return {a.x * s, a.y * s, a.z * s}; }
template <class R> R dot(rv<R> a, rv<R> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class R> rv<R> cross(rv<R> a, rv<R> b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R> R max_abs(rv<R> v) { return r_max(r_abs(v.x), r_max(r_abs(v.y), r_abs(v.z))); }
/// The exponent k of m = f 2^k, f in [0.5, 1): dividing by 2^k (ldexp, exact) brings m near 1.
template <class R> int scale_exponent(R m) {
    int k = 0;
    r_frexp(m, &k);
    return k;
}


template <class R> rq<R> operator+(rq<R> a, rq<R> b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
template <class R> rq<R> operator-(rq<R> a, rq<R> b) { return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w}; }
template <class R> rq<R> operator*(rq<R> q, R s) { return {q.x * s, q.y * s, q.z * s, q.w * s}; }
template <class R> rq<R> operator*(rq<R> p, rq<R> q) {
    return {p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y, p.w * q.y + p.y * q.w + p.z * q.x - p.x * q.z,
            p.w * q.z + p.z * q.w + p.x * q.y - p.y * q.x, p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z};
}
template <class R> rv<R> vector(rq<R> q) { return {q.x, q.y, q.z}; }
template <class R> rq<R> make(rv<R> v, R w) { return {v.x, v.y, v.z, w}; }
template <class R> R dot(rq<R> a, rq<R> b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
template <class R> rq<R> conjugate(rq<R> q) { return {-q.x, -q.y, -q.z, q.w}; }
template <class R> R max_abs(rq<R> q) { return r_max(max_abs(vector(q)), r_abs(q.w)); }
template <class R> rq<R> ldexp(rq<R> q, int k) {
    return {r_ldexp(q.x, k), r_ldexp(q.y, k), r_ldexp(q.z, k), r_ldexp(q.w, k)};
}
template <class R> rq<R> operator/(rq<R> q, R s) { return {q.x / s, q.y / s, q.z / s, q.w / s}; }
/// |q| = √(w² + x² + y² + z²), on q / 2^k so no square leaves R's range (the scaling is exact).
template <class R> R length(rq<R> q) {
    const R m = max_abs(q);
    if (m == R(0)) return R(0);
    const int k = scale_exponent(m);
    const rq<R> u = ldexp(q, -k);
    return r_ldexp(r_sqrt(dot(u, u)), k);
}
/// |v|, the same (the zero fourth term adds exactly nothing).
template <class R> R length(rv<R> v) { return length(make(v, R(0))); }
template <class R> rq<R> normalize(rq<R> q) { return q * (R(1) / length(q)); }
/// Section 8: q̄ / (q q̄), one division per component, on q / 2^k: q̄ / |q|² = (ū / |u|²) / 2^k.
template <class R> rq<R> inverse(rq<R> q) {
    const int k = scale_exponent(max_abs(q));
    const rq<R> u = ldexp(q, -k);
    return ldexp(conjugate(u) / dot(u, u), -k);
}

/// e^w (cos θ + v̂ sin θ).
template <class R> rq<R> exp(rq<R> q) {
    const rv<R> v = vector(q);
    const R theta = length(v);
    const R sinc = theta == R(0) ? R(1) : r_sin(theta) / theta;
    const R ew = r_exp(q.w);
    return make(v * (sinc * ew), r_cos(theta) * ew);
}
/// ln|q| + v̂ atan2(|v|, w); near |q| = 1, ln|q| = ½ log1p((w - 1)(w + 1) + |v|²), which is exact to
/// R's rounding there because w - 1 and w + 1 of a narrower input are exact in R.
template <class R> rq<R> log(rq<R> q) {
    const rv<R> v = vector(q);
    const R theta = length(v);
    const R m = max_abs(q);
    R re;
    if (m > R(0.25) && m < R(2)) {
        const R n = dot(q, q);
        re = (n > R(0.5) && n < R(2)) ? R(0.5) * r_log1p((q.w - R(1)) * (q.w + R(1)) + dot(v, v))
                                      : R(0.5) * r_log(n);
    } else {
        re = r_log(length(q));
    }
    if (theta == R(0)) return {q.w < R(0) ? r_pi<R>() : R(0), R(0), R(0), re};
    return make(v * (r_atan2(theta, q.w) / theta), re);
}
/// The polar form |q|^t (cos tφ + v̂ sin tφ), φ = atan2(|v|, w), v̂ = i for a negative real. (Not
/// exp(t log q): the rounding of t ln|q| would grow with it.)
template <class R> rq<R> pow(rq<R> q, R t) {
    const rv<R> v = vector(q);
    const R theta = length(v), phi = r_atan2(theta, q.w), m = r_pow(length(q), t);
    const R s = m * r_sin(t * phi), c = m * r_cos(t * phi);
    if (theta == R(0)) return {q.w < R(0) ? s : R(0), R(0), R(0), c};
    return make(v * (s / theta), c);
}
/// The root with positive real part, √|q| (cos(φ/2) + v̂ sin(φ/2)), φ = atan2(|v|, w); the root
/// √r i for q = -r. For w < 0 it uses ψ = π − φ = atan2(|v|, −w): cos(φ/2) = sin(ψ/2) then keeps
/// its relative accuracy when tiny.
template <class R> rq<R> sqrt(rq<R> q) {
    const rv<R> v = vector(q);
    const R theta = length(v);
    const R s = r_sqrt(length(q));
    if (theta == R(0)) return q.w < R(0) ? rq<R>{s, R(0), R(0), R(0)} : rq<R>{R(0), R(0), R(0), s};
    R c, sn;
    if (q.w >= R(0)) {
        const R phi = r_atan2(theta, q.w);
        c = r_cos(phi / R(2)), sn = r_sin(phi / R(2));
    } else {
        const R psi = r_atan2(theta, -q.w);
        c = r_sin(psi / R(2)), sn = r_cos(psi / R(2));
    }
    return make(v * (s * sn / theta), s * c);
}
template <class R> rq<R> from_axis_angle(rv<R> axis, R angle) {
    const R n = length(axis);
    if (n == R(0)) return {};
    return make(axis * (r_sin(angle / R(2)) / n), r_cos(angle / R(2)));
}
/// The rotation matrix of q / |q|.
template <class R> rm3<R> to_mat3(rq<R> q) {
    const rq<R> u = normalize(q);
    const R x = u.x, y = u.y, z = u.z, w = u.w;
    rm3<R> m;
    m.c[0] = {R(1) - R(2) * (y * y + z * z), R(2) * (x * y + w * z), R(2) * (x * z - w * y)};
    m.c[1] = {R(2) * (x * y - w * z), R(1) - R(2) * (x * x + z * z), R(2) * (y * z + w * x)};
    m.c[2] = {R(2) * (x * z + w * y), R(2) * (y * z - w * x), R(1) - R(2) * (x * x + y * y)};
    return m;
}
template <class R> rv<R> operator*(const rm3<R>& m, rv<R> v) { return m.c[0] * v.x + m.c[1] * v.y + m.c[2] * v.z; }
/// The rotation of v by q / |q| (the sandwich q v q^-1).
template <class R> rv<R> rotate(rq<R> q, rv<R> v) { return vector(q * make(v, R(0)) * inverse(q)); }

/// The shortest-arc rotation from the direction of u to that of v (both non-zero, not antiparallel).
template <class R> rq<R> from_to(rv<R> u, rv<R> v) {
    const rv<R> a = u * (R(1) / length(u)), b = v * (R(1) / length(v));
    const rv<R> c = cross(a, b);
    const R s = length(c);
    if (s == R(0)) return {};
    const R angle = r_atan2(s, dot(a, b));
    return make(c * (r_sin(angle / R(2)) / s), r_cos(angle / R(2)));
}
/// The angle of the rotation between a and b (q ≡ -q), 4 atan2(|a - b'|, |a + b'|) on the unit
/// quaternions, b' = ±b nearest a.
template <class R> R angle_between(rq<R> a, rq<R> b) {
    a = normalize(a);
    b = normalize(b);
    if (dot(a, b) < R(0)) b = b * R(-1);
    return R(4) * r_atan2(length(a - b), length(a + b));
}
/// Spherical interpolation on the unit 3-sphere from a to b (normalized first), the arc as given
/// (flip = false) or the shorter one (flip = true).
template <class R> rq<R> slerp(rq<R> a, rq<R> b, R t, bool flip) {
    a = normalize(a);
    b = normalize(b);
    if (flip && dot(a, b) < R(0)) b = b * R(-1);
    const R omega = R(2) * r_atan2(length(a - b), length(a + b));
    if (omega == R(0)) return a;
    const R s = r_sin(omega);
    return a * (r_sin((R(1) - t) * omega) / s) + b * (r_sin(t * omega) / s);
}
/// The unit quaternion of rotation by angle about coordinate axis i (0 = x, 1 = y, 2 = z).
template <class R> rq<R> axis_rotation(int i, R angle) {
    const R s = r_sin(angle / R(2)), c = r_cos(angle / R(2));
    return {i == 0 ? s : R(0), i == 1 ? s : R(0), i == 2 ? s : R(0), c};
}

// Dual quaternions (dualquat.hpp), as (real, dual) pairs in R, by the textbook route: the screw
// decomposed into axis, angle, pitch and moment, scaled, and rebuilt.
template <class R>
struct rdq {
    rq<R> r, d;
};
template <class R, class T>
rdq<R> widen(const dualquat<T>& q) {
    return {widen<R>(q.real), widen<R>(q.dual)};
}
template <class R> rdq<R> operator*(const rdq<R>& a, const rdq<R>& b) { return {a.r * b.r, a.r * b.d + a.d * b.r}; }
template <class R> rdq<R> conjugate(const rdq<R>& a) { return {conjugate(a.r), conjugate(a.d)}; }
/// 2 vec(d r̄) / |r|².
template <class R> rv<R> translation(const rdq<R>& a) {
    return vector(a.d * conjugate(a.r)) * (R(2) / dot(a.r, a.r));
}
/// The nearest unit dual quaternion: (r / |r|, d / |r| - r (r · d) / |r|³).
template <class R> rdq<R> normalize(const rdq<R>& a) {
    const R n = length(a.r);
    const rq<R> r = a.r * (R(1) / n), d = a.d * (R(1) / n);
    return {r, d - r * dot(r, d)};
}
/// The point p moved by a (normalized in R first): rotate(r, p) + translation.
template <class R> rv<R> transform_point(const rdq<R>& a, rv<R> p) { return rotate(a.r, p) + translation(a); }
/// a (a⁻¹ b')^t along the screw of a⁻¹ b', via axis, angle, pitch, moment; b' = -b when negate_b.
template <class R> rdq<R> sclerp(rdq<R> a, rdq<R> b, R t, bool negate_b) {
    a = normalize(a);
    b = normalize(b);
    if (negate_b) b = {b.r * R(-1), b.d * R(-1)};
    const rdq<R> delta = conjugate(a) * b;
    const rv<R> tr = translation(delta), rvec = vector(delta.r);
    const R s = length(rvec);
    rdq<R> p;
    if (s == R(0)) {
        p = {rq<R>{}, delta.d * t};
    } else {
        const rv<R> l = rvec * (R(1) / s);
        const R half = r_atan2(s, delta.r.w), pitch = dot(tr, l);
        const rv<R> m = (cross(tr, l) + (tr - l * pitch) * (delta.r.w / s)) * R(0.5);
        const R sn = r_sin(t * half), cs = r_cos(t * half);
        p = {make(l * sn, cs), make(l * (R(0.5) * t * pitch * cs) + m * sn, R(-0.5) * t * pitch * sn)};
    }
    return a * p;
}

/// The rotation by |v| about v / |v|: (sin(|v|/2) v / |v|, cos(|v|/2)).
template <class R> rq<R> from_rotation_vector(rv<R> v) {
    const R theta = length(v);
    if (theta == R(0)) return {};
    return make(v * (r_sin(theta / R(2)) / theta), r_cos(theta / R(2)));
}
/// 2 atan2(|v|, w) v / |v| of the w >= 0 sign of q.
template <class R> rv<R> to_rotation_vector(rq<R> q) {
    if (q.w < R(0)) q = q * R(-1);
    const rv<R> v = vector(q);
    const R s = length(v);
    if (s == R(0)) return {};
    return v * (R(2) * r_atan2(s, q.w) / s);
}
/// The unit dominant eigenvector of the symmetric m (indexed w, x, y, z, returned as a quaternion),
/// by powers of (m + shift I), shift = the sum of |m_ij| (so every eigenvalue of the sum is >= 0):
/// ten squarings give (m + shift I)^1024, applied to a start vector not orthogonal to the answer.
template <class R> rq<R> dominant_eigenvector(const R (&m)[4][4], rq<R> start) {
    R shift(0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) shift += r_abs(m[i][j]);
    R p[4][4];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) p[i][j] = (m[i][j] + (i == j ? shift : R(0))) / (R(2) * shift);
    for (int k = 0; k < 10; ++k) {
        R sq[4][4];
        R big(0);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                R s(0);
                for (int l = 0; l < 4; ++l) s += p[i][l] * p[l][j];
                sq[i][j] = s;
                big = r_max(big, r_abs(s));
            }
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) p[i][j] = sq[i][j] / big;
    }
    const R v[4] = {start.w, start.x, start.y, start.z};
    R out[4];
    for (int i = 0; i < 4; ++i) {
        out[i] = R(0);
        for (int j = 0; j < 4; ++j) out[i] += p[i][j] * v[j];
    }
    // Two more plain multiplications by m + shift I polish the last rounding of the squarings.
    for (int k = 0; k < 2; ++k) {
        R nx[4];
        for (int i = 0; i < 4; ++i) {
            nx[i] = shift * out[i];
            for (int j = 0; j < 4; ++j) nx[i] += m[i][j] * out[j];
        }
        for (int i = 0; i < 4; ++i) out[i] = nx[i];
    }
    return normalize(rq<R>{out[1], out[2], out[3], out[0]});
}

}  // namespace hamilton::ref_math
