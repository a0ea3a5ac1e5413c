// Each effect on its own, against the term of the momentum equation it adds. References: the
// definitions (gravity a = g; central force a = -Omega^2 (x - c)); for viscosity the calibrated
// Morris Laplacian of docs/method.md section 7 (exact for u = y^2 on the lattice: a = 2 nu),
// its pairwise antisymmetry (linear momentum conserved on any particle set), and the
// effects.viscosity.phases rule (within: no sum over other-phase neighbours).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "core/effects/central_force.hpp"
#include "core/effects/effect_registry.hpp"
#include "core/effects/gravity.hpp"
#include "core/effects/viscosity.hpp"
#include "core/lattice_calibration.hpp"
#include "tests/support/lattice.hpp"

using namespace fipsph;

namespace {
struct Block : testing::LatticePairs {
  LatticeConstants lattice = calibrateOnLattice(kernel, LaplacianType::Morris, d);
  explicit Block(double jitter, double rho = 1000.0) : LatticePairs(20, 20, 0.01, jitter, rho) {}
  [[nodiscard]] EffectContext context() const { return {P, &pairs, kernel, lattice}; }
};
}  // namespace

TEST_CASE("gravity adds g to every fluid particle", "[effects]") {
  Block b(0.1);
  b.P.add(0.0, -0.01, 0.0, 0.0, 0.1, 1000.0, 0, Kind::Wall, 9999);
  std::vector<double> ax(b.P.size(), 0.5), ay(b.P.size(), 0.0);
  Gravity(0.0, -9.81).accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i) {
    const bool fluid = b.P.kind[i] == Kind::Fluid;
    CHECK(ax[i] == 0.5);  // adds to what is there
    CHECK(ay[i] == (fluid ? -9.81 : 0.0));
  }
  // from rest, one step must not fall more than alpha_dt d: dt = sqrt(2 alpha d / g)
  CHECK(Gravity(0.0, -9.81).timeStepLimit(0.01, 0.1) == Approx(std::sqrt(2.0 * 0.1 * 0.01 / 9.81)).epsilon(1e-12));
}

TEST_CASE("central force pulls each particle to the centre with Omega^2 times its offset", "[effects]") {
  Block b(0.1);
  const double omega = 2.0, cx = 0.1, cy = 0.05;
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  CentralForce(omega, cx, cy, 0.2).accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i) {
    CHECK(ax[i] == Approx(-omega * omega * (b.P.x[i] - cx)).margin(1e-15));
    CHECK(ay[i] == Approx(-omega * omega * (b.P.y[i] - cy)).margin(1e-15));
  }
}

TEST_CASE("the body force the PPE uses is the force the gravity and central-force effects add", "[effects]") {
  Block b(0.1);
  std::vector<std::unique_ptr<Effect>> effects;
  effects.push_back(std::make_unique<Gravity>(0.3, -9.81));
  effects.push_back(std::make_unique<CentralForce>(2.0, 0.1, 0.05, 0.2));
  const BodyForce f = bodyForceOf(effects);
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  for (const auto& e : effects) e->accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i) {
    CHECK(ax[i] == Approx(f.fx(b.P.x[i])).margin(1e-14));
    CHECK(ay[i] == Approx(f.fy(b.P.y[i])).margin(1e-14));
  }
  CHECK_FALSE(bodyForceOf({}).any());  // no effect, no body force
}

TEST_CASE("viscosity: u = y^2 on the lattice accelerates by 2 nu and u linear by 0", "[effects]") {
  Block b(0.0, 1.0);
  const double mu = 0.5;  // [Pa s], rho = 1: nu = 0.5 m^2/s
  const double cK = b.lattice.cK;
  for (Index i = 0; i < b.P.size(); ++i) b.P.u[i] = b.P.y[i] * b.P.y[i];
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  Viscosity({mu}, {1.0}, cK, true).accumulate(b.context(), ax, ay);
  int checked = 0;
  for (Index i = 0; i < b.P.size(); ++i) {
    if (!b.interior(i)) continue;
    ++checked;
    CHECK(ax[i] == Approx(2.0 * mu).epsilon(1e-9));
    CHECK(std::abs(ay[i]) < 1e-9);
  }
  CHECK(checked > 100);
  for (Index i = 0; i < b.P.size(); ++i) b.P.u[i] = 3.0 * b.P.x[i] - 2.0 * b.P.y[i];
  std::fill(ax.begin(), ax.end(), 0.0);
  Viscosity({mu}, {1.0}, cK, true).accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i)
    if (b.interior(i)) CHECK(std::abs(ax[i]) < 1e-9);
}

