// A two-fluid treatment must tend to the one-fluid scheme as the densities become equal
// (docs/method.md section 11, "consistency in the density ratio"), over a run and not only a
// few steps (tests/unit/strategies/test_density_consistency.cpp). Reference: the single-phase
// run of the same dam break (experiments/dam_break/scene.yaml). experiments/dam_break/labelled.yaml
// labels the right half of its column as a second fluid of density rho2. Both runs step to
// t = 0.04 s, when the surge has formed, in steps of at most time.dt_max = 1e-3 s (the first 28
// capped in both runs, then the Courant limit's, which differ by the runs' speeds).
//
// What is compared, over the particles (matched by initial lattice position): the root mean
// square difference of velocity and of pressure, relative to the reference's root mean square,
// and the front (the largest x of the fluid), relative to d. Root mean squares, because a
// particle whose free-surface flag differs between the runs carries p = 0 in one of them. Bound: O(1 - rho2 / rho1) and shrinking in proportion from
// rho2 = 999 to 999.9. Later the flow itself amplifies any difference: a solver-tolerance change
// from 1e-8 to 1e-9 in the single-phase run alone moves the velocities by 1e-9 at t = 0.04 s and
// by 6 % at 0.2 s, so a later comparison measures that and not the treatment.
#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/scene/scene_parser.hpp"
#include "strategies/registry.hpp"
#include "tests/support/regression_lock.hpp"
#include "tests/support/run_case.hpp"
#include "tests/support/stepper.hpp"

using namespace fipsph;

namespace {
struct State {
  std::map<std::pair<long, long>, std::array<double, 3>> particles;  // u, v [m/s], p [Pa]
  double front = 0.0;                                                  // largest fluid x [m]
  double time = 0.0;                                                   // where the run stopped [s]
};

State run(const std::string& file, const std::vector<std::string>& overrides) {
  std::vector<std::string> all = overrides;
  all.insert(all.end(), {"time.dt_max=1e-3", "time.end=0.04"});
  const Scene s = withTreatmentDefaults(loadScene(file, all));
  IsphStepper st = testing::makeStepper(s);
  std::map<GlobalId, std::pair<long, long>> key;
  const Particles& P0 = st.particles();
  for (Index i = 0; i < P0.size(); ++i)
    if (P0.kind[i] == Kind::Fluid) key[P0.gid[i]] = {std::lround(P0.x[i] / (0.5 * s.d)), std::lround(P0.y[i] / (0.5 * s.d))};
  State out;
  while (st.time() < s.time.end - 1e-12) {
    const StepReport r = st.step();
    REQUIRE(r.solve.converged);
  }
  out.time = st.time();
  const Particles& P = st.particles();
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid) {
      out.particles[key[P.gid[i]]] = {P.u[i], P.v[i], P.p[i]};
      out.front = std::max(out.front, P.x[i]);
    }
  return out;
}

struct Difference {
  double velocity = 0.0, pressure = 0.0, front = 0.0;  // relative rms, relative rms, over d
};

Difference difference(const State& reference, const State& labelled, double d) {
  REQUIRE(labelled.time == Approx(reference.time).epsilon(1e-12));
  REQUIRE(reference.particles.size() == labelled.particles.size());
  double du = 0.0, uu = 0.0, dp = 0.0, pp = 0.0;
  for (const auto& [k, a] : reference.particles) {
    const auto it = labelled.particles.find(k);
    REQUIRE(it != labelled.particles.end());
    const auto& b = it->second;
    du += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
    uu += a[0] * a[0] + a[1] * a[1];
    dp += (a[2] - b[2]) * (a[2] - b[2]);
    pp += a[2] * a[2];
  }
  return {std::sqrt(du / uu), std::sqrt(dp / pp), std::abs(labelled.front - reference.front) / d};
}
}  // namespace

TEST_CASE("density limit: a dam-break column half labelled 999 runs as single phase to 1e-3 and in proportion",
          "[validation][consistency]") {
  const std::string single = testing::experimentScene("dam_break");
  const std::string labelled = testing::experimentFile("dam_break", "labelled.yaml");
  const State reference = run(single, {});
  const double d = 0.0073;  // [m]
  for (const std::string model : {"fip", "plain_multiphase"}) {
    const Difference far = difference(reference, run(labelled, {"interface.model=" + model}), d);
    const Difference near = difference(
        reference, run(labelled, {"interface.model=" + model, "fluids.1.density=999.9", "fluids.1.viscosity=0.9999e-3"}), d);
    INFO(model << ": rho2 = 999: velocity " << far.velocity << ", pressure " << far.pressure << ", front " << far.front
               << " d; rho2 = 999.9: velocity " << near.velocity << ", pressure " << near.pressure << ", front "
               << near.front << " d");
    // at most 2 (1 - rho2 / rho1) = 2e-3 at 999
    CHECK(far.velocity < 2e-3);
    CHECK(far.pressure < 2e-3);
    CHECK(far.front < 2e-3);
    // in proportion: a tenth of the density difference, a tenth of the error (within 30 %)
    CHECK(near.velocity / far.velocity == Approx(0.1).epsilon(0.3));
    CHECK(near.pressure / far.pressure == Approx(0.1).epsilon(0.3));
  }
}

TEST_CASE("density limit with a viscous column: FIP keeps it with the stress across the interface and loses it within each phase",
          "[validation][consistency]") {
  // The same dam break with mu = 1 Pa s (nu = 1e-3 m^2/s, a thousand times water's), so that the
  // shear between the two halves matters by t = 0.04 s. With the viscosity within each phase
  // (FIP's default, effects.viscosity.phases: auto) the labelled interface carries no shear
  // stress at any density: the difference does not shrink with 1 - rho2 / rho1 (measured 2.2e-3
  // at both 999 and 999.9). With the stress across it, the run tends to single phase in
  // proportion (measured 2.5e-4, 2.5e-5).
  const std::string single = testing::experimentScene("dam_break");
  const std::string labelled = testing::experimentFile("dam_break", "labelled.yaml");
  const State reference = run(single, {"fluids.0.viscosity=1.0"});
  const double d = 0.0073;  // [m]
  const auto labelledRun = [&](const std::string& phases, const std::string& rho2, const std::string& mu2) {
    return difference(reference,
                      run(labelled, {"interface.model=fip", "fluids.0.viscosity=1.0", "fluids.1.density=" + rho2,
                                     "fluids.1.viscosity=" + mu2, "effects.viscosity.phases=" + phases}),
                      d);
  };
  const Difference acrossFar = labelledRun("across", "999", "0.999");
  const Difference acrossNear = labelledRun("across", "999.9", "0.9999");
  INFO("across: velocity " << acrossFar.velocity << " at 999, " << acrossNear.velocity << " at 999.9");
  CHECK(acrossFar.velocity < 2e-3);
  CHECK(acrossFar.pressure < 2e-3);
  CHECK(acrossNear.velocity / acrossFar.velocity == Approx(0.1).epsilon(0.3));
  const Difference withinFar = labelledRun("within", "999", "0.999");
  const Difference withinNear = labelledRun("within", "999.9", "0.9999");
  INFO("within: velocity " << withinFar.velocity << " at 999, " << withinNear.velocity << " at 999.9");
  testing::checkLocked(withinFar.velocity, 2.2e-3);
  // no limit: a tenth of the density difference leaves the error where it was
  CHECK(withinNear.velocity / withinFar.velocity > 0.7);
}
