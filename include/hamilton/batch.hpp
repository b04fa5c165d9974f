// SPDX-License-Identifier: MIT
// Batch rotation: one rotation applied to many points (array of structs or structure of arrays),
// and many (rotation, point) pairs. Conventions as in quat.hpp.
// The loops are in detail/batch_kernels.hpp (which says why they look the way they do).
#pragma once

#include <cstddef>

#include "config.hpp"
#include "detail/batch_kernels.hpp"
#include "mat3.hpp"
#include "quat.hpp"
#include "rotation.hpp"
#include "vec3.hpp"

namespace hamilton {

/// out[i] = to_mat3(q) * in[i] for i < n: every point rotated by q (q p q^-1). in == out is allowed;
/// otherwise the arrays must not overlap. q need not be unit: to_mat3 divides by |q|², so this is the
/// rotation of q / |q| (the single-point rotate(q, v) assumes a unit q); zero q gives NaN. Agrees
/// with rotate(unit_q, in[i]) to a few ulps (the matrix and the quaternion form round differently).
template <class T>
void rotate(const quat<T>& q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate, T>(to_mat3(q), {}), in, out, n);
}

/// The structure-of-arrays form of rotate(q, in, out, n): (out_x[i], out_y[i], out_z[i]) =
/// to_mat3(q) * (in_x[i], in_y[i], in_z[i]). Each output array may be the same array as its input
/// (in place); otherwise an output must not overlap an input. The three arrays of one side are distinct.
template <class T>
void rotate(const quat<T>& q, const T* in_x, const T* in_y, const T* in_z, T* out_x, T* out_y, T* out_z,
            std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate, T>(to_mat3(q), {}), in_x, in_y, in_z,
                         out_x, out_y, out_z, n);
}

/// out[i] = to_mat3(q) * in[i] + translation: the rigid transform "rotate by q, then translate"
/// (as transform_point(to_mat4(q, translation), p)). Aliasing as rotate(q, in, out, n).
template <class T>
void transform(const quat<T>& q, const vec3<T>& translation, const vec3<T>* in, vec3<T>* out,
               std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::transform, T>(to_mat3(q), translation), in,
                         out, n);
}

/// The structure-of-arrays form of transform(q, translation, in, out, n).
template <class T>
void transform(const quat<T>& q, const vec3<T>& translation, const T* in_x, const T* in_y, const T* in_z,
               T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::transform, T>(to_mat3(q), translation), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = center + to_mat3(q) * (in[i] - center): every point rotated about center (section 13),
/// as rotate_about(q, in[i], center). Aliasing as rotate(q, in, out, n).
template <class T>
void rotate_about(const quat<T>& q, const vec3<T>& center, const vec3<T>* in, vec3<T>* out,
                  std::size_t n) noexcept {
    detail::dispatch_aos(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(q), center), in,
                         out, n);
}

/// The structure-of-arrays form of rotate_about(q, center, in, out, n).
template <class T>
void rotate_about(const quat<T>& q, const vec3<T>& center, const T* in_x, const T* in_y, const T* in_z,
                  T* out_x, T* out_y, T* out_z, std::size_t n) noexcept {
    detail::dispatch_soa(detail::point_map<detail::batch_op::rotate_about, T>(to_mat3(q), center), in_x,
                         in_y, in_z, out_x, out_y, out_z, n);
}

/// out[i] = rotate(unit_q[i], in[i]) for i < n, the same formula and so the same results as the
/// single-point rotate(). in == out is allowed; otherwise out overlaps neither in nor unit_q.
template <class T>
void rotate(const quat<T>* unit_q, const vec3<T>* in, vec3<T>* out, std::size_t n) noexcept {
    HAMILTON_ASSERT(!detail::ranges_overlap(unit_q, n, out, n));
    if (in == out) return detail::rotate_pairs_inplace(unit_q, out, n);
    HAMILTON_ASSERT(!detail::ranges_overlap(in, n, out, n));
    detail::rotate_pairs(unit_q, in, out, n);
}

}  // namespace hamilton
