// SPDX-License-Identifier: MIT
// dualquat<T>: rigid motions (rotation then translation) as unit dual quaternions real + ε dual,
// ε² = 0: construction and parts, the algebra, 4×4 matrices, screw motion and ScLERP, and Kavan's
// dual-quaternion blending for skinning, one vertex or many. docs/dual-quaternions.md states every
// contract with its derivation.
//
// Conventions as in quat.hpp (storage x, y, z, w; radians; right-hand rule). For dual quaternions:
//  - The rigid motion "rotate by r, then translate by t" is real = r, dual = ½ (0, t) r.
//  - a * b applies b first, then a, as for quat and mat4.
//  - dq and -dq are the same rigid motion. == is exact per component.
//  - A unit dual quaternion has |real| = 1 and real · dual = 0; only those are rigid motions.
#pragma once

#include <cstddef>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "detail/fp.hpp"
#include "detail/batch_point_map.hpp"  // ranges_overlap
#include "detail/dualquat_impl.hpp"
#include "detail/traits.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

namespace hamilton {

/// A dual quaternion real + ε dual (ε² = 0), the rigid motion "rotate by real, then translate".
template <class T>
struct dualquat {
    static_assert(detail::is_real_v<T>, "hamilton::dualquat<T> needs T = float, double or long double");
    using value_type = T;  ///< float, double or long double

    quat<T> real{};                        ///< the rotation (unit for a rigid motion)
    quat<T> dual{T(0), T(0), T(0), T(0)};  ///< ½ (0, t) real for a translation t

    /// The identity motion, real = 1, dual = 0.
    constexpr dualquat() noexcept = default;
    /// real + ε dual, as given (no normalization).
    constexpr dualquat(const quat<T>& real_, const quat<T>& dual_) noexcept : real(real_), dual(dual_) {}
    /// Converts between precisions (explicit: it may round).
    template <class U>
    constexpr explicit dualquat(const dualquat<U>& q) noexcept : real(quat<T>(q.real)), dual(quat<T>(q.dual)) {}

