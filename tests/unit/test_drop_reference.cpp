// The exact oscillating-drop solution against the table in docs/cases.md 3.2 [D]:
// A0 = Omega = 1: period 4.8272 s, a_max / R = 1.93185 at t = 1.2070 s;
// A0 = 0.5, Omega = 1: period 4.5674 s, a_max / R = 1.41421 at t = 1.1420 s.
// The bounds are half a unit in the last digit given, except for the first period: the ODE's
// period is 4.82734 s (RK4 at 1e-4 s and 2e-4 s agree to 1e-7), 1.4e-4 above the table, whose
// t_max = 1.2070 s (= P/4 = 1.20684 s) shows it was made with a ~1e-3 s step; the bound there
// is 2e-4 s (4e-5 relative, far inside the 2 % the drop test allows).
// Conservation law: ab = R^2 along the solution (da/dt = A a, db/dt = -A b).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "app/references/drop_ellipse_reference.hpp"
#include "app/references/series_extremum.hpp"

using namespace fipsph;

TEST_CASE("drop ODE reproduces the docs/cases.md table", "[reference][drop]") {
  struct Row {
    double A0, period, aMax, tMax;
  };
  struct Case {
    Row row;
    double periodMargin;
  };
  for (const Case& c : {Case{{1.0, 4.8272, 1.93185, 1.2070}, 2e-4}, Case{{0.5, 4.5674, 1.41421, 1.1420}, 5e-5}}) {
    const Row& r = c.row;
    DropEllipseSolution s(r.A0, 1.0, 1.0);
    double period = 0, aMax = 0, tMax = 0;
    s.characteristics(period, aMax, tMax);
    CHECK(period == Approx(r.period).margin(c.periodMargin));
    CHECK(aMax == Approx(r.aMax).margin(5e-6));
    CHECK(tMax == Approx(r.tMax).margin(5e-4));  // tMax is resolved to the 1e-4 s RK4 step
  }
}

TEST_CASE("drop ODE keeps ab = R^2", "[reference][drop]") {
  DropEllipseSolution s(1.0, 1.0, 1.0);
  for (double t : {0.5, 1.2, 2.4, 3.6, 4.8}) {
    const DropEllipseState e = s.at(t);
    CHECK(e.a * e.b == Approx(1.0).margin(1e-10));
  }
}

// fitExtremum (app/references/series_extremum.hpp) on synthetic series with a known answer.
// Reference: y = cos(2 pi t / T), extrema at t = 0, T/2, T; sampled irregularly and with noise
// of 0.2 % of the amplitude, as a particle measurement is.
TEST_CASE("fitExtremum finds the extremum of a noisy sampled cosine", "[reference][drop]") {
  const double T = 4.8;
  std::vector<double> t, y;
  std::uint32_t state = 12345;
  const auto uniform = [&] {  // a small LCG: the series must be the same on every machine
    state = state * 1664525u + 1013904223u;
    return (state >> 8) * (1.0 / 16777216.0);
  };
  for (double s = 0.0; s < T; s += 0.003 + 0.004 * uniform()) {
    t.push_back(s);
    y.push_back(std::cos(2.0 * M_PI * s / T) + 0.002 * (2.0 * uniform() - 1.0));
  }
  // start off-centre, as from the largest sample of a noisy series
  const auto mn = fitExtremum(t, y, 0.5 * T + 0.05, 0.1 * T);
  REQUIRE(mn);
  CHECK(mn->t == Approx(0.5 * T).margin(2e-3 * T));  // 0.2 % of the period
  CHECK(mn->y == Approx(-1.0).margin(0.01));          // the parabola's bias over +-T/10 is 0.7 %
  // a window with too few samples, or a straight series, gives no extremum
  CHECK_FALSE(fitExtremum(t, y, 0.5 * T, 1e-3));
  const std::vector<double> line{0, 1, 2, 3, 4, 5, 6}, lineY{0, 1, 2, 3, 4, 5, 6};
  CHECK_FALSE(fitExtremum(line, lineY, 3.0, 3.0));
}
