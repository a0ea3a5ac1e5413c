#include "core/free_surface.hpp"

#include <algorithm>
#include <cmath>

namespace fipsph {

namespace {
bool otherPhaseNeighbour(const Particles& P, const SupportList& pairs, Index i) {
  for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
    const Index j = pairs.j[k];
    if (P.kind[j] == Kind::Fluid && P.phase[j] != P.phase[i]) return true;
  }
  return false;
}
}  // namespace

std::int64_t detectFreeSurface(const Particles& P, const SupportList& pairs,
                               std::span<const double> n, const FreeSurfaceParams& prm,
                               std::span<std::uint8_t> surface) {
  std::int64_t count = 0;
  const double nLow = prm.beta * prm.n0, nVeryLow = prm.betaLow * prm.n0;
  const double offset2 = (prm.offset * prm.d) * (prm.offset * prm.d);
  const double lambdaLimit = prm.lambdaMin * prm.lambdaLattice;
  for (Index i = 0; i < P.size(); ++i) {
    surface[i] = 0;
    if (P.kind[i] != Kind::Fluid) continue;
    bool onSurface = n[i] < nVeryLow;
    if (!onSurface && lambdaLimit > 0.0 && !(prm.lambdaSinglePhaseOnly && otherPhaseNeighbour(P, pairs, i))) {
      double mxx = 0.0, mxy = 0.0, myy = 0.0;
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
        const double c = -P.V[pairs.j[k]] * pairs.f[k];
        mxx += c * pairs.dx[k] * pairs.dx[k];
        mxy += c * pairs.dx[k] * pairs.dy[k];
        myy += c * pairs.dy[k] * pairs.dy[k];
      }
      const double tr = mxx + myy, det = mxx * myy - mxy * mxy;
      const double lambda = 0.5 * (tr - std::sqrt(std::max(0.0, tr * tr - 4.0 * det)));
      onSurface = lambda < lambdaLimit;
    }
    if (!onSurface && n[i] < nLow) {
      double cx = 0.0, cy = 0.0;
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
        const double c = P.V[pairs.j[k]] * pairs.w[k];
        cx -= c * pairs.dx[k];  // x_j - x_i = -dx
        cy -= c * pairs.dy[k];
      }
      cx /= prm.n0;
      cy /= prm.n0;
      onSurface = cx * cx + cy * cy > offset2;
    }
    if (onSurface) {
      surface[i] = 1;
      ++count;
    }
  }
  return count;
}

}  // namespace fipsph
