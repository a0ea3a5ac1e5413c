// The growth factor of one step at rest (fipsph growth; docs/method.md section 15).
// References: a fluid at rest under gravity is a stable equilibrium (any perturbation's
// kinetic energy must not grow); the single-phase step map damps it (factor < 1). What the
// two-phase treatments do is locked at the measured values (docs/results-multiphase.md):
// FIP's rows hold the column exactly; at 1:1000 the step map at rest grows perturbations by
// 1.051 per step with the continuation row (the default), 1.0044 with its heavy_side = pair and
// 1.012 with the flux-balance row and its FIP term of the consistent correction (150
// iterations, Courant 0.1).
#include <catch2/catch.hpp>

#include "app/run/growth.hpp"
#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;

namespace {
GrowthResult growth(const std::string& scene, std::vector<std::string> overrides, int iterations) {
  const Scene s = loadScene(scene, overrides);
  GrowthOptions o;
  o.iterations = iterations;
  return measureGrowth(s, o);
}
// the lock is on the growth, factor - 1
void checkLockedGrowth(double factor, double locked) { testing::checkLocked(factor - 1.0, locked - 1.0); }
}  // namespace

TEST_CASE("growth: a single-phase tank at rest damps perturbations", "[validation][growth]") {
  const GrowthResult r = growth(testing::experimentScene("hydrostatic_tank"), {}, 60);
  INFO("factor " << r.factor);
  CHECK(r.factor < 1.0);
}

TEST_CASE("growth: FIP column 1:1000 at rest grows 1.051 per step at Courant 0.1 as locked", "[validation][growth]") {
  const GrowthResult r = growth(testing::experimentScene("hydrostatic_column"), {}, 150);
  WARN("FIP column growth factor per step " << r.factor << ", heavy-phase share " << r.phaseShare.at(0));
  checkLockedGrowth(r.factor, 1.0514);
  CHECK(r.phaseShare.at(0) > 0.9);  // the mode's kinetic energy is in the heavy phase
  const GrowthResult fb = growth(testing::experimentScene("hydrostatic_column"), {"interface.options.row=flux_balance"}, 150);
  WARN("FIP flux_balance column growth factor per step " << fb.factor);
  checkLockedGrowth(fb.factor, 1.0123);
  // heavy_side = pair: the heavy rows see the light phase through their own pairs (an M-matrix
  // row), the light rows through the FIPs; interface-aware plain multiphase, every pair through
  // its own continuation, grows 1.014
  const GrowthResult hp =
      growth(testing::experimentScene("hydrostatic_column"), {"interface.options.heavy_side=pair"}, 150);
  WARN("FIP heavy_side=pair column growth factor per step " << hp.factor);
  checkLockedGrowth(hp.factor, 1.0044);
  const GrowthResult ia = growth(testing::experimentScene("hydrostatic_column"),
                                 {"interface.model=plain_multiphase", "interface.options.interface_coefficient=interface_aware"}, 150);
  WARN("interface-aware plain multiphase column growth factor per step " << ia.factor);
  checkLockedGrowth(ia.factor, 1.0141);
}

// The same map with every iteration started from the rest positions (velocities only): the
// projection at fixed geometry removes energy for FIP as for single phase, so the growth
// above comes from how displaced particles change the operators (docs/results-multiphase.md).
TEST_CASE("growth: FIP column 1:1000 with velocities only is stable", "[validation][growth]") {
  const Scene s = loadScene(testing::experimentScene("hydrostatic_column"), {});
  GrowthOptions o;
  o.iterations = 150;
  o.restPositions = true;
  const GrowthResult r = measureGrowth(s, o);
  WARN("FIP column growth factor per step, velocities only: " << r.factor);
  CHECK(r.factor < 1.0);
}

// Near density ratio 1 FIP's rest state is far less stable (docs/results-multiphase.md): its
// half-links k/(theta rho) depend on theta at any ratio, and the interface distance phi is
// estimated from the other-phase share, first-order noisy off the lattice. Measured (150
// iterations): 1.012 at 1:1000, 1.015 at 1:100, 1.052 at 1000:500, 1.138 at 1000:999; a 10 s
// column run reaches speed ratio 2.2e-3 at 1000:500 and 0.72 at 1000:900, while
// interface-aware plain multiphase stays at round-off (3e-11 at 1000:500).
TEST_CASE("growth: FIP column 1000:500 at rest grows 1.019 per step and flux_balance 1.052 as locked", "[validation][growth]") {
  const GrowthResult r = growth(testing::experimentScene("hydrostatic_column"), {"fluids.1.density=500"}, 150);
  WARN("FIP column 1000:500 growth factor per step " << r.factor);
  checkLockedGrowth(r.factor, 1.0190);
  const GrowthResult fb =
      growth(testing::experimentScene("hydrostatic_column"), {"fluids.1.density=500", "interface.options.row=flux_balance"}, 150);
  checkLockedGrowth(fb.factor, 1.0523);
}

// The continuation row near ratio 1: the rest state is stable (measured 0.99987 at 1000:900,
// 0.99966 at 1000:999, against 1.138 for the flux-balance row at 1000:999).
TEST_CASE("growth: FIP column 1000:999 at rest is stable", "[validation][growth]") {
  const GrowthResult r = growth(testing::experimentScene("hydrostatic_column"), {"fluids.1.density=999"}, 150);
  WARN("FIP column 1000:999 growth factor per step " << r.factor);
  CHECK(r.factor < 1.0);
}
