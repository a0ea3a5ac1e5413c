#include "app/references/liquid_front_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/references/floor_front.hpp"
#include "app/references/liquid_front.hpp"
#include "app/references/reference_phase.hpp"

namespace fipsph {

LiquidFrontReference::LiquidFrontReference(const Scene& scene, const StateView& state) {
  a_ = scene.reference.columnWidth;
  d_ = scene.d;
  const Particles& P = state.particles;
  phase_ = referencePhase(scene, state, "liquid_front");
  const PhaseBox box = phaseBox(state, phase_);
  xWall_ = box.xmin;
  xFar_ = -std::numeric_limits<double>::infinity();
  double xWallFar = -std::numeric_limits<double>::infinity();
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] == Kind::Fluid) xFar_ = std::max(xFar_, P.x[i]);
    if (P.kind[i] == Kind::Wall) xWallFar = std::max(xWallFar, P.x[i]);
  }
  xFar_ = state.max(xFar_);
  xWallFar = state.max(xWallFar);
  // the far wall's first layer sits d/2 beyond its face, the last fluid column d/2 before it
  if (std::isfinite(xWallFar)) xFar_ = xWallFar - d_;
  xWall_ -= 0.5 * d_;
  floor_ = std::make_unique<FloorFront>(xWall_, box.ymin - 0.5 * d_, scene.domainMax.x, d_, state.kernel, state.lattice.n0);
}

LiquidFrontReference::~LiquidFrontReference() = default;

void LiquidFrontReference::sample(const StateView& state, std::vector<double>& values) {
  const double front = liquidFront(state, phase_);
  frontFinal_ = front;
  // the front has reached the far wall when it is within a spacing of the last fluid column
  if (impactTime_ < 0.0 && front >= xFar_ - d_) impactTime_ = state.time;
  values.push_back(front);
  values.push_back(a_ > 0.0 ? (front + 0.5 * d_ - xWall_) / a_ : std::numeric_limits<double>::quiet_NaN());
  state.sum(floor_->kernelSums(state.particles, state.owned, phase_));
  values.push_back(floor_->front() - 0.5 * d_);
}

std::vector<std::pair<std::string, double>> LiquidFrontReference::errors() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{"front_x_final", frontFinal_}, {"far_wall_reached_at", impactTime_ >= 0.0 ? impactTime_ : nan}};
}

void LiquidFrontReference::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "front_final", frontFinal_);
  archive.put(prefix + "impact_time", impactTime_);
}

void LiquidFrontReference::restoreState(const StateArchive& archive, const std::string& prefix) {
  frontFinal_ = archive.real(prefix + "front_final");
  impactTime_ = archive.real(prefix + "impact_time");
}

}  // namespace fipsph
