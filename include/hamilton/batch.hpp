// SPDX-License-Identifier: MIT
// Batch rotation: one rotation applied to many points (array of structs or structure of arrays),
// and many (rotation, point) pairs. Conventions as in quat.hpp.
// The loops are in detail/batch_kernels.hpp (which says why they look the way they do).
// Outputs of 8 MiB or more: the palettes (x86, 16-byte-aligned out), compose and the SoA pairs rotate
// (x86 with AVX) and the g++ AVX-512 point batches out of place write with non-temporal stores
// (the same bits, left in memory, not in the cache); smaller outputs use ordinary stores.
#pragma once

#include <cstddef>

#include "config.hpp"
#include "detail/batch_anim.hpp"  // animation and skinning: pose blending, compose, palettes, SoA pairs
#include "detail/batch_kernels.hpp"
#include "detail/traits.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "quat_arrays.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

namespace hamilton {

/// out[i] = to_mat3(unit_q) * in[i] for i < n: every point rotated by unit_q (q p q^-1). in == out is
/// allowed; otherwise the arrays must not overlap. The rotate contract of rotation.hpp: unit_q unit,
/// HAMILTON_ASSERT-checked once per call. The result agrees with the single-point
/// rotate(unit_q, in[i]) to a few ulps of |in[i]| (the matrix and the quaternion form round
/// differently; tests/test_batch.cpp states the bound); the pairs form below is bit-equal.
template <class T>
void rotate(const quat<T>& unit_q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate, T>(to_mat3(unit_q), {}), in, out, n);
}

/// The structure-of-arrays form of rotate(q, in, out, n): (out_x[i], out_y[i], out_z[i]) =
/// to_mat3(q) * (in_x[i], in_y[i], in_z[i]). Each output array may be the same array as its input
/// (in place); otherwise an output must not overlap an input. The three arrays of one side are distinct.
/// An output array may also be exactly another input array (the inputs permuted); any other overlap,
/// such as out_x = in_x + 1, fires HAMILTON_ASSERT.
template <class T>
void rotate(const quat<T>& unit_q, const T* in_x, const T* in_y, const T* in_z, T* out_x, T* out_y, T* out_z,
            std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate, T>(to_mat3(unit_q), {}), in_x, in_y, in_z,
                         out_x, out_y, out_z, n);
}

/// out[i] = to_mat3(unit_q) * in[i] + translation: the rigid transform "rotate by q, then translate"
/// (as transform_point(to_mat4(q, translation), p)). Aliasing and contract as rotate(unit_q, in, out, n).
template <class T>
void transform(const quat<T>& unit_q, const vec3<T>& translation, const vec3<T>* in, vec3<T>* out,
               std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_aos(detail::point_map<detail::batch_op::transform, T>(to_mat3(unit_q), translation), in,
                         out, n);
}

/// The structure-of-arrays form of transform(q, translation, in, out, n).
template <class T>
void transform(const quat<T>& unit_q, const vec3<T>& translation, const T* in_x, const T* in_y, const T* in_z,
               T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_soa(detail::point_map<detail::batch_op::transform, T>(to_mat3(unit_q), translation), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = center + to_mat3(unit_q) * (in[i] - center): every point rotated about center (section 13),
/// as rotate_about(unit_q, center, in[i]). Aliasing and contract as rotate(unit_q, in, out, n).
template <class T>
void rotate_about(const quat<T>& unit_q, const vec3<T>& center, const vec3<T>* in, vec3<T>* out,
                  std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(unit_q), center), in,
                         out, n);
}

/// The structure-of-arrays form of rotate_about(q, center, in, out, n).
template <class T>
void rotate_about(const quat<T>& unit_q, const vec3<T>& center, const T* in_x, const T* in_y, const T* in_z,
                  T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::is_unit_quat(unit_q));
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(unit_q), center), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = rotate(unit_q[i], in[i]) for i < n: rotate()'s formula, so its results bit for bit
/// (on FMA targets both are fused in the same fixed order). in == out is allowed;
/// otherwise out overlaps neither in nor unit_q. Each unit_q[i] is HAMILTON_ASSERT-checked (a
/// separate loop, gone when assertions are off).
template <class T>
void rotate(const quat<T>* unit_q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        HAMILTON_ASSERT(detail::is_unit_quat(unit_q[i]));
    }
    HAMILTON_ASSERT(!detail::ranges_overlap(unit_q, n, out, n));
    if (in == out) return detail::rotate_pairs_inplace(unit_q, out, n);
    HAMILTON_ASSERT(!detail::ranges_overlap(in, n, out, n));
    detail::rotate_pairs(unit_q, in, out, n);
}