    /// Component-wise sum, difference and negation.
    /// @{
    friend constexpr dualquat operator+(const dualquat& a, const dualquat& b) noexcept {
        return {a.real + b.real, a.dual + b.dual};
    }
    friend constexpr dualquat operator-(const dualquat& a, const dualquat& b) noexcept {
        return {a.real - b.real, a.dual - b.dual};
    }
    friend constexpr dualquat operator-(const dualquat& a) noexcept { return {-a.real, -a.dual}; }
    /// @}
    /// The dual-quaternion product (a.real b.real, a.real b.dual + a.dual b.real): b acts first.
    friend constexpr dualquat operator*(const dualquat& a, const dualquat& b) noexcept {
        return {a.real * b.real, a.real * b.dual + a.dual * b.real};
    }
    /// Both parts scaled by s.
    /// @{
    friend constexpr dualquat operator*(const dualquat& a, T s) noexcept { return {a.real * s, a.dual * s}; }
    friend constexpr dualquat operator*(T s, const dualquat& a) noexcept { return {s * a.real, s * a.dual}; }
    /// @}
    /// Exact comparison of all eight components (dq != -dq).
    friend constexpr bool operator==(const dualquat& a, const dualquat& b) noexcept {
        return a.real == b.real && a.dual == b.dual;
    }
    /// !(a == b).
    friend constexpr bool operator!=(const dualquat& a, const dualquat& b) noexcept { return !(a == b); }
};

/// dualquat of float, double and long double.
/// @{
using dualquatf = dualquat<float>;
using dualquatd = dualquat<double>;
using dualquatl = dualquat<long double>;
/// @}

// ---------------------------------------------------------------------------------------------
// Construction and parts.

/// The rigid motion that rotates by q, then translates by translation: real = q / |q|,
/// dual = ½ (0, translation) real. Any non-zero q (normalized inside, unlike GLM's constructor); a
/// zero q gives the pure translation; NaN in, NaN out.
template <class T>
inline dualquat<T> from_rotation_translation(const quat<T>& q, const vec3<T>& translation) noexcept {
    const quat<T> r = normalize(q);
    return {r, quat<T>::pure(translation * T(0.5)) * r};
}

/// The pure translation by t: real = 1, dual = (t / 2, 0).
template <class T>
constexpr dualquat<T> from_translation(const vec3<T>& t) noexcept {
    return {quat<T>{}, quat<T>{t * T(0.5), T(0)}};
}

/// The rotation part, real / |real| (a zero real gives the identity, as normalize(quat)).
template <class T>
inline quat<T> rotation(const dualquat<T>& dq) noexcept { return normalize(dq.real); }

/// The translation part, 2 vec(dual real̄) / |real|²: the translation of normalize(dq), for any
/// non-zero finite real. A zero or non-finite real gives NaN.
template <class T>
constexpr vec3<T> translation(const dualquat<T>& dq) noexcept { return detail::dq_translation(dq.real, dq.dual); }

// ---------------------------------------------------------------------------------------------
// The three conjugates. For a unit dq, quaternion_conjugate is the inverse motion and
// combined_conjugate is what the sandwich dq (1 + ε p) combined_conjugate(dq) moves a point with.

/// (real̄, dual̄): each part's quaternion conjugate. The inverse of a unit dual quaternion.
template <class T>
constexpr dualquat<T> quaternion_conjugate(const dualquat<T>& dq) noexcept {
    return {conjugate(dq.real), conjugate(dq.dual)};
}
/// (real, -dual): the dual-number conjugate (ε -> -ε).
template <class T>
constexpr dualquat<T> dual_conjugate(const dualquat<T>& dq) noexcept { return {dq.real, -dq.dual}; }
/// (real̄, -dual̄): both conjugates at once.
template <class T>
constexpr dualquat<T> combined_conjugate(const dualquat<T>& dq) noexcept {
    return {conjugate(dq.real), -conjugate(dq.dual)};
}

/// True when | |real|² - 1 | <= tolerance and |real · dual| <= tolerance max(1, |dual|): a rigid
/// motion to that tolerance (of any arithmetic type). NaN gives false.
template <class T, class S = T, detail::if_arithmetic<S> = 0>
inline bool is_unit(const dualquat<T>& dq,
                    S tolerance_any = static_cast<S>(T(16) * std::numeric_limits<T>::epsilon())) noexcept {
    const T tolerance = static_cast<T>(tolerance_any);
    const T dual_len = length(dq.dual);
    // less_equal: false for a NaN also under fast math, where `<=` may be compiled as !(>).
    return detail::less_equal(detail::abs(length_squared(dq.real) - T(1)), tolerance) &&
           detail::less_equal(detail::abs(dot(dq.real, dq.dual)), tolerance * (dual_len > T(1) ? dual_len : T(1)));
}

/// The inverse (real⁻¹, -real⁻¹ dual real⁻¹), for any dq with a non-zero real part (for a unit dq,
/// quaternion_conjugate(dq)). A zero or NaN real part gives NaN.
template <class T>
constexpr dualquat<T> inverse(const dualquat<T>& dq) noexcept {
    const quat<T> ri = inverse(dq.real);
    return {ri, -(ri * dq.dual * ri)};
}

/// The unit dual quaternion of dq: real / |real|, and dual / |real| with its component along the
/// real part removed, so real · dual = 0 (GLM's normalize only divides by |real|). The exact
/// dq / |dq| of dual-number arithmetic. A zero real gives the identity; NaN in, NaN out.
template <class T>
inline dualquat<T> normalize(const dualquat<T>& dq) noexcept {
    const detail::dq_parts<T> p = detail::dq_normalize(dq.real, dq.dual);
    return {p.real, p.dual};
}

/// The point p moved by the unit dq: rotate(real, p) + translation, with the translation
/// 2 vec(dual real̄) (the sandwich dq (1 + ε p) combined_conjugate(dq) in 30 multiplies). For a
/// non-unit dq, normalize first.
template <class T>
constexpr vec3<T> transform_point(const dualquat<T>& unit_dq, const vec3<T>& p) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_dq.real));
    const quat<T>& r = unit_dq.real;
    const quat<T>& d = unit_dq.dual;
    const vec3<T> rv{r.x, r.y, r.z}, dv{d.x, d.y, d.z};
    const vec3<T> t = T(2) * (r.w * dv - d.w * rv + cross(rv, dv));
    return rotate(r, p) + t;
}

/// The direction v moved by the unit dq: the rotation only, rotate(real, v).
template <class T>
constexpr vec3<T> transform_vector(const dualquat<T>& unit_dq, const vec3<T>& v) noexcept {
    return rotate(unit_dq.real, v);
}

// ---------------------------------------------------------------------------------------------
// Matrices.

/// The 4×4 rigid transform: to_mat3(real) (built with 2 / |real|², so any non-zero real) and the
/// translation column translation(dq). A zero, infinite or NaN real gives NaN entries.
template <class T>
constexpr mat4<T> to_mat4(const dualquat<T>& dq) noexcept {
    return to_mat4(dq.real, translation(dq));
}

