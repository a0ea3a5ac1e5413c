// The ParticleDomain over MPI ranks (docs/parallel.md): particles owned by space,
// by the boxes of a Zoltan2 multi-jagged partition, kept until the load they give passes
// kRepartitionImbalance (largest rank / mean); migrated and copied into halos through
// Tpetra Distributor plans. The halo's plan is kept until the next redistribution, so a
// refresh is one exchange with no set-up.
#pragma once

#include <memory>
#include <vector>

#include "core/parallel/decomposition.hpp"
#include "core/parallel/trilinos_exchange.hpp"
#include "core/particle_domain.hpp"

namespace fipsph {

class DistributedDomain final : public ParticleDomain {
 public:
  DistributedDomain();  // every rank of MPI_COMM_WORLD

  // The rank count mpirun/mpiexec started this process with, from its environment (Open MPI,
  // MPICH/PMI, PMIx, MVAPICH), without starting MPI: 1 when started alone.
  [[nodiscard]] static int launchedRanks();
  // This process's rank among them, from the same environment (0 when started alone).
  [[nodiscard]] static int launchedRank();
  // An error on this rank: stops every rank with `code` (MPI_Abort) when MPI runs, so that no
  // rank waits for this one in a collective; returns when it does not.
  static void abortAll(int code);

  [[nodiscard]] int rank() const override { return decomposition_.rank(); }
  [[nodiscard]] int ranks() const override { return decomposition_.ranks(); }
  Index distribute(Particles& P, double margin) override;
  Index redistribute(Particles& P, Index owned, double margin) override;
  [[nodiscard]] bool ownersChanged() const override { return ownersChanged_; }

  // Zoltan2 balances the particle counts to this (largest / mean) ...
  static constexpr double kPartitionImbalance = 1.05;
  // ... and a new partition comes when the kept boxes would give the largest rank this much
  // more than the mean.
  static constexpr double kRepartitionImbalance = 1.10;
  void refresh(std::initializer_list<std::span<double>> fields,
               std::initializer_list<std::span<std::uint8_t>> bytes) override;
  [[nodiscard]] std::span<const double> allGather(std::span<const double> mine) const override;
  [[nodiscard]] std::span<const double> gather(std::span<const double> mine, bool everyRank) const override;
  [[nodiscard]] DomainTraffic traffic() const override { return traffic_; }

 private:
  void buildHalo(Particles& P, double margin);
  [[nodiscard]] std::vector<int> ownersByBoxes(const Particles& P) const;

  Decomposition decomposition_;
  parallel::ExchangePlan plan_;
  Index owned_ = 0;
  std::vector<double> boxes_;  // the partition's box of each rank, [xlo, ylo, xhi, yhi]
  bool ownersChanged_ = true;
  std::vector<Index> sendIndex_;  // the owned particle of each outgoing halo packet (by rank)
  std::vector<Index> slotOf_;     // arriving packet k -> halo slot (halo sorted by global id)
  std::vector<double> exports_, imports_;
  mutable std::vector<double> gathered_;  // allGather's result
  DomainTraffic traffic_;
};

}  // namespace fipsph
