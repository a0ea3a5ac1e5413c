#include "core/parallel/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/parallel/trilinos_exchange.hpp"

namespace fipsph {

namespace {

constexpr std::size_t kPacket = 11;  // doubles per particle: x y u v p m V rho phase kind gid

void pack(const Particles& P, Index i, std::vector<double>& out) {
  out.insert(out.end(), {P.x[i], P.y[i], P.u[i], P.v[i], P.p[i], P.m[i], P.V[i], P.rho[i],
                         static_cast<double>(P.phase[i]), static_cast<double>(P.kind[i]),
                         static_cast<double>(P.gid[i])});
}

void unpack(const double* d, Particles& P) {
  P.add(d[0], d[1], d[2], d[3], d[5], d[7], static_cast<std::uint8_t>(d[8]), static_cast<Kind>(static_cast<int>(d[9])),
        static_cast<GlobalId>(d[10]));
  const Index i = P.size() - 1;
  P.p[i] = d[4];
  P.V[i] = d[6];
}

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

std::vector<int> Decomposition::partition(const Particles& P, double imbalance) const {
  const Index n = P.size();
  std::vector<int> owner(static_cast<std::size_t>(n), rank());
  if (ranks() == 1) return owner;
  const std::vector<int> parts = parallel::bisectionParts(static_cast<std::size_t>(n), P.gid.data(), P.x.data(), P.y.data(), imbalance);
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
      std::vector<double> one;
      pack(P, i, one);
      unpack(one.data(), kept);
    } else {
      procs.push_back(q);
      pack(P, i, exports);
    }
  }
  const std::vector<double> imports = parallel::exchange(procs, exports, kPacket);
  for (std::size_t k = 0; k < imports.size(); k += kPacket) unpack(imports.data() + k, kept);
  sortByGid(kept);
  P = std::move(kept);
}

Particles Decomposition::halo(const Particles& owned, double margin) const {
  // every rank's box [xlo, ylo, xhi, yhi] (an empty rank: an inverted box that contains nothing)
  const double inf = std::numeric_limits<double>::infinity();
  double box[4] = {inf, inf, -inf, -inf};
  for (Index i = 0; i < owned.size(); ++i) {
    box[0] = std::min(box[0], owned.x[i]);
    box[1] = std::min(box[1], owned.y[i]);
    box[2] = std::max(box[2], owned.x[i]);
    box[3] = std::max(box[3], owned.y[i]);
  }
  const std::vector<double> boxes = parallel::gatherAll({box[0], box[1], box[2], box[3]});
  std::vector<int> procs;
  std::vector<double> exports;
  for (Index i = 0; i < owned.size(); ++i)
    for (int q = 0; q < ranks(); ++q) {
      if (q == rank()) continue;
      const double* b = &boxes[4 * static_cast<std::size_t>(q)];
      if (owned.x[i] >= b[0] - margin && owned.x[i] <= b[2] + margin && owned.y[i] >= b[1] - margin &&
          owned.y[i] <= b[3] + margin) {
        procs.push_back(q);
        pack(owned, i, exports);
      }
    }
  const std::vector<double> imports = parallel::exchange(procs, exports, kPacket);
  Particles h;
  for (std::size_t k = 0; k < imports.size(); k += kPacket) unpack(imports.data() + k, h);
  sortByGid(h);
  return h;
}

}  // namespace fipsph
