// A run decomposed over MPI ranks writes whole states (the frames, the failing and the last
// good state) from its first rank: the owned particles of every rank gathered there, in
// global-id order (docs/parallel.md, "output"). One exchange per frame, not per step.
#pragma once

#include <cstdint>
#include <vector>

#include "core/particle_gather.hpp"
#include "core/particles.hpp"
#include "core/step_context.hpp"

namespace fipsph {

class IsphStepper;

struct GatheredState {
  Particles particles;                    // every rank's owned particles, sorted by global id
  std::vector<double> nOverN0;            // n_i / n0 (0 before the first step)
  std::vector<std::uint8_t> freeSurface;  // free-surface flag of the last step
  std::vector<PpeRole> roles;             // PPE role of the last step

  // Collective over the stepper's ranks. On rank 0 fills the members; elsewhere leaves them
  // empty. The stepper must be decomposed (stepper.domain() not null).
  void gather(const IsphStepper& stepper);
  // The particles alone (the state a guard kept before the step that broke). Collective.
  void gather(const Particles& P, Index owned, const ParticleDomain& domain);

 private:
  std::vector<double> nOverN0Local_, surfaceLocal_, roleLocal_;  // this rank's, as doubles
  GatheredParticles gathered_;
};

}  // namespace fipsph
