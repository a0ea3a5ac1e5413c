// Discrete operators against fields with known derivatives.
// References: the corrected gradient is exact for linear fields by construction (Khayyer,
// Gotoh & Shao 2008), so the bound is round-off; the calibrated Laplacian of x^2 is 2 and of a
// linear field 0 on the lattice (docs/method.md section 7); the calibrated HS source equals -n0 div u
// for a linear velocity field on the lattice (docs/method.md section 6); the free-surface
// flags of a lattice block and of a constructed support follow from the thresholds and the
// lattice values of docs/method.md section 4.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "core/body_force.hpp"
#include "core/free_surface.hpp"
#include "core/gradient_correction.hpp"
#include "core/hs_source.hpp"
#include "core/lattice_calibration.hpp"
#include "core/number_density.hpp"
#include "core/support_list.hpp"
#include "tests/support/lattice.hpp"

using namespace fipsph;

namespace {
struct Setup {
  double d = 0.01;
  Kernel kernel{KernelType::WendlandC2, 1.2 * 0.01};
  Particles P;
  NeighbourSearch search{kernel.supportRadius(), kernel.supportRadius() * 1.2};
  SupportList pairs;
  explicit Setup(double jitter, int nx = 24, int ny = 24) {
    P = testing::latticeBlock(nx, ny, d, jitter);
    search.rebuild(P);
    pairs.build(P, search, kernel);
  }
  // interior: at least 3 d from the block edges (full support)
  [[nodiscard]] bool interior(Index i, int nx = 24, int ny = 24) const {
    const double m = 3.0 * d;
    return P.x[i] > m && P.x[i] < nx * d - m && P.y[i] > m && P.y[i] < ny * d - m;
  }
};
constexpr auto all = [](Index, std::int64_t) { return true; };
}  // namespace

TEST_CASE("corrected gradient of a linear field is exact on any particle set", "[operators]") {
  Setup s(0.3);
  CorrectionMatrices L;
  L.compute(s.P, s.pairs, 0.1, all);
  // phi = 3 x - 2 y + 1: gradient (3, -2)
  for (Index i = 0; i < s.P.size(); ++i) {
    if (L.xx[i] == 1.0 && L.xy[i] == 0.0 && L.yy[i] == 1.0) continue;  // identity fallback
    double gx = 0, gy = 0;
    const double phiI = 3 * s.P.x[i] - 2 * s.P.y[i] + 1;
    for (std::int64_t k = s.pairs.begin(i); k < s.pairs.end(i); ++k) {
      const Index j = s.pairs.j[k];
      const double c = s.P.V[j] * (3 * s.P.x[j] - 2 * s.P.y[j] + 1 - phiI) * s.pairs.f[k];
      gx += c * (L.xx[i] * s.pairs.dx[k] + L.xy[i] * s.pairs.dy[k]);
      gy += c * (L.xy[i] * s.pairs.dx[k] + L.yy[i] * s.pairs.dy[k]);
    }
    REQUIRE(gx == Approx(3.0).margin(1e-11));
    REQUIRE(gy == Approx(-2.0).margin(1e-11));
  }
}

TEST_CASE("uncorrected gradient of x is 0.9638 on the lattice", "[operators]") {
  Setup s(0.0);
  for (Index i = 0; i < s.P.size(); ++i) {
    if (!s.interior(i)) continue;
    double gx = 0;
    for (std::int64_t k = s.pairs.begin(i); k < s.pairs.end(i); ++k)
      gx += s.P.V[s.pairs.j[k]] * (s.P.x[s.pairs.j[k]] - s.P.x[i]) * s.pairs.f[k] * s.pairs.dx[k];
    REQUIRE(gx == Approx(0.9638).margin(5e-5));
  }
}

TEST_CASE("calibrated Laplacian: x^2 and y^2 give 2 while x y and linear fields give 0 on the lattice", "[operators]") {
  Setup s(0.0);
  for (auto type : {LaplacianType::Morris, LaplacianType::HigherOrder}) {
    const auto c = calibrateOnLattice(s.kernel, type, s.d);
    for (Index i = 0; i < s.P.size(); ++i) {
      if (!s.interior(i)) continue;
      double lx2 = 0, ly2 = 0, lxy = 0, llin = 0;
      const double xi = s.P.x[i], yi = s.P.y[i];
      for (std::int64_t k = s.pairs.begin(i); k < s.pairs.end(i); ++k) {
        const Index j = s.pairs.j[k];
        const double r2 = s.pairs.dx[k] * s.pairs.dx[k] + s.pairs.dy[k] * s.pairs.dy[k];
        const double K = c.cK * s.P.V[j] * laplacianWeight(type, s.kernel, r2, s.pairs.f[k]);
        const double xj = s.P.x[j], yj = s.P.y[j];
        lx2 += K * (xj * xj - xi * xi);
        ly2 += K * (yj * yj - yi * yi);
        lxy += K * (xj * yj - xi * yi);
        llin += K * (5 * (xj - xi) - 7 * (yj - yi));
      }
      REQUIRE(lx2 == Approx(2.0).margin(1e-9));
      REQUIRE(ly2 == Approx(2.0).margin(1e-9));
      REQUIRE(lxy == Approx(0.0).margin(1e-9));
      REQUIRE(llin == Approx(0.0).margin(1e-7));
    }
  }
}

