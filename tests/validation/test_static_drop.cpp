// The static drop (docs/cases.md 3.7, experiments/static_drop): a drop of radius R held by
// surface tension (effects.surface_tension) in a closed box, from rest, to 0.5 s. Reference:
// Laplace's law in 2D, p_inside - p_outside = sigma / R (the reference static_drop reports the
// jump's mean over the second half of the run against it, and the spurious currents as
// max |u| mu / sigma).
//
// Bounds: with plain multiphase the jump is within 2 % of sigma / R at R = 20 d and 40 d, at
// 1:1000 (measured -0.09 % and -0.13 %; +7.7 % at R = 10 d, where the error shrinks from). Locked
// (docs/results-surface-tension.md): at R = 20 d the errors of plain multiphase and FIP at 1:1000
// and 1:10 (FIP +1.2 % and +0.6 %); FIP's at R = 40 d, which does not converge (+4.2 %; -11 %
// with the viscosity within each phase, locked below); and the spurious currents, which do not shrink with d
// (max |u| mu / sigma 0.022, 0.033, 0.048 at R = 10, 20, 40 d with plain multiphase at 1:1000:
// the normals' lattice noise, a fixed angle, is differentiated over h).
// The Laplace jump (form: jump, core/laplace_jump.hpp) holds a uniform curvature exactly; its
// jump is within 2 % of Laplace at R = 20 d and 40 d with both treatments (asserted; measured
// plain +1.0 % and +0.5 %, FIP +1.1 % and -0.2 % at 1:1000), and its currents, set by the
// curvature's own noise, are locked (0.038 and 0.039 at R = 20 d: no smaller than the force's).
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;
using fipsph::testing::checkLocked;

namespace {
// One run of the static drop: treatment, outer density [kg/m^3] (same kinematic viscosity as
// the drop's), spacing d [m] (R = 0.25 m).
const RunSummary& drop(const std::string& model, int outer, const std::string& d, const std::string& form = "force") {
  return testing::runCaseOnce(testing::experimentScene("static_drop"),
                              {"interface.model=" + model, "resolution=" + d, "fluids.1.density=" + std::to_string(outer),
                               "fluids.1.viscosity=" + std::to_string(outer * 1e-3), "effects.surface_tension.form=" + form},
                              "static_drop_" + model + "_" + std::to_string(outer) + "_" + d +
                                  (form == "force" ? "" : "_" + form));
}
double jumpError(const RunSummary& s) { return testing::errorOf(s, "laplace_jump_error"); }
double capillary(const RunSummary& s) { return testing::errorOf(s, "capillary_number_max"); }
double energyRise(const RunSummary& s) { return testing::errorOf(s, "energy_rise_with_surface_max"); }
}  // namespace

TEST_CASE("static drop plain multiphase: the Laplace jump within 2 percent at R = 20 d and 40 d and better than at 10 d",
          "[validation][surface_tension]") {
  const double e10 = jumpError(drop("plain_multiphase", 1, "0.025"));
  const double e20 = jumpError(drop("plain_multiphase", 1, "0.0125"));
  const double e40 = jumpError(drop("plain_multiphase", 1, "0.00625"));
  INFO("jump error at R = 10, 20, 40 d: " << e10 << " " << e20 << " " << e40);
  CHECK(std::abs(e20) < 0.02);
  CHECK(std::abs(e40) < 0.02);
  CHECK(std::abs(e20) < std::abs(e10));
}

TEST_CASE("static drop: the jump error and spurious currents of both treatments at 1:1000 and 1:10 as locked",
          "[validation][surface_tension]") {
  struct Locked {
    const char* model;
    int outer;
    const char* d;
    double jumpError, capillary;
  };
  for (const Locked& c : {Locked{"plain_multiphase", 1, "0.0125", -0.00089, 0.0330},
                          Locked{"plain_multiphase", 100, "0.0125", -0.00442, 0.0297},
                          Locked{"fip", 1, "0.0125", 0.0122, 0.0339}, Locked{"fip", 100, "0.0125", 0.0059, 0.0307},
                          Locked{"fip", 1, "0.00625", 0.0424, 0.0446}}) {
    INFO(c.model << " 1000:" << c.outer << " d = " << c.d);
    const RunSummary& s = drop(c.model, c.outer, c.d);
    checkLocked(jumpError(s), c.jumpError);
    checkLocked(capillary(s), c.capillary);
    // closed and viscous: kinetic plus surface energy never above its start (measured: never)
    CHECK(energyRise(s) <= 1e-4);
  }
}

