// The conservative body force of a scene, f(x) = g - Omega^2 (x - c) [m/s^2], as one small
// value type. The wall-pressure treatment needs it (a dummy particle's pressure differs from its
// neighbour's by the hydrostatic rho f . dx), and so do the PPE's hydrostatic terms. It is not
// declared separately: the gravity and central-force effects add their parts to it
// (Effect::addConservativeForce, bodyForceOf in core/effects/effect_registry.hpp), the same
// objects whose accumulate() the predictor calls.
#pragma once

#include <cmath>

namespace fipsph {

// How the PPE continues the pressure into dummy particles (scheme.wall_pressure; docs/method.md section 8).
enum class WallPressureType {
  Hydrostatic,  // dummy pressure = row particle's pressure + rho f . (x_dummy - x_i) (Neumann dp/dn = rho f.n)
  Copy,         // dummy pressure = row particle's pressure (homogeneous Neumann)
};

struct BodyForce {
  double gx = 0.0, gy = 0.0;   // uniform part g [m/s^2]
  double omega2 = 0.0;         // central part Omega^2 [1/s^2]
  double cx = 0.0, cy = 0.0;   // centre of the central force [m]

  [[nodiscard]] bool any() const { return gx != 0.0 || gy != 0.0 || omega2 != 0.0; }
  [[nodiscard]] double fx(double x) const { return gx - omega2 * (x - cx); }
  [[nodiscard]] double fy(double y) const { return gy - omega2 * (y - cy); }

  // Hydrostatic pressure difference p_b - p_a = rho * integral of f . dl from a to b [Pa];
  // exact for the linear f above when evaluated at the midpoint.
  [[nodiscard]] double hydrostaticDifference(double rho, double xa, double ya, double xb,
                                             double yb) const {
    const double mx = 0.5 * (xa + xb), my = 0.5 * (ya + yb);
    return rho * (fx(mx) * (xb - xa) + fy(my) * (yb - ya));
  }

  // Phi(b) - Phi(a) per unit mass [m^2/s^2] for the displacement (dx, dy) = b - a, with
  // Phi = -g . x + 1/2 Omega^2 |x - c|^2 (f = -grad Phi); written in the displacement so that a
  // small move keeps its digits.
  [[nodiscard]] double potentialDifference(double xa, double ya, double dx, double dy) const {
    return -(gx * dx + gy * dy) + 0.5 * omega2 * (dx * (2.0 * (xa - cx) + dx) + dy * (2.0 * (ya - cy) + dy));
  }
};

}  // namespace fipsph
