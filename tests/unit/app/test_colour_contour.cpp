// The bubble benchmark's circularity measure (colour_contour.hpp) on lattice particle sets of
// known shape: a circle reads 1, an ellipse its exact circularity, to within what a lattice at
// the given resolution can resolve. The exact values: a circle's circularity is 1; an ellipse of
// semi-axes a, b has area pi a b and the perimeter the integral of sqrt(a^2 sin^2 + b^2 cos^2),
// summed here by the trapezoidal rule (spectrally accurate for a periodic integrand).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "app/references/colour_contour.hpp"

using namespace fipsph;

namespace {

// A box [0, 1] x [0, 1] m of lattice particles at spacing d: phase 1 inside the ellipse of
// semi-axes a, b about c, phase 0 outside.
Particles ellipseOnLattice(double d, double cx, double cy, double a, double b) {
  Particles P;
  GlobalId id = 0;
  const int n = static_cast<int>(std::lround(1.0 / d));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * d, y = (j + 0.5) * d;
      const double q = (x - cx) * (x - cx) / (a * a) + (y - cy) * (y - cy) / (b * b);
      const std::uint8_t phase = q < 1.0 ? 1 : 0;
      P.add(x, y, 0.0, 0.0, d * d, 1.0, phase, Kind::Fluid, id++);
    }
  return P;
}

double ellipsePerimeter(double a, double b) {
  const int n = 4096;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = 2.0 * std::numbers::pi * k / n;
    sum += std::hypot(a * std::sin(t), b * std::cos(t));
  }
  return sum * 2.0 * std::numbers::pi / n;
}

double circularity(const ContourMeasure& m) { return 2.0 * std::sqrt(std::numbers::pi * m.area) / m.perimeter; }

}  // namespace

// The colour is smoothed over twice the run's h (the reference's choice): over h itself the
// level-1/2 contour keeps the lattice's staircase and reads a circle 1.7-2.8 % short at every
// R / d (the staircase's wiggles have the lattice's slope whatever the resolution); over 2 h
// (h = 1.2 d) it reads 0.997-0.998, for the circle and the ellipse alike.
constexpr double kSmoothingOverD = 2.4;

namespace {
// The contour of `phase` among all of P's particles, the colour smoothed over kSmoothingOverD d.
ContourMeasure traced(const Particles& P, double d, std::uint8_t phase = 1) {
  const Kernel kernel(KernelType::WendlandC2, kSmoothingOverD * d);
  ColourContour contour;
  return contour.measure(P, P.size(), phase, kernel, d);
}
}  // namespace

TEST_CASE("colour contour: a lattice circle reads circularity 1 within 0.5 percent and its area within 1 percent", "[reference]") {
  for (const double radiusOverD : {10.0, 20.0, 40.0}) {
    const double R = 0.25, d = R / radiusOverD;
    // centres on, between and off the lattice points
    for (const double offset : {0.0, 0.5, 0.3137}) {
      const double c = 0.5 + offset * d;
      const Particles P = ellipseOnLattice(d, c, c, R, R);
      const ContourMeasure m = traced(P, d);
      INFO("R / d = " << radiusOverD << ", centre offset " << offset << " d: circularity " << circularity(m)
                      << ", area / (pi R^2) " << m.area / (std::numbers::pi * R * R));
      CHECK(std::abs(circularity(m) - 1.0) < 0.005);
      // the lattice disc itself holds pi R^2 only to a few lattice cells at R = 10 d
      if (radiusOverD >= 20.0) CHECK(std::abs(m.area / (std::numbers::pi * R * R) - 1.0) < 0.01);
    }
  }
}

TEST_CASE("colour contour: a lattice ellipse of axis ratio 2 reads its exact circularity within 0.5 percent", "[reference]") {
  for (const double minorOverD : {10.0, 20.0, 40.0}) {
    const double b = 0.15, a = 0.3, d = b / minorOverD;
    const double exact = 2.0 * std::numbers::pi * std::sqrt(a * b) / ellipsePerimeter(a, b);  // 0.9172
    for (const double offset : {0.0, 0.5, 0.3137}) {
      const double c = 0.5 + offset * d;
      const Particles P = ellipseOnLattice(d, c, c, a, b);
      const ContourMeasure m = traced(P, d);
      INFO("b / d = " << minorOverD << ", centre offset " << offset << " d: circularity " << circularity(m)
                      << " against exact " << exact);
      CHECK(std::abs(circularity(m) / exact - 1.0) < 0.005);
    }
  }
}

TEST_CASE("colour contour: no particle of the phase reads nothing", "[reference]") {
  const Particles P = ellipseOnLattice(0.05, 0.5, 0.5, 0.2, 0.2);
  const ContourMeasure m = traced(P, 0.05, 7);
  CHECK(m.perimeter == 0.0);
  CHECK(m.area == 0.0);
}

TEST_CASE("colour contour: an annulus reads both its boundaries and the area between them", "[reference]") {
  // phase 1 between r = 0.15 and 0.3 m about (0.5, 0.5), d = 0.0075 m (the inner radius 20 d):
  // the contour is two loops, the inner one traversed the other way round, so the perimeter is
  // 2 pi (0.3 + 0.15) and the signed area the ring's
  const double d = 0.0075, inner = 0.15, outer = 0.3;
  Particles P;
  GlobalId id = 0;
  const int n = static_cast<int>(std::lround(1.0 / d));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * d, y = (j + 0.5) * d, r = std::hypot(x - 0.5, y - 0.5);
      P.add(x, y, 0.0, 0.0, d * d, 1.0, r > inner && r < outer ? 1 : 0, Kind::Fluid, id++);
    }
  const ContourMeasure m = traced(P, d);
  const double perimeter = 2.0 * std::numbers::pi * (inner + outer), area = std::numbers::pi * (outer * outer - inner * inner);
  INFO("perimeter / exact " << m.perimeter / perimeter << ", area / exact " << m.area / area);
  CHECK(std::abs(m.perimeter / perimeter - 1.0) < 0.005);
  CHECK(std::abs(m.area / area - 1.0) < 0.01);
}

TEST_CASE("colour contour: two discs touching at a point read the area of both", "[reference]") {
  // discs of R = 0.2 m about (0.3, 0.5) and (0.7, 0.5) m touch at (0.5, 0.5): the grid cells
  // there are saddles, and the two loops' areas add up
  const double d = 0.01, R = 0.2;
  Particles P;
  GlobalId id = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      const double x = (i + 0.5) * d, y = (j + 0.5) * d;
      const bool in = std::hypot(x - 0.3, y - 0.5) < R || std::hypot(x - 0.7, y - 0.5) < R;
      P.add(x, y, 0.0, 0.0, d * d, 1.0, in ? 1 : 0, Kind::Fluid, id++);
    }
  const ContourMeasure m = traced(P, d);
  const double area = 2.0 * std::numbers::pi * R * R;
  INFO("area / exact " << m.area / area << ", perimeter / 4 pi R " << m.perimeter / (4.0 * std::numbers::pi * R));
  CHECK(std::abs(m.area / area - 1.0) < 0.01);
  // the smoothing bridges the contact over about one support: a little less than two circles
  CHECK(m.perimeter < 4.0 * std::numbers::pi * R);
  CHECK(m.perimeter > 0.9 * 4.0 * std::numbers::pi * R);
}