// Arrays of quaternions, element by element. Aliasing: each output may be one of its inputs exactly
// (in place); otherwise it must not overlap any input. Each result has the same bits as the
// single-element function (except where the compiler contracts a * b + c differently in the two
// loops: g++'s default once the target has FMA), degenerate elements included.

/// out[i] = normalize(in[i]) for i < n.
template <class T>
void normalize(const quat<T>* in, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, in, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::normalize, 0>(detail::aos_arrays<T>{in, nullptr, out}, &unused, n);
}

/// The structure-of-arrays form of normalize(in, out, n).
template <class T>
void normalize(detail::anim_nondeduced<quat_arrays<const T>> in, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(in, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, in, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::normalize, 0>(detail::soa_arrays<T>{in, in, out}, &unused, n);
}

/// out[i] = a[i] * b[i] for i < n: the rotation b[i] followed by a[i] (a parent's pose times a
/// child's local pose gives the child's pose).
template <class T>
void compose(const quat<T>* a, const quat<T>* b, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::compose, 0>(detail::aos_arrays<T>{a, b, out}, &unused, n);
}

/// The structure-of-arrays form of compose(a, b, out, n).
template <class T>
void compose(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
             quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    const T unused(0);
    detail::run_quat_op<detail::quat_op::compose, 0>(detail::soa_arrays<T>{a, b, out}, &unused, n);
}

/// Pose blending: out[i] = nlerp(a[i], b[i], t) for i < n (shortest arc, renormalized).
template <class T>
void nlerp(const quat<T>* a, const quat<T>* b, detail::anim_nondeduced<T> t, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 0>(detail::aos_arrays<T>{a, b, out}, &t, n);
}

/// Pose blending with a weight per element: out[i] = nlerp(a[i], b[i], t[i]). out must not overlap t.
template <class T>
void nlerp(const quat<T>* a, const quat<T>* b, const detail::anim_nondeduced<T>* t, quat<T>* out,
           std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, t, n));
    detail::run_quat_op<detail::quat_op::nlerp, 1>(detail::aos_arrays<T>{a, b, out}, t, n);
}

/// The structure-of-arrays form of nlerp(a, b, t, out, n).
template <class T>
void nlerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           detail::anim_nondeduced<T> t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 0>(detail::soa_arrays<T>{a, b, out}, &t, n);
}

/// The structure-of-arrays form of nlerp(a, b, t, out, n) with a weight per element.
template <class T>
void nlerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           const detail::anim_nondeduced<T>* t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::run_quat_op<detail::quat_op::nlerp, 1>(detail::soa_arrays<T>{a, b, out}, t, n);
}

/// Pose blending at constant angular speed: out[i] = slerp(a[i], b[i], t) for i < n, the same bits
/// (float: vectorized, the angle and its sine and cosine from slerp's polynomials; a chunk with an
/// element off the common path, NaN, a = b, an extreme component or t outside [-1, 2], goes element
/// by element; double and long double: element by element, the C library per element). unit a[i], b[i]
/// asserted.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, detail::anim_nondeduced<T> t, quat<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    detail::slerp_kernel<T>(detail::aos_in<T>{a}, detail::aos_in<T>{b}, detail::one_weight<T>{t},
                            detail::aos_out<T>{out}, n);
}

/// out[i] = slerp(a[i], b[i], t[i]): a weight per element. out must not overlap t.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, const detail::anim_nondeduced<T>* t, quat<T>* out,
           std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::aos_in_place_or_disjoint(out, a, n) && detail::aos_in_place_or_disjoint(out, b, n));
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, t, n));
    detail::slerp_kernel<T>(detail::aos_in<T>{a}, detail::aos_in<T>{b}, detail::weights<T>{t},
                            detail::aos_out<T>{out}, n);
}

/// The structure-of-arrays form of slerp(a, b, t, out, n).
template <class T>
void slerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           detail::anim_nondeduced<T> t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::slerp_kernel<T>(detail::soa_in<T>{a}, detail::soa_in<T>{b}, detail::one_weight<T>{t},
                            detail::soa_out<T>{out}, n);
}

/// The structure-of-arrays form of slerp(a, b, t, out, n) with a weight per element.
template <class T>
void slerp(detail::anim_nondeduced<quat_arrays<const T>> a, detail::anim_nondeduced<quat_arrays<const T>> b,
           const detail::anim_nondeduced<T>* t, quat_arrays<T> out, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::all_unit<T>(a, n) && detail::all_unit<T>(b, n));
    HAMILTON_ASSERT(detail::soa_distinct(a, n) && detail::soa_distinct(b, n) && detail::soa_distinct<T>(out, n));
    HAMILTON_ASSERT(detail::soa_in_place_or_disjoint<T>(out, a, n) && detail::soa_in_place_or_disjoint<T>(out, b, n));
    detail::slerp_kernel<T>(detail::soa_in<T>{a}, detail::soa_in<T>{b}, detail::weights<T>{t},
                            detail::soa_out<T>{out}, n);
}