TEST_CASE("calibrated HS source equals -n0 div u for a linear velocity on the lattice", "[operators]") {
  Setup s(0.0);
  const auto c = calibrateOnLattice(s.kernel, LaplacianType::Morris, s.d);
  // u = (0.7 x + 0.2 y, -0.3 x + 0.4 y): div u = 1.1
  for (Index i = 0; i < s.P.size(); ++i) {
    s.P.u[i] = 0.7 * s.P.x[i] + 0.2 * s.P.y[i];
    s.P.v[i] = -0.3 * s.P.x[i] + 0.4 * s.P.y[i];
  }
  const BodyForce none;
  const PairVelocity vel{s.P, none, 0.0};
  for (Index i = 0; i < s.P.size(); ++i) {
    if (!s.interior(i)) continue;
    const double rate = numberDensityRate(i, s.pairs, s.P, vel, all);
    REQUIRE(c.cS * rate == Approx(-c.n0 * 1.1).epsilon(1e-12));
    // uncalibrated ratio 0.947 of docs/method.md section 6
    REQUIRE(rate / (-c.n0 * 1.1) == Approx(0.947).margin(5e-4));
  }
}

TEST_CASE("number density on the lattice is n0 inside and lower at the edges", "[operators]") {
  Setup s(0.0);
  const auto c = calibrateOnLattice(s.kernel, LaplacianType::Morris, s.d);
  std::vector<double> n(s.P.size());
  numberDensity(s.P, s.pairs, s.kernel, n);
  for (Index i = 0; i < s.P.size(); ++i) {
    const double edge = std::min({s.P.x[i], 24 * s.d - s.P.x[i], s.P.y[i], 24 * s.d - s.P.y[i]});
    if (edge > 2.4 * s.d) REQUIRE(n[i] == Approx(c.n0).epsilon(1e-12));  // full support
    if (edge < 2.0 * s.d) REQUIRE(n[i] < c.n0 - 1e-3);                  // truncated support
  }
}

namespace {
// The free-surface flags of a particle set (docs/method.md section 4, today's thresholds).
std::vector<std::uint8_t> surfaceFlags(const Particles& P, const SupportList& pairs, const Kernel& kernel, double d,
                                       bool lambdaSinglePhaseOnly, double lambda = 0.55) {
  const LatticeConstants lat = calibrateOnLattice(kernel, LaplacianType::Morris, d);
  std::vector<double> n(static_cast<std::size_t>(P.size()));
  numberDensity(P, pairs, kernel, n);
  FreeSurfaceParams prm{lat.n0, d, 0.97, 0.15, 0.75, lambda, lat.rawGradient, lambdaSinglePhaseOnly};
  std::vector<std::uint8_t> surface(static_cast<std::size_t>(P.size()));
  detectFreeSurface(P, pairs, n, prm, surface);
  return surface;
}
}  // namespace

TEST_CASE("free surface on a lattice block: the edge layer is flagged and the interior is not", "[operators][free_surface]") {
  Setup s(0.0);
  const auto surface = surfaceFlags(s.P, s.pairs, s.kernel, s.d, false);
  for (Index i = 0; i < s.P.size(); ++i) {
    const bool edge = std::min({s.P.x[i], s.P.y[i], 24 * s.d - s.P.x[i], 24 * s.d - s.P.y[i]}) < s.d;
    INFO("particle at " << s.P.x[i] / s.d << ", " << s.P.y[i] / s.d << " d");
    if (edge) CHECK(surface[static_cast<std::size_t>(i)] == 1);
    if (s.interior(i)) CHECK(surface[static_cast<std::size_t>(i)] == 0);
  }
}

// A particle with the lower half of its support empty but for two particles pressed against
// it (at (+-d/2, -0.15 d)): n/n0 = 1.34 and the centroid offset 0.11 d, so neither
// number-density test flags it, while the moment matrix's smallest eigenvalue is 0.53 of the
// lattice value, below 0.55: the eigenvalue test does. This is how a compressed cluster of
// caged light particles looks (docs/results-hard-cases.md, caged air). With
// lambda_supports: single_phase the test is left out once the two are of another phase.
TEST_CASE("the eigenvalue test with single_phase supports leaves out a particle that sees another phase", "[operators][free_surface]") {
  const double d = 0.01;
  const Kernel kernel{KernelType::WendlandC2, 1.2 * d};
  const auto flagsOfFirst = [&](int pressedPhase, bool singlePhaseOnly, double lambda = 0.55) {
    Particles P;
    GlobalId id = 0;
    P.add(0.0, 0.0, 0.0, 0.0, 1000.0 * d * d, 1000.0, 0, Kind::Fluid, id++);
    for (int j = 0; j <= 3; ++j)
      for (int i = -3; i <= 3; ++i)
        if (i != 0 || j != 0) P.add(i * d, j * d, 0.0, 0.0, 1000.0 * d * d, 1000.0, 0, Kind::Fluid, id++);
    for (const double x : {-0.5 * d, 0.5 * d})
      P.add(x, -0.15 * d, 0.0, 0.0, 1000.0 * d * d, 1000.0, static_cast<std::uint8_t>(pressedPhase), Kind::Fluid, id++);
    NeighbourSearch search{kernel.supportRadius(), kernel.supportRadius() * 1.2};
    search.rebuild(P);
    SupportList pairs;
    pairs.build(P, search, kernel);
    return surfaceFlags(P, pairs, kernel, d, singlePhaseOnly, lambda)[0];
  };
  CHECK(flagsOfFirst(0, false, 0.0) == 0);  // the number-density tests alone do not flag it
  CHECK(flagsOfFirst(0, false) == 1);
  CHECK(flagsOfFirst(0, true) == 1);   // one phase: the test applies
  CHECK(flagsOfFirst(1, false) == 1);
  CHECK(flagsOfFirst(1, true) == 0);   // another phase in the support: left out
}
