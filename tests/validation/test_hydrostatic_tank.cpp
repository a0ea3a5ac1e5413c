// Hydrostatic tank, single phase, 2 s at rest (docs/cases.md 3.1 with one fluid).
// Reference: the exact hydrostatic pressure p = rho g (y_s - y) (HydrostaticReference).
// Bounds: L2 relative pressure error < 2 %, max|u| / sqrt(g H) < 1e-3, and no
// particle leaves the tank (the scene's domain is the tank, so the run guard would stop the
// run; completed == true says none did).
#include <catch2/catch.hpp>

#include "tests/support/run_case.hpp"

using namespace fipsph;

TEST_CASE("hydrostatic tank stays at rest with the exact pressure for 2 s", "[validation][hydrostatic]") {
  const RunSummary s = testing::runCase(testing::experimentScene("hydrostatic_tank"), {}, "hydrostatic_tank");
  INFO(formatSummary(s));
  REQUIRE(s.completed);
  CHECK(s.simulatedTime == Approx(2.0));
  CHECK(testing::errorOf(s, "pressure_l2_error_max") < 0.02);
  CHECK(testing::errorOf(s, "speed_ratio_max") < 1e-3);
}
