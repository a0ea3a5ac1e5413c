#include "core/parallel/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/parallel/particle_packet.hpp"
#include "core/parallel/trilinos_exchange.hpp"

namespace fipsph {

namespace {

using parallel::kParticlePacket;
using parallel::packParticle;
using parallel::unpackParticle;

// The particles of P in global-id order (every array permuted together).
void sortByGid(Particles& P) {
  std::vector<Index> order(static_cast<std::size_t>(P.size()));
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return P.gid[a] < P.gid[b]; });
  std::vector<double> s;
  std::vector<std::uint8_t> b;
  std::vector<GlobalId> g;
  P.permute(order, s, b, g);
}

}  // namespace

struct Decomposition::Impl {
  int rank = parallel::commRank();
  int ranks = parallel::commSize();
};

Decomposition::Decomposition() : impl_(std::make_unique<Impl>()) {}
Decomposition::~Decomposition() = default;

int Decomposition::rank() const { return impl_->rank; }
int Decomposition::ranks() const { return impl_->ranks; }

std::vector<int> Decomposition::partition(const Particles& P, double imbalance, std::vector<double>* boxes) const {
  const Index n = P.size();
  std::vector<int> owner(static_cast<std::size_t>(n), rank());
  if (ranks() == 1) return owner;
  const std::vector<int> parts =
      parallel::bisectionParts(static_cast<std::size_t>(n), P.gid.data(), P.x.data(), P.y.data(), imbalance, boxes);
  std::copy(parts.begin(), parts.end(), owner.begin());
  return owner;
}

void Decomposition::migrate(Particles& P, std::span<const int> owner) const {
  if (owner.size() != static_cast<std::size_t>(P.size()))
    throw std::invalid_argument(fmt::format("Decomposition::migrate: {} owners for {} particles", owner.size(), P.size()));
  const int me = rank();
  Particles kept;
  std::vector<int> procs;
  std::vector<double> exports;
  for (Index i = 0; i < P.size(); ++i) {
    const int q = owner[static_cast<std::size_t>(i)];
    if (q < 0 || q >= ranks())
      throw std::invalid_argument(fmt::format("Decomposition::migrate: owner {} of particle {} is not a rank", q, P.gid[i]));
    if (q == me) {
      double one[kParticlePacket];
      packParticle(P, i, one);
      unpackParticle(one, kept);
    } else {
      procs.push_back(q);
      packParticle(P, i, exports);
    }
  }
  const std::vector<double> imports = parallel::exchange(procs, exports, kParticlePacket);
  for (std::size_t k = 0; k < imports.size(); k += kParticlePacket) unpackParticle(imports.data() + k, kept);
  sortByGid(kept);
  P = std::move(kept);
}

Decomposition::HaloSends Decomposition::haloSends(const Particles& P, Index count, double margin) const {
  // every rank's box [xlo, ylo, xhi, yhi] (an empty rank: an inverted box that contains nothing)
  const double inf = std::numeric_limits<double>::infinity();
  double box[4] = {inf, inf, -inf, -inf};
  for (Index i = 0; i < count; ++i) {
    box[0] = std::min(box[0], P.x[i]);
    box[1] = std::min(box[1], P.y[i]);
    box[2] = std::max(box[2], P.x[i]);
    box[3] = std::max(box[3], P.y[i]);
  }
  const std::vector<double> boxes = parallel::gatherAll({box[0], box[1], box[2], box[3]});
  HaloSends sends;
  for (int q = 0; q < ranks(); ++q) {
    if (q == rank()) continue;
    const double* b = &boxes[4 * static_cast<std::size_t>(q)];
    // a rank whose widened box misses this rank's box gets nothing: the particle loop runs for
    // the neighbours only (O(particles x neighbours), not x ranks)
    if (b[0] - margin > box[2] || b[2] + margin < box[0] || b[1] - margin > box[3] || b[3] + margin < box[1]) continue;
    for (Index i = 0; i < count; ++i)
      if (P.x[i] >= b[0] - margin && P.x[i] <= b[2] + margin && P.y[i] >= b[1] - margin && P.y[i] <= b[3] + margin) {
        sends.procs.push_back(q);
        sends.index.push_back(i);
      }
  }
  return sends;
}

Particles Decomposition::halo(const Particles& owned, double margin) const {
  const HaloSends sends = haloSends(owned, owned.size(), margin);
  std::vector<double> exports;
  for (const Index i : sends.index) packParticle(owned, i, exports);
  const std::vector<double> imports = parallel::exchange(sends.procs, exports, kParticlePacket);
  Particles h;
  for (std::size_t k = 0; k < imports.size(); k += kParticlePacket) unpackParticle(imports.data() + k, h);
  sortByGid(h);
  return h;
}

}  // namespace fipsph
