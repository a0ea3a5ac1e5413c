// Particles owned by MPI ranks by space (the particle side; docs/parallel.md):
// a partition of the positions (Zoltan2's multi-jagged coordinate bisection), the migration of
// particles to their owners and the halo: copies of the particles other ranks own that lie
// within a margin of this rank's own. Communication goes through Tpetra's Distributor (the
// sender-driven plan Tpetra's Import/Export use), so the only message layer is Trilinos'.
// No Trilinos type appears here; the one translation unit that includes Zoltan2 and Tpetra is
// core/parallel/trilinos_exchange.cpp.
//
// Not yet used by the run (it refuses several ranks): the stepper's stages on owned particles
// with halos come next (docs/parallel.md, "what is left").
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/particles.hpp"

namespace fipsph {

class Decomposition {
 public:
  // Over every rank of the job (MPI_COMM_WORLD); starts MPI and Kokkos if nothing has.
  Decomposition();
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  [[nodiscard]] int rank() const;
  [[nodiscard]] int ranks() const;

  // The rank each of this rank's particles belongs to: coordinate bisection (multi-jagged, cuts
  // along the axes, so every part is a box) of
  // every rank's positions together, one unit of load per particle, parts balanced within
  // `imbalance` (max load / mean load). Collective.
  // With `boxes`: also each rank's box from the cuts, [xlo, ylo, xhi, yhi] per rank.
  [[nodiscard]] std::vector<int> partition(const Particles& particles, double imbalance = 1.05,
                                           std::vector<double>* boxes = nullptr) const;

  // Sends particle i to rank owner[i] (every array, global id included); afterwards
  // `particles` holds the ones this rank owns, sorted by global id (an order that does not
  // depend on the order they arrived in). Collective.
  void migrate(Particles& particles, std::span<const int> owner) const;

  // The halo of `owned`: copies of the particles other ranks own whose position lies within
  // `margin` [m] of the bounding box of this rank's particles, sorted by global id. Each rank
  // sends what falls in the other ranks' boxes widened by the margin (one exchange of the
  // boxes, one of the particles). Collective.
  [[nodiscard]] Particles halo(const Particles& owned, double margin) const;

  // What the halo needs sent: every one of the first `count` particles that lies within
  // `margin` of another rank's bounding box (of its first `count`), to that rank; ordered by
  // rank, each rank's in index order (the order a Distributor plan wants). Collective.
  struct HaloSends {
    std::vector<int> procs;
    std::vector<Index> index;
  };
  [[nodiscard]] HaloSends haloSends(const Particles& particles, Index count, double margin) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fipsph
