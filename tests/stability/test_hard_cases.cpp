// Stability suite (docs/cases.md 3.2-3.4): the hard cases at CI sizes, run to a
// physically meaningful time (not to a step count chosen to end before trouble). A run that
// completes has, by the run guard, finite positions and velocities, every particle inside the
// domain, a converged PPE at every step and a time step above time.dt_min. On top of that:
//   - volume error: the mean of |n/n0 - 1| over non-surface fluid particles stays below 5 %
//     (what ISPH's incompressibility buys: a few per cent at these resolutions), its max below
//     0.5 (a particle that has lost or gained half of its neighbourhood's volume);
//   - scattered particles (app/scattered.hpp): nothing in the drop and the bubbles breaks
//     up physically, so at most 1 % of the fluid particles; the dam break splashes, 5 %;
//   - energy: no case has an energy source, so E(t) <= E0 (1 + 1 %), the 1 % for the time
//     integration and the particle regularisation.
// What holds and what does not (docs/results-hard-cases.md): both multiphase treatments are
// stable on the bubbles and, with the bounded DS (docs/method.md section 9), on the gas-liquid
// dam break; the conventional scheme with the published DS breaks there, as the FIP paper says. On
// the drop both complete but their particles cluster (mean volume error 12-14 %; an affine
// stretch of the lattice to a_max accounts for 1.3 % only) and FIP gains 2.2 % energy in the
// period: tests/validation/test_oscillating_drop.cpp locks those at their measured values
// (+-25 %), so that any change, better or worse, turns the test red.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"

using namespace fipsph;

namespace {

struct Bounds {
  double scatteredFraction;  // of the fluid particles
};

void checkStable(const RunSummary& s, Bounds b) {
  INFO(formatSummary(s));
  const double scattered = testing::statisticOf(s, "scattered_max");
  WARN(s.model << ": " << (s.completed ? "completed" : s.breakReason) << "; volume error mean max "
               << testing::statisticOf(s, "volume_error_mean_max") << ", max "
               << testing::statisticOf(s, "volume_error_max") << ", scattered max " << scattered
               << " of " << s.fluidParticles << ", energy growth max "
               << testing::statisticOf(s, "energy_growth_max"));
  REQUIRE(s.completed);
  CHECK(testing::statisticOf(s, "volume_error_mean_max") < 0.05);
  CHECK(testing::statisticOf(s, "volume_error_max") < 0.5);
  CHECK(scattered <= b.scatteredFraction * static_cast<double>(s.fluidParticles));
  CHECK(testing::statisticOf(s, "energy_growth_max") < 0.01);
}

RunSummary drop(const std::string& tag, std::vector<std::string> o) {
  return testing::runCase(testing::experimentScene("oscillating_drop"), std::move(o), "stability_drop_" + tag);
}
RunSummary bubbles(const std::string& tag, std::vector<std::string> o) {
  return testing::runCase(testing::experimentFile("rising_bubbles", "ci.yaml"), std::move(o), "stability_bubbles_" + tag);
}
RunSummary damBreak(const std::string& tag, std::vector<std::string> o) {
  o.push_back("output.every=0.5");
  return testing::runCase(testing::experimentFile("gas_liquid_dam_break", "ci.yaml"), std::move(o),
                          "stability_gl_dam_break_" + tag);
}
const char* kInterfaceAware = "interface.options.interface_coefficient=interface_aware";

}  // namespace

TEST_CASE("bubbles 1000:100 with FIP stay stable through the merge", "[stability][bubbles]") {
  checkStable(bubbles("fip", {"interface.model=fip"}), {0.01});
}

TEST_CASE("bubbles 1000:100 with plain multiphase stay stable", "[stability][bubbles]") {
  checkStable(bubbles("plain", {"interface.model=plain_multiphase"}), {0.01});
}

// The drop (one period at d = 0.04 m) runs once per treatment, in
// tests/validation/test_oscillating_drop.cpp, which asserts this suite's bounds on it too.

