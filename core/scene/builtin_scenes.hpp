// Scenes compiled into the executable (`fipsph run` and `fipsph ablate` without a scene file).
#pragma once

#include <string>

namespace fipsph {

// The default scene: single-phase dam break after Martin & Moyce (1952) in the Koshizuka &
// Oka (1996) geometry (docs/cases.md 3.5), as scene-file text; parse it with
// loadSceneFromText(builtinDefaultSceneText(), "<built-in>", overrides).
std::string builtinDefaultSceneText();

// The default scene of `fipsph ablate`: the oscillating drop, a 1000 kg/m^3 core in a 1 kg/m^3
// annulus at d = 0.04 m for one period, against its exact semi-axes (reference drop_ellipse):
// experiments/oscillating_drop/scene.yaml, compiled in.
std::string builtinAblationSceneText();

}  // namespace fipsph
