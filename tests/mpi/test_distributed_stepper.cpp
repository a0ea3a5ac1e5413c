// The ISPH step on several MPI ranks (docs/parallel.md): particles owned by space
// with halos (core/parallel/distributed_domain.hpp), the PPE distributed over the ranks.
// References: the same scene stepped on one rank (the one-core loops, no domain), which each
// rank also runs here, and the rest state of a hydrostatic tank.
//   - across rank counts the answer may differ only by what the PPE tolerance and the order
//     of floating-point sums allow: energy, momentum and max speed after 0.1 s within 1e-6
//     relative, and the step count equal;
//   - at a fixed rank count a run is reproducible bit for bit (every particle's state);
//   - the hydrostatic tank stays at rest as it does on one rank.
#include <catch2/catch.hpp>

#include <algorithm>
#include <tuple>
#include <utility>
#include <cstdio>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/isph_stepper.hpp"
#include "core/parallel/distributed_domain.hpp"
#include "core/scene/scene_parser.hpp"
#include "strategies/registry.hpp"
#include "strategies/run_parts.hpp"

using namespace fipsph;

namespace {

// Sums and maxima over every rank's owned fluid particles.
struct Integrals {
  double kinetic = 0.0;   // sum 1/2 m |u|^2 [J/m]
  double potential = 0.0;  // sum m g y [J/m]
  double momentumX = 0.0, momentumY = 0.0;  // [kg m/s per m]
  double maxSpeed = 0.0;  // [m/s]
  double fluid = 0.0;     // particle count
};

Integrals integrals(const IsphStepper& s, const ParticleDomain* domain) {
  const Particles& P = s.particles();
  Integrals a;
  for (Index i = 0; i < s.ownedCount(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double u2 = P.u[i] * P.u[i] + P.v[i] * P.v[i];
    a.kinetic += 0.5 * P.m[i] * u2;
    a.potential += P.m[i] * 9.81 * P.y[i];
    a.momentumX += P.m[i] * P.u[i];
    a.momentumY += P.m[i] * P.v[i];
    a.maxSpeed = std::max(a.maxSpeed, std::sqrt(u2));
    a.fluid += 1.0;
  }
  if (!domain) return a;
  return {domain->sum(a.kinetic),   domain->sum(a.potential), domain->sum(a.momentumX),
          domain->sum(a.momentumY), domain->max(a.maxSpeed),  domain->sum(a.fluid)};
}

// Every rank's owned particles (gid, x, y, u, v, p), sorted by global id, on every rank.
std::vector<double> gatheredState(const IsphStepper& s) {
  const Particles& P = s.particles();
  std::vector<std::vector<double>> rows;
  for (Index i = 0; i < s.ownedCount(); ++i)
    rows.push_back({static_cast<double>(P.gid[i]), P.x[i], P.y[i], P.u[i], P.v[i], P.p[i]});
  // every rank's count first, then the rows padded to the largest count
  const ParticleDomain& d = *s.domain();
  const double mine = static_cast<double>(rows.size());
  const std::span<const double> gathered = d.allGather(std::span<const double>(&mine, 1));
  const std::vector<double> counts(gathered.begin(), gathered.end());  // (the next call reuses the buffer)
  const auto most = static_cast<std::size_t>(*std::max_element(counts.begin(), counts.end()));
  std::vector<double> flat(most * 6, -1.0);
  for (std::size_t k = 0; k < rows.size(); ++k) std::copy(rows[k].begin(), rows[k].end(), flat.begin() + 6 * k);
  const std::span<const double> all = d.allGather(flat);
  std::vector<std::vector<double>> each;
  for (std::size_t q = 0; q < counts.size(); ++q)
    for (std::size_t k = 0; k < static_cast<std::size_t>(counts[q]); ++k) {
      const auto* r = &all[(q * most + k) * 6];
      each.emplace_back(r, r + 6);
    }
  std::sort(each.begin(), each.end());
  std::vector<double> out;
  for (const auto& r : each) out.insert(out.end(), r.begin(), r.end());
  return out;
}

Scene sceneOf(const std::string& experiment, std::vector<std::string> sets) {
  return withTreatmentDefaults(
      loadScene(std::string(FIPSPH_SOURCE_DIR) + "/experiments/" + experiment + "/scene.yaml", sets));
}

struct Run {
  Integrals at;
  std::int64_t steps = 0;
  std::vector<double> state;  // gathered, several ranks only
};

Run run(const Scene& scene, bool distributed) {
  std::unique_ptr<ParticleDomain> domain;
  if (distributed) domain = std::make_unique<DistributedDomain>();
  IsphStepper s(scene, buildRunParts(scene), std::move(domain));
  while (s.time() < scene.time.end) {
    const StepReport r = s.step();
    REQUIRE(r.finite);
    REQUIRE(r.solve.converged);
  }
  Run out;
  out.at = integrals(s, s.domain());
  out.steps = s.steps();
  if (s.domain()) out.state = gatheredState(s);
  return out;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

namespace {

// One rank's step (the reference) and the decomposed one on the same scene, then the
// decomposed one again.
void checkAgainstOneRank(const std::string& experiment, const std::string& model, const std::string& end,
                         const std::string& tolerance = "1e-10") {
  const Scene scene = sceneOf(experiment, {"time.end=" + end, "solver.tolerance=" + tolerance, "interface.model=" + model});
  const Run one = run(scene, false);
  const Run many = run(scene, true);
  INFO(experiment << ", " << model << ", " << many.steps << " steps");
  std::printf("%s %s: steps %ld %ld, relative differences: kinetic %.3e potential %.3e momentum %.3e %.3e max speed %.3e\n",
              experiment.c_str(), model.c_str(), (long)one.steps, (long)many.steps,
              relative(many.at.kinetic, one.at.kinetic), relative(many.at.potential, one.at.potential),
              relative(many.at.momentumX, one.at.momentumX), relative(many.at.momentumY, one.at.momentumY),  // (per component)
              relative(many.at.maxSpeed, one.at.maxSpeed));
  CHECK(many.steps == one.steps);
  CHECK(many.at.fluid == one.at.fluid);
  CHECK(relative(many.at.kinetic, one.at.kinetic) < 1e-6);
  // (sum m g y vanishes by symmetry without gravity (the drop): then relative to the kinetic energy)
  CHECK(std::abs(many.at.potential - one.at.potential) / std::max(std::abs(one.at.potential), one.at.kinetic) < 1e-6);
  // a momentum component may vanish by symmetry (the drop: both, to round-off): relative to the
  // momentum's size, or to the momentum its kinetic energy has at the top speed, 2 E_k / u_max
  const double momentum = std::max({std::abs(one.at.momentumX), std::abs(one.at.momentumY),
                                    2.0 * one.at.kinetic / std::max(one.at.maxSpeed, 1e-300)});
  CHECK(std::abs(many.at.momentumX - one.at.momentumX) / momentum < 1e-6);
  CHECK(std::abs(many.at.momentumY - one.at.momentumY) / momentum < 1e-6);
  CHECK(relative(many.at.maxSpeed, one.at.maxSpeed) < 1e-6);
  // at a fixed rank count, bit for bit
  const Run again = run(scene, true);
  CHECK(again.steps == many.steps);
  CHECK(again.state == many.state);
}

}  // namespace

// The PPE tolerance: the bar is 1e-6 after 0.1 s, so the solve must be tighter than the
// scene's 1e-8, which alone moves the one-rank answer by up to 9e-6 (max speed; one rank at
// 1e-8 against one rank at 1e-12, measured); at 1e-10 two and three ranks differ from one
// by 2.9e-7 at most and at 1e-12 positions agree to 1e-16 m (docs/parallel.md).
TEST_CASE("distributed stepper: the dam break after 0.1 s agrees with one rank to 1e-6", "[mpi][stepper][np3]") {
  checkAgainstOneRank("dam_break", "single_phase", "0.1");
}

// The gas-liquid dam break at d = 0.25 m takes 7 steps in 0.1 s: 0.5 s of it (118 steps).
// Later its air makes the flow itself sensitive: at 1 s one rank at tolerance 1e-10 against
// one rank at 1e-12 differs by 3.6e-2 in max speed and 5 steps, as much as two ranks against
// one (measured; docs/parallel.md).
TEST_CASE("distributed stepper: the gas-liquid dam break with plain multiphase after 0.5 s agrees with one rank to 1e-6",
          "[mpi][stepper]") {
  checkAgainstOneRank("gas_liquid_dam_break", "plain_multiphase", "0.5");
}

// FIP (docs/parallel.md section 7): its interface pressures are owned by the rank of their
// particle and numbered after every rank's particle rows; a FIP row reads its other-phase
// neighbours' FIPs, halo copies' included. The drop (1:1000, central force) to 0.1 s: 2 and 3
// ranks differ from one by 1e-13 in energy and max speed (measured).
TEST_CASE("distributed stepper: the FIP drop after 0.1 s agrees with one rank to 1e-6", "[mpi][stepper][np3]") {
  checkAgainstOneRank("oscillating_drop", "fip", "0.1");
}

// With FIP's default row (continuation) the 0.5 s run is as sensitive to the solve as the
// bar: one rank at 1e-10 against one rank at 1e-12 differs by 3.5e-6 in max speed (measured),
// so this case solves to 1e-12.
TEST_CASE("distributed stepper: the gas-liquid dam break with FIP after 0.5 s agrees with one rank to 1e-6",
          "[mpi][stepper]") {
  checkAgainstOneRank("gas_liquid_dam_break", "fip", "0.5", "1e-12");
}

namespace {

// The largest fluid speed over every step of a run to `end`, over every rank [m/s].
double largestSpeed(const Scene& scene, bool distributed) {
  std::unique_ptr<ParticleDomain> domain;
  if (distributed) domain = std::make_unique<DistributedDomain>();
  IsphStepper s(scene, buildRunParts(scene), std::move(domain));
  double most = 0.0;
  while (s.time() < scene.time.end) {
    const StepReport r = s.step();
    REQUIRE(r.finite);
    REQUIRE(r.solve.converged);
    most = std::max(most, r.maxSpeed);
  }
  return most;
}

}  // namespace

// At rest the exact lattice state is a fixed point of the step (docs/method.md, the wall
// frame and the hydrostatic source): one rank keeps it to round-off (speed / sqrt(g H) of
// 3e-12 for the tank and 4e-12 for the column over 0.5 s, measured); so must several.
TEST_CASE("distributed stepper: the tank and the 1:1000 column stay at rest", "[mpi][stepper]") {
  SECTION("hydrostatic tank, single phase") {
    const Scene scene = sceneOf("hydrostatic_tank", {"time.end=0.5"});
    const double scale = std::sqrt(9.81 * 0.5);  // sqrt(g H) [m/s]
    const double one = largestSpeed(scene, false) / scale, many = largestSpeed(scene, true) / scale;
    std::printf("tank speed ratio one %.3e many %.3e\n", one, many);
    CHECK(one < 1e-10);
    CHECK(many < 1e-10);
  }
  SECTION("column 1:1000, plain multiphase with interface-aware links") {
    const Scene scene = sceneOf("hydrostatic_column", {"time.end=0.5", "interface.model=plain_multiphase",
                                                       "interface.options.interface_coefficient=interface_aware"});
    const double scale = std::sqrt(9.81 * 1.0);
    const double one = largestSpeed(scene, false) / scale, many = largestSpeed(scene, true) / scale;
    std::printf("column speed ratio one %.3e many %.3e\n", one, many);
    CHECK(one < 1e-10);
    CHECK(many < 1e-10);
  }
  SECTION("column 1:1000, FIP (flux_balance)") {
    const Scene scene = sceneOf("hydrostatic_column", {"time.end=0.5", "interface.model=fip"});
    const double scale = std::sqrt(9.81 * 1.0);
    const double one = largestSpeed(scene, false) / scale, many = largestSpeed(scene, true) / scale;
    std::printf("column (FIP) speed ratio one %.3e many %.3e\n", one, many);
    CHECK(one < 1e-10);
    CHECK(many < 1e-10);
  }
}
