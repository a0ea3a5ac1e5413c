#include "core/effects/effect_registry.hpp"

#include "core/effects/central_force.hpp"
#include "core/effects/gravity.hpp"
#include "core/effects/surface_tension.hpp"
#include "core/effects/viscosity.hpp"
#include "core/lattice_calibration.hpp"
#include "core/scene/scene_checks.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fipsph {

namespace {
// the builders of the registered effects, by key (their declarations: scene_detail::effectDeclarations)
std::vector<std::pair<std::string, effect_detail::AnyEffectBuilder>>& builders() {
  static std::vector<std::pair<std::string, effect_detail::AnyEffectBuilder>> b;
  return b;
}
}  // namespace

namespace effect_detail {
void addEffect(scene_detail::EffectDeclaration declaration, AnyEffectBuilder build) {
  std::string key = declaration.key;
  scene_detail::declareEffect(std::move(declaration));  // refuses a key that is taken
  builders().emplace_back(std::move(key), std::move(build));
}
}  // namespace effect_detail

std::vector<std::unique_ptr<Effect>> buildEffects(const Scene& scene, const Kernel& kernel,
                                                  double fluidRadius) {
  std::vector<std::unique_ptr<Effect>> effects;
  const EffectsSpec& e = scene.effects;
  if (e.gravity) effects.push_back(std::make_unique<Gravity>(e.gravity->g.x, e.gravity->g.y));
  if (e.centralForce)
    effects.push_back(std::make_unique<CentralForce>(
        e.centralForce->omega, e.centralForce->center.x, e.centralForce->center.y, fluidRadius));
  if (e.viscosity) {
    std::vector<double> mu, rho;
    for (const FluidSpec& f : scene.fluids) {
      mu.push_back(f.viscosity);
      rho.push_back(f.density);
    }
    const double cK = calibrateOnLattice(kernel, LaplacianType::Morris, scene.d).cK;
    // auto is the treatment's to resolve (withTreatmentDefaults, strategies/registry.hpp)
    if (e.viscosity->phases == ViscositySpec::Phases::Auto && scene.fluids.size() > 1)
      throw std::logic_error(
          "effects.viscosity.phases = auto reached the run unresolved: pass the scene through "
          "withTreatmentDefaults (strategies/registry.hpp) first");
    const bool acrossPhases = e.viscosity->phases != ViscositySpec::Phases::Within;
    std::vector<SlipWall> slip;
    for (const WallSpec& w : scene.walls)
      if (w.anySlip())
        slip.push_back({w.min, w.max, scene_detail::resolvedWallLayers(w, kernel.h() / scene.d) * scene.d,
                        w.slipLeft, w.slipRight, w.slipBottom, w.slipTop});
    effects.push_back(std::make_unique<Viscosity>(std::move(mu), std::move(rho), cK, acrossPhases, std::move(slip)));
  }
  if (e.surfaceTension) {
    // the scene parser refuses it with another number of fluids
    if (scene.fluids.size() != 2)
      throw std::logic_error("effects.surface_tension reached the run with a scene that does not have two fluids");
    const auto form = e.surfaceTension->form == SurfaceTensionSpec::Form::Jump ? SurfaceTension::Form::Jump
                                                                               : SurfaceTension::Form::Force;
    effects.push_back(std::make_unique<SurfaceTension>(e.surfaceTension->sigma, scene.fluids[0].density,
                                                       scene.fluids[1].density, kernel.h(), form,
                                                       e.surfaceTension->curvaturePasses));
  }
  const EffectBuildContext context{scene, kernel, fluidRadius};
  for (const EffectsSpec::Registered& r : e.registered) {
    const auto b = std::find_if(builders().begin(), builders().end(), [&r](const auto& k) { return k.first == r.key; });
    if (b == builders().end()) throw std::logic_error("effects." + r.key + " reached the run but is not a registered effect");
    std::unique_ptr<Effect> made = b->second(r.spec, context);
    if (!made) throw std::logic_error("the builder of effects." + r.key + " made no effect");
    effects.push_back(std::move(made));
  }
  return effects;
}

BodyForce bodyForceOf(const std::vector<std::unique_ptr<Effect>>& effects) {
  BodyForce f;
  for (const auto& e : effects) e->addConservativeForce(f);
  return f;
}

}  // namespace fipsph
