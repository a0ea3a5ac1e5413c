#include "core/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

#include "core/velocity_shift_correction.hpp"

namespace fipsph {

ParticleShifting::Result ParticleShifting::apply(const ShiftingParams& prm, double dt, Particles& P,
                               const SupportList& pairs, std::span<const std::uint8_t> surface) {
  const Index n = P.size();
  sx_.assign(n, 0.0);
  sy_.assign(n, 0.0);
  cu_.assign(n, 0.0);
  cv_.assign(n, 0.0);
  const double cap = prm.maxShift * prm.d;
  Result res;
  for (Index i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    // grad C (over every neighbour, walls included: they keep fluid off the wall), the
    // centroid offset (for the surface normal), and the velocity moments for grad u
    double gcx = 0, gcy = 0, cx = 0, cy = 0, ox = 0, oy = 0;  // ox, oy: towards the other phase
    VelocityShiftCorrection grad;
    // the free surface (and with shifting_normal = near_surface the particles next to it)
    // shifts along the surface only: the concentration falls towards the surface, and its
    // gradient would carry them outwards
    bool nearSurface = surface[i] != 0;
    for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
      const Index j = pairs.j[k];
      const double c = P.V[j] * pairs.f[k];
      gcx += c * pairs.dx[k];
      gcy += c * pairs.dy[k];
      cx -= P.V[j] * pairs.w[k] * pairs.dx[k];
      cy -= P.V[j] * pairs.w[k] * pairs.dy[k];
      if (P.kind[j] != Kind::Fluid) continue;
      nearSurface = nearSurface || (prm.nearSurface && surface[j] != 0);
      if (P.phase[j] != P.phase[i]) {
        ox -= P.V[j] * pairs.w[k] * pairs.dx[k];
        oy -= P.V[j] * pairs.w[k] * pairs.dy[k];
      }
      grad.add(c, pairs.dx[k], pairs.dy[k], P.u[j] - P.u[i], P.v[j] - P.v[i]);
    }
    const double speed = std::hypot(P.u[i], P.v[i]);
    double sx = -prm.coefficient * prm.h * speed * dt * gcx;
    double sy = -prm.coefficient * prm.h * speed * dt * gcy;
    if (nearSurface) {
      const double c = std::hypot(cx, cy);
      if (c > 0.0) {
        const double ox = -cx / c, oy = -cy / c;  // outward normal
        const double out = sx * ox + sy * oy;
        sx -= out * ox;
        sy -= out * oy;
      }
    }
    // next to another phase, shift along the interface only: moving across it would carry
    // one fluid into the other (the interface normal points to the other phase's centroid)
    if (const double o = std::hypot(ox, oy); o > 0.0) {
      const double nx = ox / o, ny = oy / o, across = sx * nx + sy * ny;
      sx -= across * nx;
      sy -= across * ny;
    }
    const double len = std::hypot(sx, sy);
    if (len > cap) {
      sx *= cap / len;
      sy *= cap / len;
    }
    if (i < (prm.owned < 0 ? n : prm.owned) && std::min(len, cap) > res.maxShift) {
      res.maxShift = std::min(len, cap);
      res.maxParticle = i;
    }
    sx_[i] = sx;
    sy_[i] = sy;
    grad.forShift(sx, sy, prm.minDet, cu_[i], cv_[i]);
  }
  for (Index i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    P.x[i] += sx_[i];
    P.y[i] += sy_[i];
    P.u[i] += cu_[i];
    P.v[i] += cv_[i];
  }
  return res;
}

}  // namespace fipsph