TEST_CASE("gas-liquid dam break interface-aware plain stays stable", "[stability][dam_break]") {
  checkStable(damBreak("plain_ia", {"interface.model=plain_multiphase", kInterfaceAware}), {0.05});
}

TEST_CASE("gas-liquid dam break FIP stays stable", "[stability][dam_break]") {
  checkStable(damBreak("fip", {"interface.model=fip"}), {0.05});
}

// The FIP paper: "the simulation of multiphase flow without FIP breaks up at an early stage". The
// conventional scheme (harmonic links, the published DS: no cap, no isolated-particle rule)
// must break and be caught by the guard, with its frames and the last good and the failing
// state kept. With the bounded DS it completes (the test above for interface-aware links;
// docs/results-hard-cases.md for harmonic ones).
TEST_CASE("gas-liquid dam break conventional plain with the published DS is detected as broken", "[stability][dam_break]") {
  const RunSummary s = damBreak("plain", {"interface.model=plain_multiphase", "scheme.stabilisation_cap=0",
                                          "scheme.stabilisation_isolated=0"});
  INFO(formatSummary(s));
  REQUIRE_FALSE(s.completed);
  CHECK(s.breakReason.rfind("broke at t = ", 0) == 0);
  const std::filesystem::path out(s.outDir);
  CHECK(std::filesystem::exists(out / "last_good.vtu"));
  CHECK(std::filesystem::exists(out / "failing.vtu"));
  // every frame up to the break (one each 0.5 s from t = 0) plus the failing state
  std::size_t frames = 0;
  for (const auto& e : std::filesystem::directory_iterator(out / "frames")) frames += e.path().extension() == ".vtu";
  CHECK(frames >= static_cast<std::size_t>(s.simulatedTime / 0.5) + 1);
  WARN("conventional plain multiphase broke: " << s.breakReason);
}

// guard.max_energy_growth: a blow-up is stopped when it happens, not when dt finally collapses.
// The plain drop's energy rises by 0.57 % at most in its period (measured, see above): a limit
// of 0.1 % must stop it, with the growth named in the reason.
TEST_CASE("the guard stops a run whose energy grows past guard.max_energy_growth", "[stability][drop]") {
  const RunSummary s = drop("energy_guard", {"interface.model=plain_multiphase", "guard.max_energy_growth=0.001"});
  INFO(formatSummary(s));
  REQUIRE_FALSE(s.completed);
  CHECK(s.breakReason.find("guard.max_energy_growth") != std::string::npos);
  CHECK(testing::statisticOf(s, "energy_growth_max") > 0.001);
  CHECK(testing::statisticOf(s, "energy_growth_max") < 0.002);  // stopped at the first step past it
}

TEST_CASE("gas-liquid dam break FIP with caged air coupled directly stays stable", "[stability][dam_break]") {
  checkStable(damBreak("fip_isolated", {"interface.model=fip", "interface.options.isolated=direct_lighter"}), {0.05});
}

// Air caged in the water of the two-phase column from the start (experiments/hydrostatic_column/
// caged_air.yaml: a single air particle, a pair, a cross of five), 1 s. Reference: energy
// conservation; the flow is unforced, so E <= E0, and the available energy (what the air
// releases by rising to the top, 6.4 J/m) is the scale of any rise. Every treatment completes;
// every one gains energy on that scale, locked at its measured rise over the available energy
// (docs/results-hard-cases.md, "Caged air"): interface-aware plain multiphase least, FIP's
// direct coupling of the caged particles about half of FIP's default.
TEST_CASE("caged air in the column: each treatment completes with its energy rise locked", "[stability][caged_air]") {
  struct Lock {
    const char* tag;
    std::vector<std::string> options;
    double rise;  // max (E - E0) / available energy
  };
  for (const Lock& l : {Lock{"fip", {"interface.model=fip"}, 0.227},
                        Lock{"fip_isolated", {"interface.model=fip", "interface.options.isolated=direct_lighter"}, 0.132},
                        Lock{"plain", {"interface.model=plain_multiphase"}, 0.243},
                        Lock{"plain_ia", {"interface.model=plain_multiphase", kInterfaceAware}, 0.0089}}) {
    const RunSummary s = testing::runCase(testing::experimentFile("hydrostatic_column", "caged_air.yaml"), l.options,
                                          std::string("stability_caged_air_") + l.tag);
    INFO(formatSummary(s));
    REQUIRE(s.completed);
    const double rise = testing::statisticOf(s, "energy_rise_max_over_available");
    WARN(l.tag << ": energy rise over available " << rise);
    testing::checkLocked(rise, l.rise);
  }
}

