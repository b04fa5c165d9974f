// SPDX-License-Identifier: MIT
// A uniformly random rotation from the caller's generator. Not included by hamilton.hpp, because
// <random> alone costs more to compile than the rest of the library: include <hamilton/random.hpp>.
// Conventions as in quat.hpp.
#pragma once

#include <cmath>

#include "detail/fp.hpp"
#include "detail/random_impl.hpp"
#include "quat.hpp"

namespace hamilton {

/// A rotation drawn uniformly (Haar measure) from all rotations, using three numbers from the
/// caller's uniform random bit generator (Shoemake's subgroup method). Unit length, any sign of w.
/// Deterministic for a given generator state; no global state. Call as random_rotation<float>(gen).
template <class T, class Generator>
quat<T> random_rotation(Generator& gen) noexcept {
    const T u1 = detail::canonical<T>(gen), u2 = detail::canonical<T>(gen), u3 = detail::canonical<T>(gen);
    const T r1 = std::sqrt(T(1) - u1), r2 = std::sqrt(u1);
    const T a1 = T(2) * detail::pi<T> * u2, a2 = T(2) * detail::pi<T> * u3;
    return {r1 * std::sin(a1), r1 * std::cos(a1), r2 * std::sin(a2), r2 * std::cos(a2)};
}

}  // namespace hamilton
