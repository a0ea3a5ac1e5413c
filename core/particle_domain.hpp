// How the stepper's particles are shared among MPI ranks (docs/parallel.md).
//
// A rank's Particles hold the particles it owns, [0, owned), followed by halo copies of
// particles other ranks own near its own. The stepper runs every per-particle loop over both
// (a halo copy's own neighbourhood is incomplete at the halo's outer edge, so what it computes
// there is discarded) and asks the domain to refresh the halo copies of the fields the next
// stage reads from neighbours. With one rank there is no domain at all: the stepper's loops
// are the one-core ones, unchanged.
//
// The implementation over MPI (Zoltan2 partition, Tpetra Distributor exchanges) is
// core/parallel/distributed_domain.hpp; nothing here includes Trilinos.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "core/particles.hpp"

namespace fipsph {

// What the halo refreshes and migrations moved, on this rank, since construction.
struct DomainTraffic {
  std::int64_t redistributions = 0;  // migrations + halo rebuilds
  std::int64_t repartitions = 0;     // of them, new partitions (the load passed the threshold)
  std::int64_t migrations = 0;       // of them, those that moved a particle to another rank
  std::int64_t refreshes = 0;        // halo refreshes (one exchange each)
  std::int64_t messages = 0;         // point-to-point messages this rank sent
  std::int64_t valuesSent = 0;       // doubles this rank sent (8 bytes each)
  // (their wall time is the stepper's "halo exchange" stage)
};

class ParticleDomain {
 public:
  virtual ~ParticleDomain() = default;

  [[nodiscard]] virtual int rank() const = 0;
  [[nodiscard]] virtual int ranks() const = 0;

  // `P` holds every particle of the scene on every rank (as built from the scene): keeps this
  // rank's share, then redistributes. Returns the owned count. Collective.
  virtual Index distribute(Particles& P, double margin) = 0;
  // `P` holds this rank's particles [0, owned) and halo copies after them. Drops the copies,
  // sends every owned particle to the rank its position belongs to now, and appends the new
  // halo: copies of the particles other ranks own within `margin` [m] of this rank's. Returns
  // the new owned count. Collective.
  virtual Index redistribute(Particles& P, Index owned, double margin) = 0;
  // Did the last (re)distribution move a particle to another rank (on any rank)? If not,
  // every rank owns the same particles in the same order as before.
  [[nodiscard]] virtual bool ownersChanged() const = 0;

  // The halo entries [owned, size) of these per-particle arrays take the values their owners
  // hold now: one exchange for all of them. Collective.
  virtual void refresh(std::initializer_list<std::span<double>> fields,
                       std::initializer_list<std::span<std::uint8_t>> bytes = {}) = 0;

  // Every rank's values (the same count on each), rank after rank; valid until the next call
  // (the step reduces with it several times: it allocates nothing once warm). Collective.
  [[nodiscard]] virtual std::span<const double> allGather(std::span<const double> mine) const = 0;

  // Every rank's values (the counts may differ), rank after rank: on the first rank, or on
  // every rank with `everyRank`; the other ranks get an empty view. Valid until the next call.
  // For what is read once or per frame (output, the references' set-up), not per step. Collective.
  [[nodiscard]] virtual std::span<const double> gather(std::span<const double> mine, bool everyRank) const = 0;

  [[nodiscard]] virtual DomainTraffic traffic() const = 0;

  // Reductions built on allGather (summed in rank order: the same at a fixed rank count).
  [[nodiscard]] double max(double v) const;
  [[nodiscard]] double sum(double v) const;
  [[nodiscard]] std::int64_t sum(std::int64_t v) const;
  [[nodiscard]] bool any(bool v) const;
  // Element-wise over the ranks, in place: one exchange for all the values.
  void sum(std::span<double> values) const;
  void max(std::span<double> values) const;
  // The sum over the ranks before this one.
  [[nodiscard]] std::int64_t exclusiveSum(std::int64_t v) const;
};

}  // namespace fipsph
