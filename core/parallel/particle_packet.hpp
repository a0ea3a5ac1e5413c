// One particle as a packet of doubles, for the exchanges of core/parallel (migration, halo).
#pragma once

#include <cstddef>
#include <vector>

#include "core/particles.hpp"

namespace fipsph::parallel {

inline constexpr std::size_t kParticlePacket = 11;  // doubles: x y u v p m V rho phase kind gid

inline void packParticle(const Particles& P, Index i, double* out) {
  const double d[kParticlePacket] = {P.x[i], P.y[i], P.u[i], P.v[i], P.p[i], P.m[i], P.V[i], P.rho[i],
                                     static_cast<double>(P.phase[i]), static_cast<double>(P.kind[i]),
                                     static_cast<double>(P.gid[i])};  // ids exact below 2^53
  for (std::size_t k = 0; k < kParticlePacket; ++k) out[k] = d[k];
}

inline void packParticle(const Particles& P, Index i, std::vector<double>& out) {
  out.resize(out.size() + kParticlePacket);
  packParticle(P, i, out.data() + out.size() - kParticlePacket);
}

// Appends the particle of packet d to P.
inline void unpackParticle(const double* d, Particles& P) {
  P.add(d[0], d[1], d[2], d[3], d[5], d[7], static_cast<std::uint8_t>(d[8]),
        static_cast<Kind>(static_cast<int>(d[9])), static_cast<GlobalId>(d[10]));
  const Index i = P.size() - 1;
  P.p[i] = d[4];
  P.V[i] = d[6];
}

}  // namespace fipsph::parallel
