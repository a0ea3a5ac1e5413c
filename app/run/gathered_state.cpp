#include "app/run/gathered_state.hpp"

#include <utility>

#include "core/isph_stepper.hpp"

namespace fipsph {

void GatheredState::gather(const IsphStepper& s) {
  const Particles& P = s.particles();
  const auto owned = static_cast<std::size_t>(s.ownedCount());
  const auto n = static_cast<std::size_t>(P.size());
  const auto& density = s.numberDensity();
  const auto& surface = s.freeSurface();
  const auto& role = s.roles();
  nOverN0Local_.resize(owned);
  surfaceLocal_.resize(owned);
  roleLocal_.resize(owned);
  for (std::size_t i = 0; i < owned; ++i) {
    nOverN0Local_[i] = density.size() == n ? density[i] / s.lattice().n0 : 0.0;
    surfaceLocal_[i] = surface.size() == n ? surface[i] : 0.0;
    roleLocal_[i] = role.size() == n ? static_cast<double>(role[i]) : 0.0;
  }
  gatherOwnedByGid(*s.domain(), P, s.ownedCount(), {nOverN0Local_, surfaceLocal_, roleLocal_}, gathered_);
  // (swapped, not copied: the two sets of buffers take turns, so a warm gather allocates nothing)
  std::swap(particles, gathered_.particles);
  nOverN0.swap(gathered_.fields[0]);
  const std::size_t count = nOverN0.size();
  freeSurface.resize(count);
  roles.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    freeSurface[k] = static_cast<std::uint8_t>(gathered_.fields[1][k]);
    roles[k] = static_cast<PpeRole>(static_cast<int>(gathered_.fields[2][k]));
  }
}

void GatheredState::gather(const Particles& P, Index owned, const ParticleDomain& domain) {
  gatherOwnedByGid(domain, P, owned, {}, gathered_);
  std::swap(particles, gathered_.particles);
  nOverN0.clear();
  freeSurface.clear();
  roles.clear();
}

}  // namespace fipsph
