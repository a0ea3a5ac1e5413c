// Standing capillary wave between two layers in a closed box, no gravity (docs/cases.md 3.10), at
// the CI size (d = 0.025 m, a0 = 0.04 m, La = 1000, 1000:1, two periods). Reference: the linear
// dispersion relation with surface tension (Lamb, Hydrodynamics, art. 267) and the normal mode of
// Prosperetti's viscous initial-value solution (Phys. Fluids 24 (1981) 1217), computed in the code.
//
// The bounds of the case (period and damping within 5 % of Prosperetti's) are not met by either
// treatment: the continuum surface force's spurious currents (max |u| mu / sigma 0.02-0.05 on
// the static drop, not shrinking with d) are as fast as the wave itself at this Laplace number,
// and the force's work over the run is many times the surface energy the wave can release
// (docs/results-surface-tension.md, "Capillary wave"). Locked at the measured values. The scene
// starts from the lattice bent to follow the interface (lattice.stream_function). With the
// Laplace jump and the curvature averaged 16 times, the work is about the wave's surface energy
// and the first quarter period follows Prosperetti's curve, but the wave overshoots to -1.2 a0 and
// then stays below zero (one crossing in two periods): the interface turns piecewise straight,
// and the curvature of straight pieces is zero. Also locked. At 1000:999 the same jump form
// meets the period bound (asserted); its damping is 42 % high (locked).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;
using fipsph::testing::checkLocked;

namespace {
const RunSummary& wave(const std::string& model) {
  return testing::runCaseOnce(testing::experimentScene("capillary_wave"), {"interface.model=" + model},
                              "capillary_wave_" + model);
}
// 1000:999 (one kinematic viscosity), the Laplace jump, 16 passes, three periods.
const RunSummary& jumpWaveNearOne() {
  return testing::runCaseOnce(testing::experimentScene("capillary_wave"),
                              {"fluids.1.density=999", "fluids.1.viscosity=9.99", "time.end=10.5",
                               "effects.surface_tension.form=jump", "effects.surface_tension.curvature_passes=16"},
                              "capillary_wave_999_fip_jump_16");
}
const RunSummary& jumpWave() {
  return testing::runCaseOnce(testing::experimentScene("capillary_wave"),
                              {"effects.surface_tension.form=jump", "effects.surface_tension.curvature_passes=16"},
                              "capillary_wave_fip_jump_16");
}
// The surface energy the wave holds at rest against a flat interface, sigma a0^2 k^2 L / 4 [J/m]
// (L = 1 m, k = pi / L, sigma = 100 N/m), over which the surface force's work over the run
// is reported: at most 1 for a force that only releases the wave's surface energy.
double workOverSurfaceEnergy(const RunSummary& s) {
  const double a0 = testing::errorOf(s, "wave_amplitude_initial"), k = std::numbers::pi, sigma = 100.0;
  return testing::statisticOf(s, "energy_other_effects_total") / (sigma * a0 * a0 * k * k / 4.0);
}
}  // namespace

TEST_CASE("capillary wave: the reference periods and damping at the CI scene", "[validation][capillary]") {
  const RunSummary& s = wave("fip");
  INFO(formatSummary(s));
  // inviscid, finite depth: omega0^2 = sigma k^3 / ((rho1 + rho2) coth(pi)) for h1 = h2 = 1 m
  const double k = std::numbers::pi;
  const double omega0 = std::sqrt(100.0 * k * k * k / (1001.0 / std::tanh(k)));
  CHECK(testing::errorOf(s, "wave_period_exact") == Approx(2.0 * std::numbers::pi / omega0).epsilon(1e-6));
  // Prosperetti's normal mode at nu = 0.01 m^2/s: slower and damped by about 2 nu k^2 = 0.197 1/s
  // less the O(sqrt(nu)) term (test_capillary_wave_reference.cpp); the values as numpy's roots of
  // the same quartic give them
  CHECK(testing::errorOf(s, "wave_period_viscous") > testing::errorOf(s, "wave_period_exact"));
  CHECK(testing::errorOf(s, "wave_period_viscous") == Approx(3.6444).epsilon(1e-4));
  CHECK(testing::errorOf(s, "wave_damping_rate_exact") == Approx(0.16342).epsilon(1e-4));
  CHECK(testing::errorOf(s, "wave_damping_rate_exact") < 2.0 * 0.01 * k * k);
}

TEST_CASE("capillary wave FIP 1000:1: completes with the wave lost in the work of the surface force as locked",
          "[validation][capillary]") {
  const RunSummary& s = wave("fip");
  INFO(formatSummary(s));
  REQUIRE(s.completed);
  checkLocked(workOverSurfaceEnergy(s), 36.1);
  checkLocked(testing::errorOf(s, "wave_period"), 4.78);
}

TEST_CASE("capillary wave plain multiphase 1000:1: completes without a zero crossing as locked",
          "[validation][capillary]") {
  const RunSummary& s = wave("plain_multiphase");
  INFO(formatSummary(s));
  REQUIRE(s.completed);
  checkLocked(workOverSurfaceEnergy(s), 27.0);
  // a(t) rises to 1.6 a0 by t = 1.8 s and to 1.9 a0 at 5.8 s: no crossing in two periods
  CHECK(testing::errorOf(s, "wave_crossings") == 0.0);
}

TEST_CASE("capillary wave FIP with the Laplace jump and 16 curvature passes: the work near the surface energy and one crossing as locked",
          "[validation][capillary]") {
  const RunSummary& s = jumpWave();
  INFO(formatSummary(s));
  REQUIRE(s.completed);
  checkLocked(workOverSurfaceEnergy(s), 1.15);
  // the first crossing at 0.98 s, where Prosperetti's is at 0.95 s; none after
  CHECK(testing::errorOf(s, "wave_crossings") == 1.0);
}

TEST_CASE("capillary wave FIP 1000:999 with the Laplace jump and 16 curvature passes: the period within 5 % of "
          "Prosperetti's, the damping high as locked",
          "[validation][capillary]") {
  const RunSummary& s = jumpWaveNearOne();
  INFO(formatSummary(s));
  REQUIRE(s.completed);
  // the case's bound on the period, against Prosperetti's normal mode (5.620 s at 1000:999)
  CHECK(std::abs(testing::errorOf(s, "wave_period_viscous_error")) < 0.05);
  CHECK(testing::errorOf(s, "wave_crossings") >= 3.0);
  // the damping is not within 5 %: 0.211 1/s against 0.148 1/s
  checkLocked(testing::errorOf(s, "wave_damping_rate"), 0.211);
  CHECK(workOverSurfaceEnergy(s) < 1.0);  // the jump releases no more than the wave's surface energy
}
