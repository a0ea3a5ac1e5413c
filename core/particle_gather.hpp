// Every rank's owned particles gathered on rank 0 in global-id order, with per-particle fields
// of the caller's (docs/parallel.md): what a whole state written once is made of (frames, the
// failing state, checkpoints). One gather, not per step. No Trilinos here.
#pragma once

#include <initializer_list>
#include <span>
#include <vector>

#include "core/particle_domain.hpp"
#include "core/particles.hpp"

namespace fipsph {

struct GatheredParticles {
  Particles particles;                      // every rank's owned particles, sorted by global id
  std::vector<std::vector<double>> fields;  // the extra fields, in the same order
};

// Collective. `local` holds this rank's particles [0, owned) first; each extra field has at
// least `owned` values. On rank 0 `out` receives everything, on the other ranks it is left
// empty. `out` keeps its capacity between calls.
void gatherOwnedByGid(const ParticleDomain& domain, const Particles& local, Index owned,
                      std::initializer_list<std::span<const double>> extra, GatheredParticles& out);

}  // namespace fipsph