TEST_CASE("viscosity conserves linear momentum on a disordered set", "[effects]") {
  Block b(0.2);
  for (Index i = 0; i < b.P.size(); ++i) {
    b.P.u[i] = std::sin(40.0 * b.P.y[i]);
    b.P.v[i] = std::cos(30.0 * b.P.x[i]);
  }
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  Viscosity({1e-3}, {1000.0}, b.lattice.cK, true).accumulate(b.context(), ax, ay);
  double px = 0.0, py = 0.0, scale = 0.0;
  for (Index i = 0; i < b.P.size(); ++i) {
    px += b.P.m[i] * ax[i];
    py += b.P.m[i] * ay[i];
    scale += b.P.m[i] * std::hypot(ax[i], ay[i]);
  }
  REQUIRE(scale > 0.0);
  CHECK(std::abs(px) < 1e-12 * scale);
  CHECK(std::abs(py) < 1e-12 * scale);
}

TEST_CASE("viscosity phases within: no viscous force across phases", "[effects]") {
  // the upper half is another phase moving at 1 m/s, the lower half at rest: with `within`
  // nothing acts on either (each phase is uniform), with `across` the shear layer is felt
  Block b(0.0);
  const double yMid = 0.5 * b.ny * b.d;
  for (Index i = 0; i < b.P.size(); ++i)
    if (b.P.y[i] > yMid) {
      b.P.phase[i] = 1;
      b.P.u[i] = 1.0;
    }
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  Viscosity({1e-3, 1e-3}, {1000.0, 1000.0}, b.lattice.cK, false).accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i) CHECK(ax[i] == 0.0);
  Viscosity({1e-3, 1e-3}, {1000.0, 1000.0}, b.lattice.cK, true).accumulate(b.context(), ax, ay);
  double felt = 0.0;
  for (Index i = 0; i < b.P.size(); ++i)
    if (std::abs(b.P.y[i] - yMid) < b.d) felt = std::max(felt, std::abs(ax[i]));
  CHECK(felt > 1e-3);
}

