// Hysing et al.'s rising bubble, test case 1 (docs/cases.md 3.9, experiments/hysing_bubble) at
// R = 10 d (3,200 particles, to t = 3 s). Reference: the paper's target values, minimum
// circularity 0.9013 at t = 1.90 s, maximum rise velocity 0.2417 m/s at t = 0.921 s, centroid
// 1.0813 m at t = 3 s (reference rising_bubble, benchmark hysing_1); and the energy law of a
// closed, viscous flow: kinetic plus potential energy cannot rise (the surface energy, least for
// the round bubble of the start, can only take energy).
//
// Asserted: the energy, and for plain multiphase with the default DS the three target values
// within 2 % (the benchmark's bound; measured -1.5 %, +0.5 %, +0.1 %). Locked (docs/results-surface-tension.md):
// the times of the extrema, which the default DS misses (1.29 s and 2.72 s against 0.92 s and
// 1.90 s): DS stalls the bubble from t = 0.45 s, and the stall deepens as d shrinks; with DS on
// positions only (scheme.stabilisation = ds_positions) the times are near the reference's (-2.0 %
// and -1.9 %) and the values overshoot (+9 % rise velocity); split DS (ds_split), which follows
// the rise without the stall up to its maximum (the targets it meets within 2 % asserted); and
// the bubble contour's area change. FIP runs with the case file's viscosity across the
// interface (effects.viscosity.phases = across) and meets all three targets within 2 % with
// every stabilisation here (asserted; measured with DS -1.8 %, -0.9 %, -0.1 %; split DS -1.8 %,
// -1.8 %, +0.5 %). With the Laplace jump (effects.surface_tension form: jump) and split DS both
// treatments meet all three (asserted; plain multiphase -1.0 %, +0.8 %, +0.2 %, FIP +0.3 %,
// -1.4 %, +0.5 %). FIP with the viscosity within each phase (its own default): the rise
// velocity -3.3 % locked, and slower than with the stress across the interface.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;
using fipsph::testing::checkLocked;
using fipsph::testing::errorOf;
using fipsph::testing::statisticOf;