/// The dual quaternion of a rigid 4×4 matrix (real with w >= 0), or nothing when m is not rigid: a
/// non-finite entry, a bottom row other than exactly 0 0 0 1 (projective), or a linear part that is
/// not a rotation to within `tolerance` (max |MᵀM - I| entry; default √ε: scale, shear, reflection,
/// singular; of any arithmetic type). GLM's dualquat_cast has no such test and returns a non-unit
/// answer instead.
template <class T, class S = T, detail::if_arithmetic<S> = 0>
inline std::optional<dualquat<T>> try_from_mat4(
    const mat4<T>& m, S tolerance_any = static_cast<S>(std::sqrt(std::numeric_limits<T>::epsilon()))) noexcept {
    const T tolerance = static_cast<T>(tolerance_any);
    quat<T> r;
    vec3<T> t;
    if (!detail::dq_from_rigid(m, tolerance, r, t)) return std::nullopt;
    return from_rotation_translation(r, t);
}

/// try_from_mat4(m), or an all-NaN dual quaternion where that gives nothing.
template <class T>
inline dualquat<T> from_mat4(const mat4<T>& m) noexcept {
    const std::optional<dualquat<T>> dq = try_from_mat4(m);
    return dq ? *dq : dualquat<T>{detail::nan_quat<T>(), detail::nan_quat<T>()};
}

// ---------------------------------------------------------------------------------------------
// Screw motion (Chasles): every rigid motion is a rotation by `angle` about a line and a translation
// by `pitch` along it. The line has unit direction `axis` and moment `moment` = p × axis for any
// point p on it (Plücker coordinates).

/// A screw: rotate by angle (radians, [0, π] from to_screw) about the line (axis, moment) and slide
/// pitch along axis (pitch is a length: the translation along the axis, not per radian).
template <class T>
struct screw {
    vec3<T> axis{T(1), T(0), T(0)};  ///< unit direction of the screw line
    T angle{0};                      ///< rotation about the line, radians
    T pitch{0};                      ///< slide along axis (a length)
    vec3<T> moment{};                ///< c × axis for any point c of the line (Plücker)
};

/// The screw of the unit dq, with dq replaced by -dq when real.w < 0 so the angle is in [0, π]:
/// axis = vec(real) / |vec(real)|, angle = 2 atan2(|vec(real)|, |real.w|), pitch = translation · axis,
/// moment = ½ (t × axis + cot(angle/2) (t - pitch axis)). A pure translation t (vec(real) == 0) gives
/// axis t / |t|, angle 0, pitch |t|, moment 0; the identity gives axis +x and zeros. The moment grows
/// like 1 / angle as the angle goes to 0 with a translation across the axis (the line recedes). NaN
/// in, NaN out.
template <class T>
inline screw<T> to_screw(const dualquat<T>& unit_dq) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_dq.real));
    return detail::dq_to_screw<screw<T>>(unit_dq.real, unit_dq.dual);
}

/// The unit dual quaternion of a screw: real = (sin(angle/2) axis, cos(angle/2)),
/// dual = (½ pitch cos(angle/2) axis + sin(angle/2) moment, -½ pitch sin(angle/2)), unit. axis is
/// normalized inside and the moment's component along it removed (a Plücker line has moment ⟂ axis);
/// a zero axis gives the identity. to_screw(from_screw(s)) recovers s to rounding for a unit axis, an
/// angle in (0, π) and a moment ⟂ axis (tested). NaN in, NaN out.
template <class T>
inline dualquat<T> from_screw(const screw<T>& s) noexcept {
    const vec3<T> axis = normalize(s.axis);
    if (axis == vec3<T>{}) return {};
    const detail::dq_parts<T> p = detail::dq_from_screw(axis, s.angle, s.pitch, s.moment);
    return {p.real, p.dual};
}

/// Screw linear interpolation: a (a⁻¹ b)^t, the motion from a to b at constant screw velocity
/// (constant angular speed about, and constant speed along, one fixed line). Shortest path: b is
/// taken as -b when a.real · b.real < 0, so the relative angle is at most π. a and b are normalized
/// first. Exactly normalize(a) at t = 0, within rounding of ±normalize(b) at t = 1; no 0/0 for a pure
/// translation, zero angle or a half turn. Extrapolates for t outside [0, 1]. NaN in (t included),
/// NaN out; zero real parts normalize to the identity. t of any arithmetic type.
template <class T, class S, detail::if_arithmetic<S> = 0>
inline dualquat<T> sclerp(const dualquat<T>& a, const dualquat<T>& b, S t_any) noexcept {
    const T t = static_cast<T>(t_any);
    // NaN is caught here rather than left to propagate: fast math may drop it on the way.
    if (detail::is_nan(t) || detail::has_nan(a.real) || detail::has_nan(a.dual) || detail::has_nan(b.real) ||
        detail::has_nan(b.dual))
        return {detail::nan_quat<T>(), detail::nan_quat<T>()};
    const dualquat<T> na = normalize(a);
    dualquat<T> nb = normalize(b);
    if (dot(na.real, nb.real) < T(0)) nb = -nb;
    const dualquat<T> delta = quaternion_conjugate(na) * nb;  // a⁻¹ b, real.w = a.real · b.real >= 0
    const detail::dq_parts<T> p = detail::dq_screw_power(delta.real, delta.dual, t);
    return na * dualquat<T>{p.real, p.dual};
}

