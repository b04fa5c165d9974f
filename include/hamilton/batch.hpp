// SPDX-License-Identifier: MIT
// Batch rotation: one rotation applied to many points (array of structs or structure of arrays),
// and many (rotation, point) pairs. Conventions as in quat.hpp.
// The loops are in detail/batch_kernels.hpp (which says why they look the way they do).
#pragma once

#include <cstddef>

#include "config.hpp"
#include "detail/batch_kernels.hpp"
#include "detail/traits.hpp"
#include "mat3.hpp"
#include "quat.hpp"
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

/// out[i] = rotate(unit_q[i], in[i]) for i < n, the same formula and so the same results as the
/// single-point rotate(), bit for bit. in == out is allowed; otherwise out overlaps neither in nor
/// unit_q. Each unit_q[i] is HAMILTON_ASSERT-checked (a separate loop, gone when assertions are off).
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

}  // namespace hamilton
