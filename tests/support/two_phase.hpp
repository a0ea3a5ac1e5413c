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

// Heavy fluid (rho 1000) in the square [0, 0.6]^2 with a free surface all round, around a circle
// of radius 0.15 of another fluid of density rhoIn; d = 0.05 m, the direct solver, no DS (the
// projection tests' particle set, disordered by the tests themselves).
inline Scene blobInSquare(double rhoIn, const std::string& model) {
  Scene s;
  s.name = "blob";
  s.sourceFile = "<test>";
  s.d = 0.05;
  Region circle;
  circle.shape = Region::Shape::Circle;
  circle.center = {0.3, 0.3};
  circle.radius = 0.15;
  FluidSpec heavy;
  heavy.name = "heavy";
  heavy.density = 1000.0;
  heavy.region.shape = Region::Shape::Difference;
  heavy.region.parts = {rectangle({0.0, 0.0}, {0.6, 0.6}), circle};
  FluidSpec inner;
  inner.name = "inner";
  inner.density = rhoIn;
  inner.region = circle;
  s.fluids = {heavy, inner};
  s.latticeOrigin = {0.025, 0.025};
  s.domainMin = {-1.0, -1.0};
  s.domainMax = {2.0, 2.0};
  s.solver.method = "direct";
  s.scheme.stabilisation = StabilisationType::None;
  s.interface.model = model;
  return s;
}

// A one-entry option list, e.g. params("row", "flux_continuity") for interface.options.
inline ParamList params(const std::string& key, const std::string& value) {
  ParamList p;
  p.set(key, ParamValue{value});
  return p;
}

// A treatment, one of its options (key=value, or nullptr) and the gradient form: the variants
// the operator tests run through.
struct TreatmentVariant {
  const char* model;
  const char* option;
  GradientType gradient;
};

inline Scene withVariant(Scene s, const TreatmentVariant& v) {
  s.interface.model = v.model;
  s.scheme.gradient = v.gradient;
  if (v.option) {
    const std::string kv = v.option;
    s.interface.options = params(kv.substr(0, kv.find('=')), kv.substr(kv.find('=') + 1));
  }
  return s;
}

}  // namespace fipsph::testing
