// SPDX-License-Identifier: MIT
// quat_arrays<T>: quaternions as a structure of arrays, the layout batch.hpp's SoA forms take.
#pragma once

#include <type_traits>

namespace hamilton {

/// Four arrays holding the x, y, z and w components of quaternions (structure of arrays): element i
/// is {x[i], y[i], z[i], w[i]}, the four arrays distinct. T may be const (an input view); a view of
/// T converts to one of const T.
template <class T>
struct quat_arrays {
    T* x;  ///< the x components
    T* y;  ///< the y components
    T* z;  ///< the z components
    T* w;  ///< the w (real) components
    /// The same arrays as a read-only view.
    template <class U = T, class = std::enable_if_t<!std::is_const_v<U>>>
    constexpr operator quat_arrays<const U>() const noexcept {
        return {x, y, z, w};
    }
};

}  // namespace hamilton
