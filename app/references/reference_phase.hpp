// The fluid a reference measures: the drop (drop_ellipse), the liquid (liquid_front,
// martin_moyce). A scene names it with `reference.phase`; without it, the densest fluid, which
// is the liquid of a dam break and the core of the Monaghan & Rafiee drop, but not the drop of
// a light core inside a heavy annulus: such a scene names its drop.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/scene/scene.hpp"
#include "core/state_view.hpp"

namespace fipsph {

// The phase of the densest fluid among the particles (of every rank).
std::uint8_t densestPhase(const StateView& state);

// The phase id of scene.reference.phase (a fluid's name; phase ids are the fluids' order), or
// densestPhase() when the scene names none. Throws std::invalid_argument naming the field, the
// value and the scene's fluids when no fluid has that name; `reference` (the reference's type)
// goes into the message.
std::uint8_t referencePhase(const Scene& scene, const StateView& state, std::string_view reference);

}  // namespace fipsph
