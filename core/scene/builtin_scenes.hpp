// Scenes compiled into the executable (`fipsph run` without a scene file).
#pragma once

#include <string>

namespace fipsph {

// The default scene: single-phase dam break after Martin & Moyce (1952) in the Koshizuka &
// Oka (1996) geometry (docs/cases.md 3.5), as scene-file text; parse it with
// loadSceneFromText(builtinDefaultSceneText(), "<built-in>", overrides).
std::string builtinDefaultSceneText();

}  // namespace fipsph
