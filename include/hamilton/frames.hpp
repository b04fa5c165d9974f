// SPDX-License-Identifier: MIT
// Coordinate systems (source document section 2) and exact conversion of points, rotations and
// transforms between them.
//
// A coordinate system is described by which signed world axis points right, up and forward, where
// forward is the way a model's front faces (a character walks that way; a camera looks that way in
// systems whose cameras and models agree) and right is that model's own right hand. Handedness
// follows: with right × up pointing backward in the physical world, a system in which
// det(right, up, forward) = +1 is left-handed, and one with -1 is right-handed.
//
// The presets (checked against each tool's own conversion code in tests/test_frames.cpp):
//   unity    right +X, up +Y, forward +Z  left-handed   (transform.forward is +Z)
//   unreal   right +Y, up +Z, forward +X  left-handed   (an actor's forward vector is +X)
//   blender  right -X, up +Z, forward -Y  right-handed  (the Front view, numpad 1, looks along +Y
//            at a model's front, so the front faces -Y; Blender's glTF importer maps glTF +Z to -Y)
//   gltf     right -X, up +Y, forward +Z  right-handed  (glTF 2.0 spec: "the front of a glTF asset
//            faces +Z"; glTF cameras, like OpenGL's, look along -Z: use opengl for them)
//   opengl   right +X, up +Y, forward -Z  right-handed  (eye space: the camera looks along -Z)
//   directx  right +X, up +Y, forward +Z  left-handed   (DirectXMath's *LH view space)
// The source document's picture of Blender ("x comes out of the screen toward you, y right, z up")
// is Blender's Right view (numpad 3), which looks along -X; it is the same right-handed system.
//
// Converting from system A to system B is the orthogonal basis change M = B_axes A_axesᵀ, a signed
// permutation, so every conversion here is exact (it only moves and negates components). A point or
// direction maps to M v; a rotation (w, v) maps to (w, det(M) M v), because the rotation axis is an
// axial vector; a rotation matrix R maps to M R Mᵀ. Converted rotations move converted points
// exactly as the originals move the originals.
#pragma once

#include <cstddef>

#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "vec3.hpp"
#include "detail/frames_impl.hpp"

namespace hamilton {

/// A world axis with a sign.
enum class signed_axis : unsigned char { pos_x, neg_x, pos_y, neg_y, pos_z, neg_z };

/// Which way a positive rotation looks to turn, given a system's physical right/up/forward.
enum class handedness : unsigned char { left, right };

/// A coordinate system: the signed world axes that point right, up and forward (see the top of
/// frames.hpp for what forward means). Valid when the three lie on different world axes.
struct coordinate_system {
    signed_axis right;
    signed_axis up;
    signed_axis forward;

