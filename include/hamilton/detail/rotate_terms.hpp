// SPDX-License-Identifier: MIT
// Internal: rotate()'s formula component by component, shared by rotate() (rotation.hpp) and the
// pairs kernels of batch.hpp, on scalars or GNU vector lanes, so that they give the same bits.
//
// t = 2 (u × v), v' = v + w t + u × t, for u = (x, y, z) and w of a unit quaternion.
// Where the target announces FMA (__FMA__, __ARM_FEATURE_FMA; g++ and clang) the formula is written
// with explicit fused multiply-adds in one fixed order. A plain formula is contracted as the
// compiler pleases, and differently in two inlined copies: rotate(-q, v) and rotate(q, v), or a
// batch and a single call, differed in the last bits. Here nothing is left to contract, and each
// fma multiplies one component of q by one of v or t, so negating q (u, w -> -u, -w) negates t
// exactly and leaves v' exactly as it was. Without FMA every product is rounded, as written.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "fp.hpp"

#if (defined(__FMA__) || defined(__ARM_FEATURE_FMA)) && (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_DETAIL_FMA 1
#else
#define HAMILTON_DETAIL_FMA 0
#endif

namespace hamilton::detail {

// Whether T's formula is the fused one: float and double on FMA targets (x87 long double has no FMA).
template <class T>
inline constexpr bool rotate_fused_for =
    HAMILTON_DETAIL_FMA && (std::is_same_v<T, float> || std::is_same_v<T, double>);

// The formula with every product rounded, operation for operation rotate()'s vec3 form (constant
// evaluation, and every build without FMA). V: T, or a GNU vector of T.
template <class T, class V>
constexpr void rotate_terms_rounded(V x, V y, V z, V w, V vx, V vy, V vz, V& ox, V& oy, V& oz) noexcept {
    const V ax = y * vz, bx = z * vy, ay = z * vx, by = x * vz, az = x * vy, bz = y * vx;
    const V tx = T(2) * (ax - bx), ty = T(2) * (ay - by), tz = T(2) * (az - bz);
    const V wx = w * tx, wy = w * ty, wz = w * tz;
    const V cx = y * tz, dx = z * ty, cy = z * tx, dy = x * tz, cz = x * ty, dz = y * tx;
    ox = vx + wx + (cx - dx);
    oy = vy + wy + (cy - dy);
    oz = vz + wz + (cz - dz);
}

#if HAMILTON_DETAIL_FMA
// a b + c in one rounding, lane by lane: std::fma for a scalar; for a GNU vector on x86 the FMA
// instruction of its width (the builtins that _mm*_fmadd_ps/pd wrap, without <immintrin.h>).
template <class T, class V>
HAMILTON_DETAIL_INLINE V fused(const V& a, const V& b, const V& c) noexcept {
    if constexpr (std::is_same_v<V, T>) {
        return std::fma(a, b, c);
    } else {
#if defined(__x86_64__) || defined(__i386__)
        constexpr bool single = std::is_same_v<T, float>;
        static_assert(single || std::is_same_v<T, double>, "float or double lanes");
        if constexpr (sizeof(V) == 16) {
            if constexpr (single) return __builtin_ia32_vfmaddps(a, b, c);
            else return __builtin_ia32_vfmaddpd(a, b, c);
        }
#if defined(__AVX__)
        else if constexpr (sizeof(V) == 32) {
            if constexpr (single) return __builtin_ia32_vfmaddps256(a, b, c);
            else return __builtin_ia32_vfmaddpd256(a, b, c);
        }
#endif
#if defined(__AVX512F__)
        else if constexpr (sizeof(V) == 64) {
            // Every lane (mask all ones; g++ 12 declares the float builtin's mask short, clang
            // unsigned short), current rounding mode (4, _MM_FROUND_CUR_DIRECTION).
#if defined(__clang__)
            using mask16 = unsigned short;
#else
            using mask16 = short;
#endif
            if constexpr (single) return __builtin_ia32_vfmaddps512_mask(a, b, c, static_cast<mask16>(~0), 4);
            else return __builtin_ia32_vfmaddpd512_mask(a, b, c, static_cast<unsigned char>(0xFF), 4);
        }
#endif
        else
#endif
        {
            V r = c;
            for (std::size_t k = 0; k < sizeof(V) / sizeof(T); ++k) r[k] = std::fma(a[k], b[k], c[k]);
            return r;
        }
    }
}

// The formula in fused multiply-adds: t = 2 fma(-z, vy, y vz), ... (one product of each cross
// product term rounded, the other fused), v' = fma(y, tz, fma(-z, ty, fma(w, tx, vx))), ...
template <class T, class V>
HAMILTON_DETAIL_INLINE void rotate_terms_fused(V x, V y, V z, V w, V vx, V vy, V vz, V& ox, V& oy, V& oz) noexcept {
    const V tx = T(2) * fused<T>(-z, vy, V(y * vz));
    const V ty = T(2) * fused<T>(-x, vz, V(z * vx));
    const V tz = T(2) * fused<T>(-y, vx, V(x * vy));
    ox = fused<T>(y, tz, fused<T>(-z, ty, fused<T>(w, tx, vx)));
    oy = fused<T>(z, tx, fused<T>(-x, tz, fused<T>(w, ty, vy)));
    oz = fused<T>(x, ty, fused<T>(-y, tx, fused<T>(w, tz, vz)));
}
#endif

// The kernels' form: fused for rotate_fused_for<T>, else rounded; rotate() outside constant
// evaluation computes the same.
template <class T, class V>
HAMILTON_DETAIL_INLINE void rotate_terms(V x, V y, V z, V w, V vx, V vy, V vz, V& ox, V& oy, V& oz) noexcept {
#if HAMILTON_DETAIL_FMA
    if constexpr (rotate_fused_for<T>) {
        rotate_terms_fused<T>(x, y, z, w, vx, vy, vz, ox, oy, oz);
        return;
    }
#endif
    rotate_terms_rounded<T>(x, y, z, w, vx, vy, vz, ox, oy, oz);
}

}  // namespace hamilton::detail
