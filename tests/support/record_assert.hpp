// SPDX-License-Identifier: MIT
// Include FIRST (before any hamilton header) in a test that must see precondition checks fire
// without aborting: HAMILTON_ASSERT then counts failures in assert_failures instead of calling
// assert(). Constant-expression friendly: a passing check evaluates nothing but the condition.
#pragma once

#ifdef HAMILTON_ASSERT
#error "support/record_assert.hpp must come before every hamilton header"
#endif

namespace hamilton::test {
inline int assert_failures = 0;
inline void record_assert_failure() noexcept { ++assert_failures; }
/// The number of HAMILTON_ASSERT failures during f(), which it resets first.
template <class F>
int assert_failures_in(F&& f) {
    assert_failures = 0;
    f();
    return assert_failures;
}
}  // namespace hamilton::test

#define HAMILTON_ASSERT(condition) ((condition) ? void(0) : ::hamilton::test::record_assert_failure())