    friend constexpr bool operator==(const coordinate_system& a, const coordinate_system& b) noexcept {
        return a.right == b.right && a.up == b.up && a.forward == b.forward;
    }
    friend constexpr bool operator!=(const coordinate_system& a, const coordinate_system& b) noexcept {
        return !(a == b);
    }
};

/// The named systems (see the top of frames.hpp for the sources).
namespace coordinate_systems {
inline constexpr coordinate_system unity{signed_axis::pos_x, signed_axis::pos_y, signed_axis::pos_z};
inline constexpr coordinate_system unreal{signed_axis::pos_y, signed_axis::pos_z, signed_axis::pos_x};
inline constexpr coordinate_system blender{signed_axis::neg_x, signed_axis::pos_z, signed_axis::neg_y};
inline constexpr coordinate_system gltf{signed_axis::neg_x, signed_axis::pos_y, signed_axis::pos_z};
inline constexpr coordinate_system opengl{signed_axis::pos_x, signed_axis::pos_y, signed_axis::neg_z};
inline constexpr coordinate_system directx{signed_axis::pos_x, signed_axis::pos_y, signed_axis::pos_z};
}  // namespace coordinate_systems

/// The unit vector of a signed axis, e.g. neg_y -> (0, -1, 0).
template <class T>
constexpr vec3<T> to_vector(signed_axis a) noexcept {
    vec3<T> v;
    detail::put(v, a, T(1));
    return v;
}

/// True when right, up and forward lie on three different world axes.
constexpr bool is_valid(const coordinate_system& s) noexcept {
    const int r = detail::axis_index(s.right), u = detail::axis_index(s.up), f = detail::axis_index(s.forward);
    return r != u && u != f && r != f;
}

/// det(right, up, forward): +1 or -1 for a valid system (0 for an invalid one).
constexpr int orientation_sign(const coordinate_system& s) noexcept {
    const vec3<double> r = to_vector<double>(s.right), u = to_vector<double>(s.up),
                       f = to_vector<double>(s.forward);
    return static_cast<int>(dot(r, cross(u, f)));
}

/// Left-handed when det(right, up, forward) = +1 (Unity, Unreal, DirectX), right-handed when -1
/// (Blender, glTF, OpenGL). Precondition: is_valid(s).
constexpr handedness handedness_of(const coordinate_system& s) noexcept {
    return orientation_sign(s) > 0 ? handedness::left : handedness::right;
}

/// The basis change M taking coordinates in `from` to coordinates in `to` (a signed permutation:
/// M maps from.right to to.right, from.up to to.up, from.forward to to.forward). Both valid.
template <class T>
constexpr mat3<T> basis_change(const coordinate_system& from, const coordinate_system& to) noexcept {
    auto image = [&](signed_axis world) {  // where `from`'s world axis goes
        vec3<T> e = to_vector<T>(world), out;
        detail::put(out, to.right, detail::along(e, from.right));
        detail::put(out, to.up, detail::along(e, from.up));
        detail::put(out, to.forward, detail::along(e, from.forward));
        return out;
    };
    return {image(signed_axis::pos_x), image(signed_axis::pos_y), image(signed_axis::pos_z)};
}

/// A point, direction, velocity or any other polar vector given in `from`, in `to`'s coordinates:
/// M v, exact (components are only moved and negated). Both systems valid.
template <class T>
constexpr vec3<T> convert(const vec3<T>& v, const coordinate_system& from, const coordinate_system& to) noexcept {
    vec3<T> out;
    detail::put(out, to.right, detail::along(v, from.right));
    detail::put(out, to.up, detail::along(v, from.up));
    detail::put(out, to.forward, detail::along(v, from.forward));
    return out;
}

/// An axial vector (angular velocity, torque, a rotation axis) given in `from`, in `to`'s
/// coordinates: det(M) M v, so it flips when the handedness changes. Exact.
template <class T>
constexpr vec3<T> convert_axial(const vec3<T>& v, const coordinate_system& from, const coordinate_system& to) noexcept {
    const vec3<T> m = convert(v, from, to);
    return orientation_sign(from) == orientation_sign(to) ? m : -m;
}

/// The same physical rotation expressed in `to`'s coordinates: (w, det(M) M v) for q = (v, w), the
/// quaternion of M R Mᵀ. convert(q) rotates convert(p) to convert(rotate(q, p)). Exact.
template <class T>
constexpr quat<T> convert(const quat<T>& q, const coordinate_system& from, const coordinate_system& to) noexcept {
    return {convert_axial(vector_part(q), from, to), q.w};
}

/// A linear map given in `from` (rotation, scale, inertia tensor), in `to`'s coordinates: M A Mᵀ. Exact.
template <class T>
constexpr mat3<T> convert(const mat3<T>& a, const coordinate_system& from, const coordinate_system& to) noexcept {
    // Column j of A Mᵀ is A applied to Mᵀ e_j, a signed unit vector, i.e. ± a column of A (selected,
    // not multiplied out, so no 0 · x terms); then M maps it.
    auto column = [&](signed_axis world) {
        const vec3<T> s = convert(to_vector<T>(world), to, from);
        const vec3<T> c = s.x != T(0) ? a.column(0) * s.x : s.y != T(0) ? a.column(1) * s.y : a.column(2) * s.z;
        return convert(c, from, to);
    };
    return {column(signed_axis::pos_x), column(signed_axis::pos_y), column(signed_axis::pos_z)};
}

/// An affine transform (bottom row 0 0 0 1) given in `from`, in `to`'s coordinates: linear part
/// M A Mᵀ, translation M t. transform_point(convert(m), convert(p)) == convert(transform_point(m, p)).
template <class T>
constexpr mat4<T> convert(const mat4<T>& m, const coordinate_system& from, const coordinate_system& to) noexcept {
    return mat4<T>(convert(m.linear(), from, to), convert(m.translation(), from, to));
}

}  // namespace hamilton