TEST_CASE("viscosity at a free-slip wall: no shear stress and the normal velocity damped", "[effects]") {
  // a block with three rows of wall particles left of x = 0 (the tank's left face) and below
  // y = 0 (its bottom face); the fluid slides along the left wall at v = 1 m/s
  Block b(0.0, 1.0);
  const double d = b.d;
  for (int layer = 1; layer <= 3; ++layer)
    for (int j = -3; j < b.ny; ++j) b.P.add(-(layer - 0.5) * d, (j + 0.5) * d, 0.0, 0.0, d * d, 1.0, 0, Kind::Wall, 100000 + layer * 1000 + j);
  for (int layer = 1; layer <= 3; ++layer)
    for (int i = 0; i < b.nx; ++i) b.P.add((i + 0.5) * d, -(layer - 0.5) * d, 0.0, 0.0, d * d, 1.0, 0, Kind::Wall, 200000 + layer * 1000 + i);
  b.rebuild();
  const double mu = 0.5;
  const SlipWall leftSlips{{0.0, 0.0}, {b.nx * d, b.ny * d}, 3.0 * d, true, false, false, false};
  const auto nearLeft = [&](Index i) { return b.P.kind[i] == Kind::Fluid && b.P.x[i] < 2.0 * d && b.P.y[i] > 4.0 * d && b.P.y[i] < (b.ny - 4) * d; };
  std::vector<double> ax(b.P.size(), 0.0), ay(b.P.size(), 0.0);
  for (Index i = 0; i < b.P.size(); ++i) b.P.v[i] = b.P.kind[i] == Kind::Fluid ? 1.0 : 0.0;
  // free slip: the uniform slide along the wall feels nothing
  Viscosity({mu}, {1.0}, b.lattice.cK, true, {leftSlips}).accumulate(b.context(), ax, ay);
  int checked = 0;
  for (Index i = 0; i < b.P.size(); ++i)
    if (nearLeft(i)) {
      ++checked;
      CHECK(ax[i] == 0.0);
      CHECK(ay[i] == 0.0);
    }
  CHECK(checked >= 2 * (b.ny - 8));
  // no-slip (the default): the wall drags the slide
  std::fill(ay.begin(), ay.end(), 0.0);
  Viscosity({mu}, {1.0}, b.lattice.cK, true).accumulate(b.context(), ax, ay);
  for (Index i = 0; i < b.P.size(); ++i)
    if (nearLeft(i)) CHECK(ay[i] < -0.1);
  // a velocity into the wall is damped, by its mirror image twice as much as by a wall at rest:
  // the pair sees u_i - u_w = 2 u_i instead of u_i
  for (Index i = 0; i < b.P.size(); ++i) {
    b.P.v[i] = 0.0;
    b.P.u[i] = b.P.kind[i] == Kind::Fluid ? -1.0 : 0.0;
  }
  std::vector<double> slipAx(b.P.size(), 0.0), stillAx(b.P.size(), 0.0);
  Viscosity({mu}, {1.0}, b.lattice.cK, true, {leftSlips}).accumulate(b.context(), slipAx, ay);
  Viscosity({mu}, {1.0}, b.lattice.cK, true).accumulate(b.context(), stillAx, ay);
  for (Index i = 0; i < b.P.size(); ++i)
    if (nearLeft(i)) {
      CHECK(stillAx[i] > 0.1);
      CHECK(slipAx[i] == Approx(2.0 * stillAx[i]).epsilon(1e-12));
    }
  // the corner rows, where the no-slip bottom meets the free-slip left: a dummy there shows a
  // fluid particle sliding along the left wall no velocity (no-slip), one in the left wall's
  // rows above the corner its own velocity (free slip). Only those particles' pairs are kept.
  Particles corner;
  corner.add(0.5 * d, 0.5 * d, 0.0, 1.0, d * d, 1.0, 0, Kind::Fluid, 0);        // the slider
  corner.add(-0.5 * d, -0.5 * d, 0.0, 0.0, d * d, 1.0, 0, Kind::Wall, 1);      // in the corner
  corner.add(-0.5 * d, 1.5 * d, 0.0, 0.0, d * d, 1.0, 0, Kind::Wall, 2);       // left wall, above
  testing::LatticePairs cornerPairs(1, 1, d);
  cornerPairs.P = corner;
  cornerPairs.rebuild();
  const EffectContext cornerContext{cornerPairs.P, &cornerPairs.pairs, cornerPairs.kernel, b.lattice};
  std::vector<double> cx(3, 0.0), cy(3, 0.0);
  Viscosity({mu}, {1.0}, b.lattice.cK, true, {leftSlips}).accumulate(cornerContext, cx, cy);
  // only the corner dummy drags: the same as a no-slip run with the left-wall dummy removed
  Particles cornerOnly = corner;
  cornerOnly.kind[2] = Kind::Fluid;
  cornerOnly.v[2] = 1.0;  // a fluid partner moving with the slider adds nothing
  testing::LatticePairs onlyPairs(1, 1, d);
  onlyPairs.P = cornerOnly;
  onlyPairs.rebuild();
  const EffectContext onlyContext{onlyPairs.P, &onlyPairs.pairs, onlyPairs.kernel, b.lattice};
  std::vector<double> ox(3, 0.0), oy(3, 0.0);
  Viscosity({mu}, {1.0}, b.lattice.cK, true).accumulate(onlyContext, ox, oy);
  CHECK(cy[0] < 0.0);
  CHECK(cy[0] == Approx(oy[0]).epsilon(1e-12));
}
