// SPDX-License-Identifier: MIT
// Compiled by CTest under -ffast-math, -Ofast and -ffinite-math-only (tests/accuracy/CMakeLists.txt):
// it must compile with no macro, and fail with hamilton's #error when HAMILTON_REFUSE_FAST_MATH is
// defined.
#include <hamilton/hamilton.hpp>

int main() {
    const hamilton::quatf q = hamilton::normalize(hamilton::quatf{1, 2, 3, 4});
    return hamilton::length(q) > 0.5f ? 0 : 1;
}
