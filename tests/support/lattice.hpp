// Test helpers: particle blocks on a square lattice, optionally jittered.
#pragma once

#include <random>

#include "core/kernel.hpp"
#include "core/neighbour_search.hpp"
#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph::testing {

// nx x ny fluid particles at ((i + 1/2) d, (j + 1/2) d), each moved by a uniform random
// offset in [-jitter d, jitter d]^2 (reproducible: fixed seed).
inline Particles latticeBlock(int nx, int ny, double d, double jitter = 0.0,
                              double rho = 1000.0, unsigned seed = 12345) {
  Particles P;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter * d, jitter * d);
  GlobalId id = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double x = (i + 0.5) * d + (jitter > 0 ? u(gen) : 0.0);
      const double y = (j + 0.5) * d + (jitter > 0 ? u(gen) : 0.0);
      P.add(x, y, 0.0, 0.0, rho * d * d, rho, 0, Kind::Fluid, id++);
    }
  return P;
}

// A lattice block with its support pairs (Wendland C2, h = 1.2 d): particles may be edited,
// then rebuild() refreshes the pairs.
struct LatticePairs {
  int nx, ny;
  double d;  // [m]
  Kernel kernel;
  Particles P;
  NeighbourSearch search;
  SupportList pairs;
  LatticePairs(int nx_, int ny_, double d_, double jitter = 0.0, double rho = 1000.0)
      : nx(nx_), ny(ny_), d(d_), kernel(KernelType::WendlandC2, 1.2 * d_),
        P(latticeBlock(nx_, ny_, d_, jitter, rho)),
        search(kernel.supportRadius(), kernel.supportRadius() * 1.2) {
    rebuild();
  }
  void rebuild() {
    search.rebuild(P);
    pairs.build(P, search, kernel);
  }
  // at least 3 d from the block's edges: a full support
  [[nodiscard]] bool interior(Index i) const {
    const double m = 3.0 * d;
    return P.x[i] > m && P.x[i] < nx * d - m && P.y[i] > m && P.y[i] < ny * d - m;
  }
};

}  // namespace fipsph::testing