// FIP with the viscosity within each phase (effects.viscosity.phases = within): the interface
// carries no shear stress, and at R = 40 d the jump drifts down through the run to -11 % of
// Laplace, against +4.2 % with the default, across (docs/method.md section 11). Locked, and
// asserted worse than across.
TEST_CASE("static drop FIP with the viscosity within each phase: the jump at R = 40 d as locked and worse than across",
          "[validation][surface_tension]") {
  const RunSummary& within = testing::runCaseOnce(
      testing::experimentScene("static_drop"),
      {"interface.model=fip", "resolution=0.00625", "effects.viscosity.phases=within"}, "static_drop_fip_1_0.00625_within");
  checkLocked(jumpError(within), -0.110);
  CHECK(std::abs(jumpError(within)) > std::abs(jumpError(drop("fip", 1, "0.00625"))));
}

TEST_CASE("static drop with the Laplace jump: within 2 percent of Laplace at R = 20 d and 40 d with both treatments",
          "[validation][surface_tension]") {
  for (const char* model : {"plain_multiphase", "fip"}) {
    const double e20 = jumpError(drop(model, 1, "0.0125", "jump"));
    const double e40 = jumpError(drop(model, 1, "0.00625", "jump"));
    INFO(model << " jump error at R = 20, 40 d: " << e20 << " " << e40);
    CHECK(std::abs(e20) < 0.02);
    CHECK(std::abs(e40) < 0.02);
  }
  const RunSummary& tenth = drop("fip", 100, "0.0125", "jump");
  CHECK(std::abs(jumpError(tenth)) < 0.02);
  checkLocked(capillary(drop("plain_multiphase", 1, "0.0125", "jump")), 0.0377);
  checkLocked(capillary(drop("fip", 1, "0.0125", "jump")), 0.0390);
  CHECK(energyRise(tenth) <= 1e-4);
}

// The square drop (docs/cases.md 3.8, experiments/static_drop/square.yaml) at R = 10 d, to 2 s.
// Reference: a closed viscous flow only loses kinetic plus surface energy, and the circle of the
// square's area has 11.4 % less interface than the square. Asserted: the energy never rises
// above its start by a thousandth of what the relaxation releases (measured: never above it).
// Locked (docs/results-surface-tension.md): the surface energy's fall (-10 %; the estimator's own
// drift on the static drop is -4 %), and the relaxed drop's jump, which misses Laplace by -55 %
// (-63 % at R = 20 d): the jump falls as the interface's particles lose their order.
TEST_CASE("square drop relaxing to a circle: energy never rises and the relaxed jump is locked",
          "[validation][surface_tension]") {
  const RunSummary s = testing::runCase(testing::experimentFile("static_drop", "square.yaml"), {"resolution=0.025"},
                                        "square_drop_0.025");
  CHECK(energyRise(s) <= 1e-3 * 0.114);
  checkLocked(testing::errorOf(s, "surface_energy_change"), -0.1006);
  checkLocked(jumpError(s), -0.554);
}

// The same square drop with split DS (scheme.stabilisation = ds_split): DS's velocity kicks of
// the interface band's close pairs (cap d_DS / dt, with dt the capillary bound) were what held
// the relaxed drop in place of its pressure; without them the pressure carries the jump to
// within 4 % of Laplace (-3.8 % at R = 10 d, -3.9 % at 20 d: docs/results-surface-tension.md).
// Asserted: the energy; locked: the jump, and the surface energy's fall, which the estimator now
// reads short (-6.3 % against the circle's -11.4 %: the estimator reads the band's disorder as
// interface, as it drifts by -3.9 % on the static drop).
TEST_CASE("square drop with split DS: the relaxed jump within 4 percent of Laplace as locked",
          "[validation][surface_tension]") {
  const RunSummary s = testing::runCase(testing::experimentFile("static_drop", "square.yaml"),
                                        {"resolution=0.025", "scheme.stabilisation=ds_split"}, "square_drop_split_0.025");
  CHECK(energyRise(s) <= 1e-3 * 0.114);
  checkLocked(jumpError(s), -0.0381);
  checkLocked(testing::errorOf(s, "surface_energy_change"), -0.0628);
}
