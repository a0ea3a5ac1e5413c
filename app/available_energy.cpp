#include "app/available_energy.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace fipsph {

namespace {
double potential(const BodyForce& f, double x, double y) {
  const double rx = x - f.cx, ry = y - f.cy;
  return -(f.gx * x + f.gy * y) + 0.5 * f.omega2 * (rx * rx + ry * ry);
}

// Lattice positions inside any tank, at most `limit` + 1 of them (enough to decide).
std::vector<double> tankSlots(const Scene& scene, const BodyForce& f, std::size_t limit) {
  std::vector<double> phi;
  const double d = scene.d;
  for (const WallSpec& w : scene.walls) {
    const double x0 = scene.latticeOrigin.x + d * std::ceil((w.min.x - scene.latticeOrigin.x) / d);
    const double y0 = scene.latticeOrigin.y + d * std::ceil((w.min.y - scene.latticeOrigin.y) / d);
    for (double y = y0; y < w.max.y; y += d)
      for (double x = x0; x < w.max.x; x += d) {
        bool earlier = false;  // inside a tank listed before: counted there
        for (const WallSpec& v : scene.walls) {
          if (&v == &w) break;
          earlier = earlier || (x >= v.min.x && x < v.max.x && y >= v.min.y && y < v.max.y);
        }
        if (!earlier) phi.push_back(potential(f, x, y));
        if (phi.size() > 4 * limit + 1024) return phi;  // bounded: the lowest ones are what counts
      }
  }
  return phi;
}
}  // namespace

AvailableEnergy availableEnergy(const Scene& scene, const Particles& P, const BodyForce& f) {
  AvailableEnergy e;
  std::vector<double> masses, own;
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double phi = potential(f, P.x[i], P.y[i]);
    e.initial += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.v[i] * P.v[i]) + P.m[i] * phi;
    masses.push_back(P.m[i]);
    own.push_back(phi);
  }
  std::vector<double> slots = tankSlots(scene, f, masses.size());
  if (slots.size() < masses.size()) slots = own;  // no tank holds the fluid: its own positions
  std::sort(masses.begin(), masses.end(), std::greater<>());
  std::partial_sort(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(masses.size()), slots.end());
  for (std::size_t k = 0; k < masses.size(); ++k) e.minimal += masses[k] * slots[k];
  return e;
}

}  // namespace fipsph
