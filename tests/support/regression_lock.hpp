// Test helper: a regression lock. A known deviation is asserted as its measured value within
// +-25 % (the runs are deterministic; the margin covers compiler and library differences, not
// changes of the scheme), so that any change, better or worse, turns the test red and the
// docs table and the test are updated together.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>

namespace fipsph::testing {

inline void checkLocked(double measured, double locked) {
  CHECK(measured > locked - 0.25 * std::abs(locked));
  CHECK(measured < locked + 0.25 * std::abs(locked));
}

}  // namespace fipsph::testing
