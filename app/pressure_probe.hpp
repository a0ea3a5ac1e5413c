// A pressure probe (reference.probe, docs/cases.md 3.4: the impact-wall probe of the dam break):
// the Shepard average of the pressure of the fluid and wall particles within one kernel
// support of the point, p_probe = sum_j p_j V_j W(|x - x_j|) / sum_j V_j W(|x - x_j|) [Pa].
// Dummies are left out: their pressure is an extrapolation behind the wall, not a measurement.
// A brute-force pass over the particles: O(N) once per step, cheaper than the neighbour search.
#pragma once

#include "core/scene/scene.hpp"
#include "core/state_view.hpp"

namespace fipsph {

class PressureProbe {
 public:
  PressureProbe(double x, double y) : x_(x), y_(y) {}
  // NaN when no particle lies within the support (the probe is dry and outside everything).
  [[nodiscard]] double sample(const StateView& state) const;

 private:
  double x_, y_;  // [m]
};

}  // namespace fipsph