// The exact projection (scheme.ppe: exact, docs/method.md section 17) on the drop: no step adds
// energy (the projection is orthogonal in the kinetic energy), but the particles cluster and
// the flow loses energy faster than with the compact PPE: the adjoint divergence G^T V u does
// not see particle-scale compression, and is not exact for the drop's linear velocity field
// where supports are truncated. Locked at their measured values against the compact run of
// the same treatment (which keeps mean volume error and energy loss several times smaller).
TEST_CASE("drop with the exact projection never gains energy and clusters as locked", "[stability][exact]") {
  struct Lock {
    const char* model;
    double end, drift, volumeMax, volumeMean;
  };
  // measured: single phase (0.25 s) drift -0.0416, volume error max 0.201, mean max 0.0562
  // (compact -0.0131, 0.078, 0.0083); FIP (0.1 s) -0.481, 0.172, 0.0198 (compact +0.00026,
  // 0.074, 0.0034): FIP's loss is its first step, where the core's strain field meets the
  // annulus through the continuation's large cross-phase gains
  for (const Lock& l : {Lock{"single_phase", 0.25, -0.0416, 0.201, 0.0562}, Lock{"fip", 0.1, -0.481, 0.172, 0.0198}}) {
    INFO(l.model);
    const std::string end = "time.end=" + std::to_string(l.end);
    const RunSummary exact = drop(std::string("exact_") + l.model, {std::string("interface.model=") + l.model, "scheme.ppe=exact", end});
    const RunSummary compact = drop(std::string("compact_") + l.model, {std::string("interface.model=") + l.model, end});
    INFO(formatSummary(exact));
    REQUIRE(exact.completed);
    REQUIRE(compact.completed);
    WARN(l.model << " exact / compact: drift " << testing::statisticOf(exact, "diagnostics_energy_drift_final") << " / "
                 << testing::statisticOf(compact, "diagnostics_energy_drift_final") << ", volume error max "
                 << testing::statisticOf(exact, "volume_error_max") << " / " << testing::statisticOf(compact, "volume_error_max")
                 << ", mean max " << testing::statisticOf(exact, "volume_error_mean_max") << " / "
                 << testing::statisticOf(compact, "volume_error_mean_max") << ", PPE iterations "
                 << testing::statisticOf(exact, "ppe_iterations_mean") << " / " << testing::statisticOf(compact, "ppe_iterations_mean"));
    CHECK(testing::statisticOf(exact, "energy_rise_max") == 0.0);
    testing::checkLocked(testing::statisticOf(exact, "diagnostics_energy_drift_final"), l.drift);
    testing::checkLocked(testing::statisticOf(exact, "volume_error_max"), l.volumeMax);
    testing::checkLocked(testing::statisticOf(exact, "volume_error_mean_max"), l.volumeMean);
    CHECK(testing::statisticOf(exact, "diagnostics_energy_drift_final") < testing::statisticOf(compact, "diagnostics_energy_drift_final"));
    CHECK(testing::statisticOf(exact, "volume_error_mean_max") > testing::statisticOf(compact, "volume_error_mean_max"));
  }
}