namespace {
// viscosity: effects.viscosity.phases, the case file's (across) unless named
const RunSummary& bubble(const std::string& model, const std::string& stabilisation, const std::string& form = "force",
                         const std::string& viscosity = "") {
  std::vector<std::string> set{"interface.model=" + model, "scheme.stabilisation=" + stabilisation, "resolution=0.025",
                               "effects.surface_tension.form=" + form};
  if (!viscosity.empty()) set.push_back("effects.viscosity.phases=" + viscosity);
  return testing::runCaseOnce(testing::experimentFile("hysing_bubble", "case1.yaml"), set,
                              "hysing_case1_" + model + "_" + stabilisation + (form == "force" ? "" : "_" + form) +
                                  (viscosity.empty() ? "" : "_" + viscosity));
}
// the benchmark's bound on its three target values
void checkTargetsWithin2Percent(const RunSummary& s) {
  CHECK(std::abs(errorOf(s, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(s, "rise_velocity_max_error")) < 0.02);
  CHECK(std::abs(errorOf(s, "centroid_y_final_error")) < 0.02);
}
constexpr double kCircularityMinTime = 1.90;   // [s]
constexpr double kRiseVelocityMaxTime = 0.921;  // [s]
}  // namespace

TEST_CASE("hysing case 1 plain multiphase: the target values within 2 percent at R = 10 d and the stalled times locked",
          "[validation][surface_tension]") {
  const RunSummary& s = bubble("plain_multiphase", "ds");
  checkTargetsWithin2Percent(s);
  checkLocked(errorOf(s, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.405);
  checkLocked(errorOf(s, "circularity_min_time") / kCircularityMinTime - 1.0, 0.432);
  checkLocked(errorOf(s, "bubble_area_change_max"), 0.0282);
  // closed and viscous: kinetic plus potential energy never above its start (measured: 2e-4 of
  // the available energy, in the first steps)
  CHECK(statisticOf(s, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 with DS on positions: the times of the extrema near the reference's and the overshoot locked",
          "[validation][surface_tension]") {
  const RunSummary& s = bubble("plain_multiphase", "ds_positions");
  checkLocked(errorOf(s, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, -0.0203);
  checkLocked(errorOf(s, "circularity_min_time") / kCircularityMinTime - 1.0, -0.0192);
  checkLocked(errorOf(s, "rise_velocity_max_error"), 0.0902);
  checkLocked(errorOf(s, "circularity_min_error"), -0.0300);
  checkLocked(errorOf(s, "centroid_y_final_error"), 0.0357);
  checkLocked(errorOf(s, "bubble_area_change_max"), 0.0522);
  CHECK(statisticOf(s, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 FIP: the target values within 2 percent at R = 10 d and the stalled times locked",
          "[validation][surface_tension]") {
  const RunSummary& s = bubble("fip", "ds");
  checkTargetsWithin2Percent(s);
  // DS stalls FIP's bubble as it stalls plain multiphase's: the maximum at 1.61 s
  checkLocked(errorOf(s, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.749);
  checkLocked(errorOf(s, "circularity_min_time") / kCircularityMinTime - 1.0, 0.329);
  checkLocked(errorOf(s, "bubble_area_change_max"), 0.0247);
  CHECK(statisticOf(s, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 with split DS: the targets met within 2 percent asserted and the rest locked",
          "[validation][surface_tension]") {
  const RunSummary& plain = bubble("plain_multiphase", "ds_split");
  CHECK(std::abs(errorOf(plain, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(plain, "rise_velocity_max_error")) < 0.02);
  checkLocked(errorOf(plain, "centroid_y_final_error"), 0.0250);
  // the rise follows the reference to its maximum, then stays near it too long: a late maximum
  checkLocked(errorOf(plain, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.388);
  checkLocked(errorOf(plain, "circularity_min_time") / kCircularityMinTime - 1.0, 0.296);
  CHECK(statisticOf(plain, "energy_rise_max_over_available") < 1e-3);
  const RunSummary& fip = bubble("fip", "ds_split");
  checkTargetsWithin2Percent(fip);
  checkLocked(errorOf(fip, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.120);
  CHECK(statisticOf(fip, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 with the Laplace jump and split DS: the targets within 2 percent for both treatments and the times locked",
          "[validation][surface_tension]") {
  const RunSummary& plain = bubble("plain_multiphase", "ds_split", "jump");
  checkTargetsWithin2Percent(plain);
  // the least circularity still comes late (2.38 s against 1.90 s)
  checkLocked(errorOf(plain, "circularity_min_time") / kCircularityMinTime - 1.0, 0.252);
  checkLocked(errorOf(plain, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.102);
  CHECK(statisticOf(plain, "energy_rise_max_over_available") < 1e-3);
  const RunSummary& fip = bubble("fip", "ds_split", "jump");
  checkTargetsWithin2Percent(fip);
  checkLocked(errorOf(fip, "circularity_min_time") / kCircularityMinTime - 1.0, 0.0804);
  checkLocked(errorOf(fip, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.226);
  CHECK(statisticOf(fip, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 FIP with the viscosity within each phase: the interface without shear and the slow rise locked",
          "[validation][surface_tension]") {
  // FIP's own default viscosity (phases: within) leaves the interface free of shear stress: the
  // bubble rises too slowly (measured -3.3 %, against -1.4 % with the stress across it)
  const RunSummary& within = bubble("fip", "ds_split", "jump", "within");
  CHECK(std::abs(errorOf(within, "circularity_min_error")) < 0.02);
  checkLocked(errorOf(within, "rise_velocity_max_error"), -0.0333);
  const RunSummary& across = bubble("fip", "ds_split", "jump");
  CHECK(errorOf(within, "rise_velocity_max_error") < errorOf(across, "rise_velocity_max_error") - 0.01);
  CHECK(statisticOf(within, "energy_rise_max_over_available") < 1e-3);
}
