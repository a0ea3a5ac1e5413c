// The one way to put a run together: kernel -> particles -> interface model -> the model's
// particle selection -> pressure solver. `fipsph run`, `growth`, the benchmark and the tests
// all build their stepper from these parts, so that what they measure is the same set-up:
//
//   IsphStepper stepper(scene, buildRunParts(scene));
#pragma once

#include <functional>
#include <memory>

#include "core/isph_stepper.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// The scene's particles (edited by `editParticles` before the model sees them, e.g. a jitter
// or an initial stream in a test), its interface treatment and its pressure solver.
RunParts buildRunParts(const Scene& scene, const std::function<void(Particles&)>& editParticles = {});

// The same from given particles (a perturbed state of an earlier run); the treatment's
// particle selection still applies (it is idempotent).
RunParts buildRunParts(const Scene& scene, Particles particles);

}  // namespace fipsph