// ---------------------------------------------------------------------------------------------
// Skinning.

/// Kavan's dual-quaternion linear blending: normalize(Σ wᵢ sᵢ dqᵢ) with sᵢ = ±1 chosen so that
/// sᵢ dqᵢ.real lies in the hemisphere of dq[0].real (sᵢ = +1 when the dot is >= 0). weights may be
/// null (equal weights). n = 0, all-zero weights or a sum with zero real part give the identity;
/// NaN in, NaN out. The result is a rigid motion (unit), never a scaled or sheared one.
template <class T>
inline dualquat<T> blend(const dualquat<T>* dq, const typename dualquat<T>::value_type* weights_or_null,
                         std::size_t n) noexcept {
    if (n == 0) return {};
#if HAMILTON_DETAIL_FAST_MATH
    // Under fast math the compiler may fold a NaN it can see out of the sum below (clang did, for a
    // NaN bone known after inlining), so NaN input is caught here; IEEE arithmetic propagates it.
    for (std::size_t i = 0; i < n; ++i)
        if (detail::has_nan(dq[i].real) || detail::has_nan(dq[i].dual) ||
            (weights_or_null && detail::is_nan(weights_or_null[i])))
            return {detail::nan_quat<T>(), detail::nan_quat<T>()};
#endif
    quat<T> r{T(0), T(0), T(0), T(0)}, d{T(0), T(0), T(0), T(0)};
    for (std::size_t i = 0; i < n; ++i) {
        const T w0 = weights_or_null ? weights_or_null[i] : T(1);
        const T w = dot(dq[0].real, dq[i].real) < T(0) ? -w0 : w0;
        r += detail::rounded_scaled(dq[i].real, w);
        d += detail::rounded_scaled(dq[i].dual, w);
    }
    return normalize(dualquat<T>{r, d});
}

/// Up to four bone influences of one vertex: palette indices and weights. Unused slots carry weight
/// 0 (their index must still be a valid palette index; 0 is customary).
template <class T>
struct bone_influence {
    std::uint32_t bone[4] = {0, 0, 0, 0};  ///< palette indices
    T weight[4] = {0, 0, 0, 0};            ///< weights (0 for unused slots)
};

/// The point p skinned by one vertex's influences over palette: transform_point of the blend of the
/// four palette entries (sign-aligned to the entry of bone[0]). Every bone index must be below
/// palette_size (asserted); with assertions off, an index out of range reads no memory and stands
/// for an all-NaN bone, so the point comes out NaN (as for a NaN bone).
template <class T>
inline vec3<T> skin_point(const dualquat<T>* palette, std::size_t palette_size, const bone_influence<T>& v,
                          const vec3<T>& p) noexcept {
    dualquat<T> dq[4];
    for (std::size_t k = 0; k < 4; ++k) {
        HAMILTON_ASSERT(v.bone[k] < palette_size);
        dq[k] = v.bone[k] < palette_size ? palette[v.bone[k]]
                                         : dualquat<T>{detail::nan_quat<T>(), detail::nan_quat<T>()};
    }
    return transform_point(blend(dq, v.weight, 4), p);
}

/// Skins n points: out[i] = skin_point(palette, palette_size, influences[i], in[i]), bit for bit
/// (to an ulp or so where the compiler contracts a · b + c differently in the loop).
/// in == out is allowed; otherwise out overlaps none of in, influences and palette (asserted).
template <class T>
inline void skin_points(const dualquat<T>* palette, std::size_t palette_size, const bone_influence<T>* influences,
                        const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(in == out || !detail::ranges_overlap(in, n, out, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(influences, n, out, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(palette, palette_size, out, n));
    for (std::size_t i = 0; i < n; ++i) out[i] = skin_point(palette, palette_size, influences[i], in[i]);
}

}  // namespace hamilton
