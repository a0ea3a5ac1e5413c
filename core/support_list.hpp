// The pairs inside the kernel support at the current positions, with their geometry.
//
// Built once per step from the Verlet list at the positions where the PPE is solved, so that
// every operator of the step (number density, correction matrix, source, Laplacian, gradient,
// FIP aggregates) reads the same precomputed pair data instead of recomputing kernels.
// Conventions (used by every operator in the code):
//   dx = x_i - x_j, dy = y_i - y_j   (vector from j to i)
//   w  = W(r_ij)                     [1/m^2]
//   f  = W'(r_ij) / r_ij  (<= 0)     [1/m^4], so grad_i W_ij = f * (dx, dy)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/kernel.hpp"
#include "core/neighbour_search.hpp"
#include "core/particles.hpp"

namespace fipsph {

struct SupportList {
  std::vector<std::int64_t> offsets;  // CSR over particles, size N + 1
  // pair data; entries past pairCount() are stale (the arrays keep the Verlet list's capacity)
  std::vector<Index> j;
  std::vector<double> dx, dy, w, f;

  [[nodiscard]] std::int64_t begin(Index i) const { return offsets[i]; }
  [[nodiscard]] std::int64_t end(Index i) const { return offsets[i + 1]; }
  [[nodiscard]] std::int64_t pairCount() const { return offsets.empty() ? 0 : offsets.back(); }

  // Fills the list from the Verlet list at the particles' current positions.
  void build(const Particles& particles, const NeighbourSearch& search, const Kernel& kernel);
};

}  // namespace fipsph
