// SPDX-License-Identifier: MIT
// Internal to batch.hpp: block sizes, the overlap test and the per-point map every batch kernel applies.
#pragma once

#include <cstddef>
#include <cstdint>

#include "../mat3.hpp"
#include "../vec3.hpp"

namespace hamilton {

namespace detail {
// The bulk of every loop runs to a count the compiler can see is a multiple of 16 (the widest
// vector: 16 floats in 512 bits), then a scalar tail does the rest.
inline constexpr std::size_t batch_block = 16;
constexpr std::size_t whole_blocks(std::size_t n) noexcept { return n & ~(batch_block - 1); }

// True when [a, a + na) and [b, b + nb) share a byte (addresses compared as integers, which is
// what every flat-memory target does; used only in assertions).
template <class A, class B>
bool ranges_overlap(const A* a, std::size_t na, const B* b, std::size_t nb) noexcept {
    const auto pa = reinterpret_cast<std::uintptr_t>(a), pb = reinterpret_cast<std::uintptr_t>(b);
    return na != 0 && nb != 0 && pa < pb + nb * sizeof(B) && pb < pa + na * sizeof(A);
}

enum class batch_op { rotate, transform, rotate_about };

// The per-point map x -> M x (rotate), M x + t (transform) or M (x - c) + c (rotate_about), with
// the matrix and vector held in scalars so no store through an output pointer can alias them.
template <batch_op Op, class T>
struct point_map {
    T m0, m1, m2, m3, m4, m5, m6, m7, m8;  // column-major, as mat3::data
    T cx, cy, cz;                          // the translation (transform) or the centre (rotate_about)

    point_map(const mat3<T>& m, const vec3<T>& c) noexcept
        : m0(m.data[0]), m1(m.data[1]), m2(m.data[2]), m3(m.data[3]), m4(m.data[4]), m5(m.data[5]),
          m6(m.data[6]), m7(m.data[7]), m8(m.data[8]), cx(c.x), cy(c.y), cz(c.z) {}

    // Same association as mat3 * vec3: (m0 x + m3 y) + m6 z. V is T, or a vector of T (below).
    template <class V>
    void operator()(V x, V y, V z, V& ox, V& oy, V& oz) const noexcept {
        if constexpr (Op == batch_op::rotate_about) {
            x = x - cx;
            y = y - cy;
            z = z - cz;
        }
        V rx = m0 * x + m3 * y + m6 * z;
        V ry = m1 * x + m4 * y + m7 * z;
        V rz = m2 * x + m5 * y + m8 * z;
        if constexpr (Op != batch_op::rotate) {
            rx = rx + cx;
            ry = ry + cy;
            rz = rz + cz;
        }
        ox = rx;
        oy = ry;
        oz = rz;
    }
};

}  // namespace detail

}  // namespace hamilton
