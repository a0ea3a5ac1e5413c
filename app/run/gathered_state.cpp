#include "app/run/gathered_state.hpp"

#include <algorithm>
#include <numeric>
#include <span>

#include "core/isph_stepper.hpp"
#include "core/parallel/particle_packet.hpp"
#include "core/particle_domain.hpp"

namespace fipsph {

namespace {

// a particle's packet followed by n/n0, the free-surface flag and the PPE role
constexpr std::size_t kRecord = parallel::kParticlePacket + 3;

}  // namespace

void GatheredState::gather(const IsphStepper& s) {
  const Particles& P = s.particles();
  const Index owned = s.ownedCount();
  const auto& n = s.numberDensity();
  const auto& surface = s.freeSurface();
  const auto& role = s.roles();
  const bool geometry = n.size() == static_cast<std::size_t>(P.size());
  mine_.resize(static_cast<std::size_t>(owned) * kRecord);
  for (Index i = 0; i < owned; ++i) {
    double* r = mine_.data() + static_cast<std::size_t>(i) * kRecord;
    parallel::packParticle(P, i, r);
    r[kRecord - 3] = geometry ? n[i] / s.lattice().n0 : 0.0;
    r[kRecord - 2] = surface.size() == static_cast<std::size_t>(P.size()) ? surface[i] : 0.0;
    r[kRecord - 1] = role.size() == static_cast<std::size_t>(P.size()) ? static_cast<double>(role[i]) : 0.0;
  }
  const std::span<const double> all = s.domain()->gather(mine_, false);
  const std::size_t count = all.size() / kRecord;
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return all[a * kRecord + parallel::kParticlePacket - 1] < all[b * kRecord + parallel::kParticlePacket - 1];
  });
  particles.resize(0);
  particles.reserve(count);
  nOverN0.resize(count);
  freeSurface.resize(count);
  roles.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double* r = all.data() + order_[k] * kRecord;
    parallel::unpackParticle(r, particles);
    nOverN0[k] = r[kRecord - 3];
    freeSurface[k] = static_cast<std::uint8_t>(r[kRecord - 2]);
    roles[k] = static_cast<PpeRole>(static_cast<int>(r[kRecord - 1]));
  }
}

void GatheredState::gather(const Particles& P, Index owned, const ParticleDomain& domain) {
  constexpr std::size_t packet = parallel::kParticlePacket;
  mine_.resize(static_cast<std::size_t>(owned) * packet);
  for (Index i = 0; i < owned; ++i) parallel::packParticle(P, i, mine_.data() + static_cast<std::size_t>(i) * packet);
  const std::span<const double> all = domain.gather(mine_, false);
  const std::size_t count = all.size() / packet;
  order_.resize(count);
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::sort(order_.begin(), order_.end(),
            [&](std::size_t a, std::size_t b) { return all[a * packet + packet - 1] < all[b * packet + packet - 1]; });
  particles.resize(0);
  particles.reserve(count);
  for (std::size_t k = 0; k < count; ++k) parallel::unpackParticle(all.data() + order_[k] * packet, particles);
  nOverN0.clear();
  freeSurface.clear();
  roles.clear();
}

}  // namespace fipsph
