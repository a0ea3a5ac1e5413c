// The growth factor of the step map at rest (docs/method.md section 15, "diagnostics that find a break").
//
// A scheme that holds a fluid at rest exactly may still be unstable there: one step maps a
// small perturbation of the rest state to a larger one. Power iteration finds the dominant
// mode: perturb the rest state by delta_k, take one step from it and one from the rest state
// itself, delta_{k+1} = step(rest + delta_k) - step(rest), rescale to the starting amplitude,
// repeat (|delta| is the perturbation's kinetic energy, sqrt(sum m |du|^2)). The ratio |delta_{k+1}| / |delta_k| converges to the largest |eigenvalue| of the
// linearised step map (> 1: the rest state is unstable), and delta_k to its mode. Each step
// starts from a fresh stepper, so the solver's warm start and kept preconditioners do not
// carry information between iterations.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace fipsph {

struct GrowthOptions {
  int iterations = 30;
  double amplitude = 1e-6;     // initial velocity perturbation / sqrt(|f| d) [-]
  std::string outDir;          // growth.csv, mode.vtu, growth.md
  // velocities only: every iteration starts from the rest positions, so the map leaves out
  // the geometric feedback (a displaced particle changing n, the interface distance, links)
  bool restPositions = false;
  unsigned seed = 12345;
};

struct GrowthResult {
  std::vector<double> factors;    // |delta_{k+1}| / |delta_k| per iteration
  double dt = 0.0;                // the step the map takes [s]
  double factor = 0.0;            // the estimate: geometric mean of the second half of factors
  double perSecond = 0.0;         // factor^(1/dt): growth per simulated second [1/s]
  // where the mode sits: its largest particle and the |delta|^2-weighted centroid
  double peakX = 0.0, peakY = 0.0, centroidX = 0.0, centroidY = 0.0;  // [m]
  int peakPhase = -1;
  int peakSamePhaseNeighbours = 0, peakOtherPhaseNeighbours = 0, peakWallNeighbours = 0;
  std::vector<double> phaseShare; // share of the mode's kinetic energy in each fluid [-]
  bool restPositions = false;     // measured with GrowthOptions::restPositions
};

// Throws std::invalid_argument for a scene without a body force (no rest state to perturb).
GrowthResult measureGrowth(const Scene& scene, const GrowthOptions& options);

std::string formatGrowth(const Scene& scene, const GrowthResult& r);

}  // namespace fipsph
