// Effects by name: the scene's `effects` block lists the ones a run has. Only those are built.
#pragma once

#include <memory>
#include <vector>

#include "core/body_force.hpp"
#include "core/effects/effect.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// The effects the scene names, in a fixed order (body forces, then viscosity).
// fluidRadius: the largest distance of fluid from the central-force centre [m].
std::vector<std::unique_ptr<Effect>> buildEffects(const Scene& scene, const Kernel& kernel,
                                                  double fluidRadius);

// The conservative body force f(x) of a list of effects (zero if none is a body force).
BodyForce bodyForceOf(const std::vector<std::unique_ptr<Effect>>& effects);

}  // namespace fipsph
