#include "strategies/run_parts.hpp"

#include "core/kernel.hpp"
#include "core/particle_generation.hpp"
#include "strategies/registry.hpp"

namespace fipsph {

RunParts buildRunParts(const Scene& scene, const std::function<void(Particles&)>& editParticles) {
  const Kernel kernel(scene.scheme.kernel, scene.scheme.hOverD * scene.d);
  Particles particles = generateParticles(scene, kernel.supportRadius());
  if (editParticles) editParticles(particles);
  return buildRunParts(scene, std::move(particles));
}

RunParts buildRunParts(const Scene& scene, Particles particles) {
  RunParts parts;
  parts.model = makeInterfaceModel(scene);
  parts.model->selectParticles(scene, particles);
  parts.particles = std::move(particles);
  parts.solver = makePressureSolver(scene.solver);
  return parts;
}

}  // namespace fipsph
