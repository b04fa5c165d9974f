// SPDX-License-Identifier: MIT
// Internal: the default axis tolerance of try_decompose_trs (decompose.hpp).
#pragma once

#include <limits>

#include "fp.hpp"

namespace hamilton::detail {

/// The default largest |cos| between two of m's axes that try_decompose_trs accepts as
/// perpendicular: 2^(-digits/2), float 2.4e-4, double 1.5e-8.
template <class T>
inline constexpr T trs_tolerance = pow2<T>(-std::numeric_limits<T>::digits / 2);

}  // namespace hamilton::detail
