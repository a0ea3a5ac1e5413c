#include "core/support_list.hpp"

#include <cmath>

namespace fipsph {

void SupportList::build(const Particles& P, const NeighbourSearch& search, const Kernel& kernel) {
  const Index n = P.size();
  const double rs2 = kernel.supportRadius() * kernel.supportRadius();
  offsets.resize(n + 1);
  offsets[0] = 0;
  // The Verlet list bounds the support list. The arrays only grow: shrinking them to the pair
  // count and growing them back at the next build zero-filled the tail (the Verlet list's
  // skin) at every build, twice a step.
  const auto cap = static_cast<std::size_t>(search.pairCount());
  if (j.size() < cap) {
    j.resize(cap);
    dx.resize(cap);
    dy.resize(cap);
    w.resize(cap);
    f.resize(cap);
  }
  // Two passes. The first keeps the pairs inside the support without a branch (each Verlet
  // pair is written at slot k and kept by advancing k): whether a pair of the skin is inside is
  // unpredictable, and a mispredicted branch costs more than the distance test
  // (docs/performance.md, "The fixed costs of a small step, cut"). w holds r^2 until the
  // second pass evaluates the kernel.
  std::int64_t k = 0;
  for (Index i = 0; i < n; ++i) {
    const double xi = P.x[i], yi = P.y[i];
    for (const Index jj : search.neighbours(i)) {
      const double ddx = xi - P.x[jj], ddy = yi - P.y[jj];
      const double r2 = ddx * ddx + ddy * ddy;
      j[k] = jj;
      dx[k] = ddx;
      dy[k] = ddy;
      w[k] = r2;
      k += r2 < rs2 ? 1 : 0;
    }
    offsets[i + 1] = k;
  }
  for (std::int64_t p = 0; p < k; ++p) {
    const double r = std::sqrt(w[p]);
    w[p] = kernel.w(r);
    f[p] = kernel.dwdrOverR(r);
  }
}

}  // namespace fipsph
