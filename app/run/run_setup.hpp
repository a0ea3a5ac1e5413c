// Everything a run builds before its first step (checkSceneSetup builds the same and stops).
// Internal to app/run.
#pragma once

#include <memory>
#include <string>

#include "app/available_energy.hpp"
#include "core/isph_stepper.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

struct Setup {
  std::unique_ptr<IsphStepper> stepper;
  std::string description;
  AvailableEnergy energy;  // of the initial state, over the whole scene (app/available_energy.hpp)
};

// `distributed`: the step decomposed over the MPI ranks this process was started with
Setup buildSetup(const Scene& scene, bool distributed = false);

}  // namespace fipsph
