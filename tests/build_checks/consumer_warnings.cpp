// SPDX-License-Identifier: MIT
// Compiled, never run: every public function of hamilton, instantiated for float, double and long
// double, in a TU built with the warning flags a strict consumer uses (tests/CMakeLists.txt:
// -Werror -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wdouble-promotion -Wfloat-equal
// -Wold-style-cast -Wundef -Wcast-align -Wshadow -Wnull-dereference). A warning from a header fails
// the build. The user-side code here takes care to raise none itself.
#include <hamilton/hamilton.hpp>
#include <hamilton/constants.hpp>
#include <hamilton/io.hpp>
#include <hamilton/iostream.hpp>
#include <hamilton/random.hpp>
#include <hamilton/glm.hpp>
#include <hamilton/format.hpp>

#include <cstddef>
#include <optional>
#include <random>
#include <sstream>
#include <string>

namespace consumer {

using namespace hamilton;

template <class T>
T use_all(std::mt19937& gen) {
    T acc(0);
    const quat<T> a{T(0.1), T(0.2), T(0.3), T(0.9)}, b(vec3<T>{T(0.5), T(-0.5), T(0.5)}, T(0.5));
    const quat<T> id{}, r = quat<T>::real(T(2)), p = quat<T>::pure(vec3<T>{T(1), T(0), T(0)});
    const quat<float> narrowed(a);
    const vec3<T> u{T(1), T(2), T(3)}, v{T(-3), T(1), T(0.5)};
    const quat<T> sum = +a - -b + a * b - a / b + a * T(2) + T(2) * a - a / T(2) + 2 * a + a * 2 + T(1) / a;
    acc += real_part(sum) + vector_part(sum).x + dot(a, b) + length_squared(a) + length(a) + real_part(conjugate(a));
    acc += real_part(normalize(a)) + try_normalize(b).value_or(id).w + real_part(inverse(a)) +
           try_inverse(b).value_or(id).w + real_part(right_divide(a, b)) + real_part(left_divide(a, b));
    acc += (a == b ? T(1) : T(0)) + (a != b ? T(1) : T(0)) + r.w + p.x + static_cast<T>(narrowed.w);
    acc += dot(u, v) + cross(u, v).x + length_squared(u) + length(u) + normalize(u).x +
           (u + v - u * T(2) + T(2) * v - u / T(3) - -v).y + (u == v ? T(1) : T(0)) + (u != v ? T(1) : T(0));
    // The type and its algebra: matrices.
    const mat3<T> m = to_mat3(a), mt = transpose(m), mr = from_rows(u, v, cross(u, v));
    const mat4<T> m4 = to_mat4(a, u), m4b = to_mat4(b);
    acc += m(0, 1) + m.column(1).y + m.row(2).x + (m * mt)(0, 0) + (m * u).z + determinant(mr) +
           (m == mt ? T(1) : T(0)) + (m != mt ? T(1) : T(0));
    acc += (m4 * m4b)(1, 2) + transform_point(m4, u).x + (m4 == m4b ? T(1) : T(0)) + (m4 != m4b ? T(1) : T(0));
    // functions.hpp
    acc += real_part(exp(a)) + real_part(log(a)) + real_part(pow(a, T(0.5))) + real_part(sqrt(a));
    // rotation.hpp
    const axis_angle<T> aa = to_axis_angle(a);
    acc += real_part(from_axis_angle(u, T(0.5))) + aa.angle + aa.axis.x + rotate(a, u).x + rotate_sandwich(b, u).y +
           rotate_about(a, u, v).z + from_mat3(m).w + try_from_mat3(m).value_or(id).w + real_part(from_to(u, v)) +
           real_part(look_rotation(u, v, look_axis::minus_z)) + real_part(look_rotation(u, v, look_axis::plus_z)) +
           angle_between(a, b) + (same_rotation(a, b, T(0.1)) ? T(1) : T(0));
    const swing_twist_parts<T> st = swing_twist(a, u);
    acc += real_part(st.swing) + real_part(st.twist);
    // euler.hpp
    const euler_angles<T> e{T(0.1), T(0.2), T(0.3)};
    for (euler_order o : {euler_order::xyz, euler_order::zxz})
        for (euler_frame f : {euler_frame::extrinsic, euler_frame::intrinsic}) {
            const euler_result<T> er = to_euler(from_euler(e, o, f), o, f);
            acc += er.angles.a0 + (er.gimbal_lock ? T(1) : T(0)) + to_euler_closest(a, o, f, e).angles.a1 +
                   (is_proper_euler(o) ? T(1) : T(0)) + (er.angles == e ? T(1) : T(0));
        }
    const euler_convention c = conventions::aerospace_yaw_pitch_roll;
    acc += real_part(from_euler(e, c)) + to_euler(a, c).angles.a2 + to_euler_closest(a, c, e).angles.a0;
    acc += real_part(from_euler(e, conventions::blender_xyz)) + real_part(from_euler(e, conventions::unity_zxy));
    acc += real_part(from_yaw_pitch_roll(yaw_pitch_roll<T>{T(1), T(0.5), T(0.25)})) + to_yaw_pitch_roll(a).pitch;
    acc += real_part(from_unity_euler_deg(u)) + to_unity_euler_deg(a).x;
    acc += real_part(from_unreal_rotator(unreal_rotator<T>{T(10), T(20), T(30)})) + to_unreal_rotator(a).yaw;
    acc += real_part(from_blender_euler(u)) + to_blender_euler(a).z;
    // interpolation.hpp
    acc += real_part(slerp(a, b, T(0.5))) + real_part(slerp_no_flip(a, b, T(0.5))) + real_part(nlerp(a, b, T(0.5))) +
           real_part(nlerp_no_flip(a, b, T(0.5))) + real_part(squad_tangent(a, b, id)) +
           real_part(squad(a, b, id, a, T(0.25))) + real_part(integrate_world_angular_velocity(a, u, T(0.01))) +
           real_part(integrate_local_angular_velocity(a, u, T(0.01))) + real_part(random_rotation<T>(gen));
    // interpolation.hpp and rotation.hpp: rotation vectors, angular velocity, the rotation spline.
    const quat<T> keys[3] = {id, normalize(a), normalize(b)};
    const T times[3] = {T(0), T(1), T(2)};
    acc += real_part(canonical(a)) + to_rotation_vector(a).x + real_part(from_rotation_vector(u)) +
           world_angular_velocity(id, normalize(a), T(0.5)).y + local_angular_velocity(id, normalize(a), T(0.5)).z +
           real_part(rotate_towards(id, normalize(a), T(0.1))) + real_part(rotation_spline(keys, times, 3, T(0.5))) +
           real_part(rotation_spline_segment(keys[0], T(0), keys[1], T(1), keys[2], T(2), id, T(3), T(0.5)));
    acc += pi<T> + radians(T(90)) + degrees(T(1));
    // dualquat.hpp
    const dualquat<T> dq = from_rotation_translation(normalize(a), u), dt = from_translation(v), dq0{};
    const dualquat<T> dsum = dq * dt;
    acc += real_part(dsum.real) + real_part(rotation(dq)) + translation(dq).x + real_part(quaternion_conjugate(dq).dual) +
           real_part(dual_conjugate(dq).dual) + real_part(combined_conjugate(dq).dual) + (is_unit(dq) ? T(1) : T(0)) +
           real_part(normalize(dq).real) + transform_point(dq, u).y + to_mat4(dq)(0, 3) +
           real_part(try_from_mat4(to_mat4(dq)).value_or(dq0).real) + real_part(from_mat4(to_mat4(dq)).real) +
           to_screw(dq).angle + real_part(from_screw(to_screw(dq)).real) + real_part(sclerp(dq, dt, T(0.5)).real) +
           (dq == dt ? T(1) : T(0)) + (dq != dt ? T(1) : T(0));
    const dualquat<T> palette[2] = {dq, dt};
    const T bw[2] = {T(0.5), T(0.5)};
    bone_influence<T> bones[2] = {};
    bones[1].bone[0] = 1;
    bones[0].weight[0] = bones[1].weight[0] = T(1);
    const vec3<T> skin_in[2] = {u, v};
    vec3<T> skin_out[2] = {};
    skin_points(palette, 2, bones, skin_in, skin_out, 2);
    acc += real_part(blend(palette, bw, 2).real) + skin_point(palette, 2, bones[0], u).x + skin_out[1].z;
    // estimation.hpp and decompose.hpp
    const quat<T> samples[2] = {normalize(a), normalize(b)};
    const vec3<T> va[2] = {u, v}, vb[2] = {v, u};
    const alignment<T> al = align_vectors(va, vb, bw, 2);
    acc += real_part(average_rotation(samples, bw, 2)) + real_part(average_rotation(samples, nullptr, 2)) +
           real_part(al.rotation) + al.rssd;
    const std::optional<trs<T>> parts = try_decompose_trs(to_mat4(normalize(a), u));
    acc += parts ? parts->scale.x + to_mat4(*parts)(1, 3) : T(0);
    // frames.hpp
    const coordinate_system from = coordinate_systems::unity, to = coordinate_systems::blender;
    acc += (is_valid(from) ? T(1) : T(0)) + T(orientation_sign(to)) +
           (handedness_of(to) == handedness::right ? T(1) : T(0)) + basis_change<T>(from, to)(0, 0) +
           to_vector<T>(signed_axis::neg_y).y + convert(u, from, to).x + convert_axial(u, from, to).y +
           real_part(convert(a, from, to)) + convert(m, from, to)(1, 1) + convert(m4, from, to)(2, 3);
    // batch.hpp
    vec3<T> pts[20] = {}, out[20] = {};
    T xs[20] = {}, ys[20] = {}, zs[20] = {}, ox[20] = {}, oy[20] = {}, oz[20] = {};
    quat<T> qs[20] = {};
    rotate(a, pts, out, 20);
    rotate(a, xs, ys, zs, ox, oy, oz, 20);
    transform(a, u, pts, out, 20);
    transform(a, u, xs, ys, zs, ox, oy, oz, 20);
    rotate_about(a, u, pts, out, 20);
    rotate_about(a, u, xs, ys, zs, ox, oy, oz, 20);
    rotate(qs, pts, out, 20);
    acc += out[3].x + ox[5];
    // batch.hpp: the animation and skinning kernels, AoS and SoA.
    quat<T> qa[20] = {}, qb[20] = {}, qo[20] = {};
    T ts[20] = {}, s1[20] = {}, qx[20] = {}, qy[20] = {}, qz[20] = {}, qw[20] = {}, rows[12 * 20] = {};
    vec3<T> s3[20] = {};
    mat4<T> mats[20] = {};
    const quat_arrays<T> soa{qx, qy, qz, qw}, soa_out{ox, oy, oz, qw};
    // The same six kernels in both layouts (AoS pointers, then quat_arrays).
    const auto blend_kernels = [&ts](auto in_a, auto in_b, auto result) {
        normalize(in_a, result, 20);
        compose(in_a, in_b, result, 20);
        nlerp(in_a, in_b, T(0.5), result, 20);
        nlerp(in_a, in_b, ts, result, 20);
        slerp(in_a, in_b, T(0.5), result, 20);
        slerp(in_a, in_b, ts, result, 20);
    };
    blend_kernels(static_cast<const quat<T>*>(qa), static_cast<const quat<T>*>(qb), qo);
    blend_kernels(quat_arrays<const T>(soa), quat_arrays<const T>(soa), soa_out);
    rotate(soa, xs, ys, zs, ox, oy, oz, 20);
    to_mat4(qa, pts, mats, 20);
    to_mat4(qa, pts, s1, mats, 20);
    to_mat4(qa, pts, s3, mats, 20);
    to_rows3x4(qa, pts, rows, 20);
    to_rows3x4(qa, pts, s1, rows, 20);
    to_rows3x4(qa, pts, s3, rows, 20);
    acc += qo[1].w + mats[2](0, 0) + rows[5] + ox[1];
    // io.hpp
    char buf[max_chars<T>];
    const std::to_chars_result w = to_chars(buf, buf + sizeof buf, a);
    quat<T> back{};
    const from_chars_result rd = from_chars(buf, w.ptr, back);
    const parse_result<T> ps = from_string<T>("1 + 2i - 3.5k");
    acc += real_part(back) + (rd ? T(1) : T(0)) + T(rd.ptr - buf) + ps.value.value_or(id).w + T(ps.offset) +
           T(describe(ps.ec).size()) + T(to_string(a).size());
#if HAMILTON_HAS_FORMAT
    // format.hpp (C++20 with <format>: clang-19 and libc++ in CI).
    acc += T(std::format("{}", a).size()) + T(std::format("{:.3f}", a).size());
#endif
    std::stringstream ss;
    ss << a;
    ss >> back;
    acc += back.w;
    // glm.hpp
    acc += from_glm(to_glm(a)).w + from_glm(to_glm(u)).x + from_glm(to_glm(m))(0, 0) + from_glm(to_glm(m4))(3, 3);
    return acc;
}

}  // namespace consumer

// Not called: the point is the instantiation.
long double consumer_warnings_use_all() {
    std::mt19937 gen(7);
    return static_cast<long double>(consumer::use_all<float>(gen)) +
           static_cast<long double>(consumer::use_all<double>(gen)) + consumer::use_all<long double>(gen);
}