// Skinning palettes: bone i's rotation q[i] (any non-zero q: to_mat3 divides by |q|²),
// translation t[i] and optional scale, as the matrix M = [R S | t] with R = to_mat3(q[i]) and
// S = diag(scale): column j of R times scale_j, one rounding per entry, so the same bits as
// to_mat3(q[i]) with each column scaled (and, without scale, as to_mat4(q[i], t[i])). The output
// must not overlap the inputs.

/// out[i] = to_mat4(q[i], t[i]) for i < n: column-major 4×4 (glm::mat4's and a GLSL mat4's layout).
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, mat4<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n));
    detail::palette<detail::palette_scale::none, detail::palette_layout::mat4_columns, T>(q, t, nullptr, nullptr, out, n);
}

/// As to_mat4(q, t, out, n) with a uniform scale per bone: R * scale[i], then t[i].
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<T>* scale, mat4<T>* out,
             std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n) &&
                    !detail::ranges_overlap(out, n, scale, n));
    detail::palette<detail::palette_scale::uniform, detail::palette_layout::mat4_columns, T>(q, t, scale,  nullptr, out, n);
}

/// As to_mat4(q, t, out, n) with a per-axis scale per bone: R * diag(scale[i]), then t[i].
template <class T>
void to_mat4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<vec3<T>>* scale, mat4<T>* out,
             std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, n, q, n) && !detail::ranges_overlap(out, n, t, n) &&
                    !detail::ranges_overlap(out, n, scale, n));
    detail::palette<detail::palette_scale::per_axis, detail::palette_layout::mat4_columns, T>(q, t, nullptr, scale, out, n);
}

/// The 3×4 row-major palette a GPU skinning buffer takes (three vec4 rows per bone, as a std140 or
/// std430 `vec4 rows[3]` or an HLSL float3x4; the constant bottom row 0 0 0 1 left out):
/// out[12 i + 4 r + c] = M(r, c) of [to_mat3(q[i]) | t[i]], c = 3 the translation. out holds 12 n T.
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, T* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n));
    detail::palette<detail::palette_scale::none, detail::palette_layout::rows3x4, T>(q, t, nullptr, nullptr, out, n);
}

/// to_rows3x4(q, t, out, n) with a uniform scale per bone: [R * scale[i] | t[i]].
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<T>* scale, T* out,
                std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n) &&
                    !detail::ranges_overlap(out, 12 * n, scale, n));
    detail::palette<detail::palette_scale::uniform, detail::palette_layout::rows3x4, T>(q, t, scale, nullptr, out, n);
}

/// to_rows3x4(q, t, out, n) with a per-axis scale per bone: [R * diag(scale[i]) | t[i]].
template <class T>
void to_rows3x4(const quat<T>* q, const vec3<T>* t, const detail::anim_nondeduced<vec3<T>>* scale, T* out,
                std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(out, 12 * n, q, n) && !detail::ranges_overlap(out, 12 * n, t, n) &&
                    !detail::ranges_overlap(out, 12 * n, scale, n));
    detail::palette<detail::palette_scale::per_axis, detail::palette_layout::rows3x4, T>(q, t, nullptr, scale, out, n);
}

/// out[i] = rotate(unit_q[i], in[i]) for i < n in the structure-of-arrays layout: quaternion i is
/// {q.x[i], q.y[i], q.z[i], q.w[i]}, point i is (in_x[i], in_y[i], in_z[i]). The same bits as the
/// array-of-structs rotate(unit_q, in, out, n). Each output array may be its input array (in place);
/// otherwise an output overlaps no input; the arrays of one side are distinct.
template <class T>
void rotate(detail::anim_nondeduced<quat_arrays<const T>> unit_q, const T* in_x, const T* in_y, const T* in_z,
            T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    HAMILTON_ASSERT(detail::soa_distinct(unit_q, n));
    for (std::size_t i = 0; i < n; ++i) {
        HAMILTON_ASSERT(detail::is_unit_quat(quat<T>{unit_q.x[i], unit_q.y[i], unit_q.z[i], unit_q.w[i]}));
    }
    HAMILTON_ASSERT(detail::soa_pairs_aliasing_ok(unit_q, in_x, in_y, in_z, out_x, out_y, out_z, n));
    detail::rotate_pairs_soa<T>(unit_q, in_x, in_y, in_z, out_x, out_y, out_z, n);
}

}  // namespace hamilton
