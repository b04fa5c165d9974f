// SPDX-License-Identifier: MIT
// Internal: the machinery behind random.hpp: a uniform number in [0, 1). Includes <random> only
// because random.hpp does.
#pragma once

#include <limits>
#include <random>

namespace hamilton::detail {

// A uniform number in [0, 1) from a uniform random bit generator.
template <class T, class Generator>
T canonical(Generator& g) noexcept {
    const T u = std::generate_canonical<T, std::numeric_limits<T>::digits>(g);
    // Some standard libraries can return 1 (LWG 2524); keep the interval half-open.
    return u < T(1) ? u : T(1) - std::numeric_limits<T>::epsilon() / T(2);
}

}  // namespace hamilton::detail
