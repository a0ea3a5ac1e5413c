#include "core/scene/stream_function_map.hpp"

#include <algorithm>
#include <cmath>

namespace fipsph {

Point streamFunctionVelocity(const Expression& psi, double x, double y, double d) {
  const double e = 1e-4 * d;
  const double u = (psi.finite(x, y + e) - psi.finite(x, y - e)) / (2.0 * e);
  const double v = -(psi.finite(x + e, y) - psi.finite(x - e, y)) / (2.0 * e);
  return {u, v};
}

Point carryAlongStreamFunction(const Expression& psi, double x, double y, double d) {
  if (psi.empty()) return {x, y};
  const Point u0 = streamFunctionVelocity(psi, x, y, d);
  const double reach = std::hypot(u0.x, u0.y);  // displacement over unit time at the start [m]
  const int steps = std::clamp(static_cast<int>(std::ceil(reach / (0.1 * d))), 4, 64);
  const double h = 1.0 / steps;
  Point p{x, y};
  Point k1 = u0;
  for (int s = 0; s < steps; ++s) {
    if (s > 0) k1 = streamFunctionVelocity(psi, p.x, p.y, d);
    const Point k2 = streamFunctionVelocity(psi, p.x + 0.5 * h * k1.x, p.y + 0.5 * h * k1.y, d);
    const Point k3 = streamFunctionVelocity(psi, p.x + 0.5 * h * k2.x, p.y + 0.5 * h * k2.y, d);
    const Point k4 = streamFunctionVelocity(psi, p.x + h * k3.x, p.y + h * k3.y, d);
    p.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    p.y += h / 6.0 * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
  }
  return p;
}

}  // namespace fipsph
