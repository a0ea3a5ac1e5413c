#include "core/parallel/distributed_domain.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/parallel/particle_packet.hpp"

namespace fipsph {

DistributedDomain::DistributedDomain() = default;

int DistributedDomain::launchedRanks() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MV2_COMM_WORLD_SIZE"})
    if (const char* n = std::getenv(var); n != nullptr && std::atoi(n) > 1) return std::atoi(n);
  return 1;
}

int DistributedDomain::launchedRank() {
  if (launchedRanks() <= 1) return 0;
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK", "MV2_COMM_WORLD_RANK"})
    if (const char* n = std::getenv(var); n != nullptr) return std::atoi(n);
  return 0;
}

void DistributedDomain::abortAll(int code) { parallel::abortAll(code); }

Index DistributedDomain::distribute(Particles& P, double margin) {
  // every rank starts from the whole scene: keep every ranks-th particle, then let the
  // partition send each where it belongs
  Particles mine;
  double packet[parallel::kParticlePacket];
  for (Index i = rank(); i < P.size(); i += ranks()) {
    parallel::packParticle(P, i, packet);
    parallel::unpackParticle(packet, mine);
  }
  P = std::move(mine);
  return redistribute(P, P.size(), margin);
}

Index DistributedDomain::redistribute(Particles& P, Index owned, double margin) {
  P.resize(static_cast<std::size_t>(owned));  // the halo copies go
  std::vector<int> owner;
  bool repartition = boxes_.empty();
  if (!repartition) {
    owner = ownersByBoxes(P);
    // the load the kept boxes would give: every rank's count for every rank
    std::vector<double> counts(static_cast<std::size_t>(ranks()), 0.0);
    for (const int q : owner) counts[static_cast<std::size_t>(q)] += 1.0;
    const std::span<const double> all = allGather(counts);
    std::vector<double> load(static_cast<std::size_t>(ranks()), 0.0);
    for (std::size_t k = 0; k < all.size(); ++k) load[k % load.size()] += all[k];
    double total = 0.0, most = 0.0;
    for (const double l : load) total += l, most = std::max(most, l);
    repartition = total > 0.0 && most > kRepartitionImbalance * total / ranks();
  }
  if (repartition) {
    owner = decomposition_.partition(P, kPartitionImbalance, &boxes_);
    ++traffic_.repartitions;
  }
  bool moves = false;
  for (const int q : owner) moves = moves || q != rank();
  ownersChanged_ = any(moves);
  traffic_.migrations += ownersChanged_;
  decomposition_.migrate(P, owner);  // sorted by global id
  owned_ = P.size();
  buildHalo(P, margin);
  ++traffic_.redistributions;
  return owned_;
}

// The rank whose box holds each particle (the lowest on a shared edge; outside every box,
// after a particle left the region the partition saw: the nearest box).
std::vector<int> DistributedDomain::ownersByBoxes(const Particles& P) const {
  std::vector<int> owner(static_cast<std::size_t>(P.size()), 0);
  const int parts = static_cast<int>(boxes_.size() / 4);
  const int me = rank();
  const double* mine = me < parts ? &boxes_[4 * static_cast<std::size_t>(me)] : nullptr;
  for (Index i = 0; i < P.size(); ++i) {
    // most particles stay strictly inside this rank's box (boxes tile the plane, so no other
    // holds them): decided without the loop over every rank's box
    if (mine && P.x[i] > mine[0] && P.x[i] < mine[2] && P.y[i] > mine[1] && P.y[i] < mine[3]) {
      owner[static_cast<std::size_t>(i)] = me;
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int q = 0; q < parts && best > 0.0; ++q) {
      const double* b = &boxes_[4 * static_cast<std::size_t>(q)];
      const double dx = std::max({b[0] - P.x[i], 0.0, P.x[i] - b[2]});
      const double dy = std::max({b[1] - P.y[i], 0.0, P.y[i] - b[3]});
      const double gap = dx * dx + dy * dy;
      if (gap < best) {
        best = gap;
        owner[static_cast<std::size_t>(i)] = q;
      }
    }
  }
  return owner;
}

void DistributedDomain::buildHalo(Particles& P, double margin) {
  Decomposition::HaloSends sends = decomposition_.haloSends(P, owned_, margin);
  sendIndex_ = std::move(sends.index);
  const std::vector<int>& procs = sends.procs;
  const std::size_t arriving = plan_.create(procs);
  exports_.resize(sendIndex_.size() * parallel::kParticlePacket);
  for (std::size_t k = 0; k < sendIndex_.size(); ++k)
    parallel::packParticle(P, sendIndex_[k], exports_.data() + k * parallel::kParticlePacket);
  imports_.resize(arriving * parallel::kParticlePacket);
  plan_.exchange(exports_.data(), parallel::kParticlePacket, imports_.data());
  traffic_.messages += static_cast<std::int64_t>(plan_.sendRanks());
  traffic_.valuesSent += static_cast<std::int64_t>(exports_.size());
  // the halo in global-id order: an order that does not depend on how the packets arrived
  std::vector<std::size_t> order(arriving);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto gidOf = [&](std::size_t k) { return imports_[k * parallel::kParticlePacket + 10]; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gidOf(a) < gidOf(b); });
  slotOf_.assign(arriving, 0);
  for (std::size_t s = 0; s < arriving; ++s) {
    slotOf_[order[s]] = static_cast<Index>(s);
    parallel::unpackParticle(imports_.data() + order[s] * parallel::kParticlePacket, P);
  }
}

void DistributedDomain::refresh(std::initializer_list<std::span<double>> fields,
                                std::initializer_list<std::span<std::uint8_t>> bytes) {
  const std::size_t packet = fields.size() + bytes.size();
  const std::size_t total = static_cast<std::size_t>(owned_) + slotOf_.size();
  for (const auto& f : fields)
    if (f.size() != total)
      throw std::logic_error(fmt::format("halo refresh: a field of {} entries for {} particles", f.size(), total));
  for (const auto& f : bytes)
    if (f.size() != total)
      throw std::logic_error(fmt::format("halo refresh: a field of {} entries for {} particles", f.size(), total));
  exports_.resize(sendIndex_.size() * packet);
  double* e = exports_.data();
  for (const Index i : sendIndex_) {
    for (const auto& f : fields) *e++ = f[static_cast<std::size_t>(i)];
    for (const auto& f : bytes) *e++ = f[static_cast<std::size_t>(i)];
  }
  imports_.resize(slotOf_.size() * packet);
  plan_.exchange(exports_.data(), packet, imports_.data());
  const double* m = imports_.data();
  for (const Index slot : slotOf_) {
    const std::size_t i = static_cast<std::size_t>(owned_ + slot);
    for (const auto& f : fields) f[i] = *m++;
    for (const auto& f : bytes) f[i] = static_cast<std::uint8_t>(*m++);
  }
  ++traffic_.refreshes;
  traffic_.messages += static_cast<std::int64_t>(plan_.sendRanks());
  traffic_.valuesSent += static_cast<std::int64_t>(exports_.size());
}

std::span<const double> DistributedDomain::allGather(std::span<const double> mine) const {
  gathered_.resize(mine.size() * static_cast<std::size_t>(ranks()));
  parallel::gatherAll(mine.data(), mine.size(), gathered_.data());
  return gathered_;
}

std::span<const double> DistributedDomain::gather(std::span<const double> mine, bool everyRank) const {
  parallel::gatherVariable(mine.data(), mine.size(), gathered_, everyRank);
  return gathered_;
}

}  // namespace fipsph
