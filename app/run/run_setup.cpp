#include "app/run/run_setup.hpp"

#include <fmt/format.h>

#include "core/parallel/distributed_domain.hpp"
#include "core/state_view.hpp"
#include "strategies/run_parts.hpp"

namespace fipsph {

Setup buildSetup(const Scene& scene, bool distributed) {
  Setup s;
  RunParts parts = buildRunParts(scene);
  const std::string modelName(parts.model->name());
  const std::string solverName = parts.solver->describe();
  std::unique_ptr<ParticleDomain> domain;
  if (distributed) domain = std::make_unique<DistributedDomain>();
  const Particles whole = parts.particles;  // before a decomposition keeps a rank's share
  s.stepper = std::make_unique<IsphStepper>(scene, std::move(parts), std::move(domain));
  s.energy = availableEnergy(scene, whole, s.stepper->bodyForce());
  const Particles& P = s.stepper->particles();
  const StateView state(*s.stepper);
  std::int64_t fluid = 0, wall = 0, dummy = 0;
  for (Index i = 0; i < state.owned; ++i) {
    fluid += P.kind[i] == Kind::Fluid;
    wall += P.kind[i] == Kind::Wall;
    dummy += P.kind[i] == Kind::Dummy;
  }
  fluid = state.sum(fluid);
  wall = state.sum(wall);
  dummy = state.sum(dummy);
  std::string effects;
  for (const auto& e : s.stepper->effects()) effects += fmt::format("{}{}", effects.empty() ? "" : ", ", e->name());
  const LatticeConstants& L = s.stepper->lattice();
  s.description = fmt::format(
      "scene '{}': {} particles ({} fluid, {} wall, {} dummy), d = {} m, h = {} m\n"
      "lattice: n0 = {:.6f}, c_S = {:.6f}, c_K = {:.6f}\n"
      "effects: {}\ninterface model: {}\nsolver: {}\nreference: {}",
      scene.name, fluid + wall + dummy, fluid, wall, dummy, scene.d, s.stepper->kernel().h(), L.n0, L.cS, L.cK,
      effects.empty() ? "none" : effects, modelName, solverName, scene.reference.type);
  return s;
}

}  // namespace fipsph
