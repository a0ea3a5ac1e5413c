// The time and value of an extremum of a sampled series y(t), by a least-squares parabola over
// every sample within +-halfWidth of the extremum, the window re-centred on the parabola's
// vertex until it settles (docs/cases.md 3.2, "measuring the period").
//
// Why not the three samples around the largest (smallest) one: a particle measurement of a
// smooth quantity carries sample-to-sample noise (particles crossing the core's boundary, the
// shifting), and near a flat extremum the three-point vertex moves by several steps with it
// (two runs whose a(t) agree to the eye: docs/cases.md 3.2).
// A symmetric window makes the fit unbiased for any extremum that is locally symmetric (a
// cosine, the drop's a(t)), and averages the noise over all its samples.
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>

namespace fipsph {

struct Extremum {
  double t = 0.0, y = 0.0;
};

// Starts from the window centred at tc; nullopt when a window holds fewer than five samples,
// the fit is flat, or its vertex leaves the window; with kind = +1 (a maximum) or -1 (a
// minimum), also when the parabola opens the other way (0: either).
inline std::optional<Extremum> fitExtremum(std::span<const double> t, std::span<const double> y,
                                           double tc, double halfWidth, int kind = 0) {
  for (int iteration = 0; iteration < 20; ++iteration) {
    // normal equations of y = c0 + c1 s + c2 s^2, s = (t - tc) / halfWidth
    double m[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
    std::size_t count = 0;
    for (std::size_t k = 0; k < t.size() && k < y.size(); ++k) {
      const double s = (t[k] - tc) / halfWidth;
      if (std::abs(s) > 1.0) continue;
      double p = 1.0;
      for (int q = 0; q < 5; ++q, p *= s) {
        m[q] += p;
        if (q < 3) r[q] += p * y[k];
      }
      ++count;
    }
    if (count < 5) return std::nullopt;
    // solve [[m0 m1 m2] [m1 m2 m3] [m2 m3 m4]] c = r by Cramer's rule (3 x 3, well scaled in s)
    const auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double h, double i) {
      return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    };
    const double D = det3(m[0], m[1], m[2], m[1], m[2], m[3], m[2], m[3], m[4]);
    if (D == 0.0) return std::nullopt;
    const double c0 = det3(r[0], m[1], m[2], r[1], m[2], m[3], r[2], m[3], m[4]) / D;
    const double c1 = det3(m[0], r[0], m[2], m[1], r[1], m[3], m[2], r[2], m[4]) / D;
    const double c2 = det3(m[0], m[1], r[0], m[1], m[2], r[1], m[2], m[3], r[2]) / D;
    if (c2 == 0.0 || (kind > 0 && c2 > 0.0) || (kind < 0 && c2 < 0.0)) return std::nullopt;
    const double s = -c1 / (2.0 * c2);
    if (!(std::abs(s) <= 1.0)) return std::nullopt;
    tc += s * halfWidth;
    if (std::abs(s) < 1e-9) return Extremum{tc, c0 - c1 * c1 / (4.0 * c2)};
  }
  return std::nullopt;
}

}  // namespace fipsph
