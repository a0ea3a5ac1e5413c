// Test helpers: two-fluid scenes built in code.
#pragma once

#include "tests/support/scenes.hpp"

namespace fipsph::testing {

// Heavy fluid (rho 1000) below y = h/2, light (rhoLight) above, up to h, in an open tank.
inline Scene twoPhaseColumn(double d, double w, double h, double rhoLight, const std::string& model) {
  Scene s = waterTank(d, w, h, 0.1);
  s.fluids[0].region.max = {w, 0.5 * h};
  FluidSpec light;
  light.name = "light";
  light.density = rhoLight;
  light.region.shape = Region::Shape::Rectangle;
  light.region.min = {0.0, 0.5 * h};
  light.region.max = {w, h};
  s.fluids.push_back(light);
  s.interface.model = model;
  return s;
}

// A one-entry option list, e.g. params("row", "flux_continuity") for interface.options.
inline ParamList params(const std::string& key, const std::string& value) {
  ParamList p;
  p.set(key, ParamValue{value});
  return p;
}

}  // namespace fipsph::testing
