// Hysing et al.'s rising bubble, test case 1 (docs/cases.md 3.9, experiments/hysing_bubble) at
// R = 10 d (3,200 particles, to t = 3 s). Reference: the paper's target values, minimum
// circularity 0.9013 at t = 1.90 s, maximum rise velocity 0.2417 m/s at t = 0.921 s, centroid
// 1.0813 m at t = 3 s (reference rising_bubble, benchmark hysing_1); and the energy law of a
// closed, viscous flow: kinetic plus potential energy cannot rise (the surface energy, least for
// the round bubble of the start, can only take energy).
//
// Asserted: the energy, and with the default DS the three target values within 2 % (the
// benchmark's bound; measured -1.5 %, +0.5 %, +0.1 %). Locked (docs/results-surface-tension.md):
// the times of the extrema, which the default DS misses (1.29 s and 2.72 s against 0.92 s and
// 1.90 s): DS stalls the bubble from t = 0.45 s, and the stall deepens as d shrinks; with DS on
// positions only (scheme.stabilisation = ds_positions) the times are near the reference's (-2.0 %
// and -1.9 %) and the values overshoot (+9 % rise velocity); split DS (ds_split), which follows
// the rise without the stall up to its maximum (the targets it meets within 2 % asserted); FIP's
// errors; and the bubble contour's area change. With the Laplace jump (effects.surface_tension
// form: jump) and split DS plain multiphase meets all three targets within 2 % (asserted;
// measured -1.0 %, +0.8 %, +0.2 %), FIP two of them (-0.1 %, +0.6 %; its maximum rise
// velocity -3.3 %, locked).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;
using fipsph::testing::checkLocked;
using fipsph::testing::errorOf;
using fipsph::testing::statisticOf;

namespace {
const RunSummary& bubble(const std::string& model, const std::string& stabilisation, const std::string& form = "force") {
  return testing::runCaseOnce(testing::experimentFile("hysing_bubble", "case1.yaml"),
                              {"interface.model=" + model, "scheme.stabilisation=" + stabilisation, "resolution=0.025",
                               "effects.surface_tension.form=" + form},
                              "hysing_case1_" + model + "_" + stabilisation + (form == "force" ? "" : "_" + form));
}
constexpr double kCircularityMinTime = 1.90;   // [s]
constexpr double kRiseVelocityMaxTime = 0.921;  // [s]
}  // namespace

TEST_CASE("hysing case 1 plain multiphase: the target values within 2 percent at R = 10 d and the stalled times locked",
          "[validation][surface_tension]") {
  const RunSummary& s = bubble("plain_multiphase", "ds");
  CHECK(std::abs(errorOf(s, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(s, "rise_velocity_max_error")) < 0.02);
  CHECK(std::abs(errorOf(s, "centroid_y_final_error")) < 0.02);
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

TEST_CASE("hysing case 1 FIP: the errors and the stalled times as locked", "[validation][surface_tension]") {
  const RunSummary& s = bubble("fip", "ds");
  CHECK(std::abs(errorOf(s, "circularity_min_error")) < 0.02);
  checkLocked(errorOf(s, "rise_velocity_max_error"), -0.0264);
  checkLocked(errorOf(s, "centroid_y_final_error"), -0.0236);
  checkLocked(errorOf(s, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.611);
  checkLocked(errorOf(s, "circularity_min_time") / kCircularityMinTime - 1.0, 0.306);
  checkLocked(errorOf(s, "bubble_area_change_max"), 0.0191);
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
  CHECK(std::abs(errorOf(fip, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(fip, "centroid_y_final_error")) < 0.02);
  checkLocked(errorOf(fip, "rise_velocity_max_error"), -0.0555);
  checkLocked(errorOf(fip, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, -0.113);
  CHECK(statisticOf(fip, "energy_rise_max_over_available") < 1e-3);
}

TEST_CASE("hysing case 1 with the Laplace jump and split DS: the targets within 2 percent asserted and the rest locked",
          "[validation][surface_tension]") {
  const RunSummary& plain = bubble("plain_multiphase", "ds_split", "jump");
  CHECK(std::abs(errorOf(plain, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(plain, "rise_velocity_max_error")) < 0.02);
  CHECK(std::abs(errorOf(plain, "centroid_y_final_error")) < 0.02);
  // the least circularity still comes late (2.38 s against 1.90 s)
  checkLocked(errorOf(plain, "circularity_min_time") / kCircularityMinTime - 1.0, 0.252);
  checkLocked(errorOf(plain, "rise_velocity_max_time") / kRiseVelocityMaxTime - 1.0, 0.102);
  CHECK(statisticOf(plain, "energy_rise_max_over_available") < 1e-3);
  const RunSummary& fip = bubble("fip", "ds_split", "jump");
  CHECK(std::abs(errorOf(fip, "circularity_min_error")) < 0.02);
  CHECK(std::abs(errorOf(fip, "centroid_y_final_error")) < 0.02);
  checkLocked(errorOf(fip, "rise_velocity_max_error"), -0.0333);
  checkLocked(errorOf(fip, "circularity_min_time") / kCircularityMinTime - 1.0, 0.155);
  CHECK(statisticOf(fip, "energy_rise_max_over_available") < 1e-3);
}
