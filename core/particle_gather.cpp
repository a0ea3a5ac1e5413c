#include "core/particle_gather.hpp"

#include <algorithm>
#include <numeric>

#include "core/parallel/particle_packet.hpp"

namespace fipsph {

void gatherOwnedByGid(const ParticleDomain& domain, const Particles& local, Index owned,
                      std::initializer_list<std::span<const double>> extra, GatheredParticles& out) {
  constexpr std::size_t packet = parallel::kParticlePacket;
  const std::size_t record = packet + extra.size();
  std::vector<double> mine(static_cast<std::size_t>(owned) * record);
  for (Index i = 0; i < owned; ++i) {
    double* r = mine.data() + static_cast<std::size_t>(i) * record;
    parallel::packParticle(local, i, r);
    std::size_t f = packet;
    for (const std::span<const double> field : extra) r[f++] = field[static_cast<std::size_t>(i)];
  }
  const std::span<const double> all = domain.gather(mine, false);
  const std::size_t count = all.size() / record;
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // (the global id is the packet's last entry)
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return all[a * record + packet - 1] < all[b * record + packet - 1]; });
  out.particles.resize(0);
  out.particles.reserve(count);
  out.fields.resize(extra.size());
  for (auto& f : out.fields) f.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double* r = all.data() + order[k] * record;
    parallel::unpackParticle(r, out.particles);
    for (std::size_t f = 0; f < extra.size(); ++f) out.fields[f][k] = r[packet + f];
  }
}

}  // namespace fipsph
