#include "app/references/martin_moyce_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/references/liquid_front.hpp"

namespace fipsph {

const std::vector<std::pair<double, double>>& MartinMoyceReference::data() {
  static const std::vector<std::pair<double, double>> d{
      {0.410, 1.109}, {0.855, 1.222}, {1.189, 1.438}, {1.424, 1.670}, {1.633, 1.894},
      {1.827, 2.110}, {1.980, 2.334}, {2.194, 2.569}, {2.310, 2.777}, {2.499, 3.002},
      {2.631, 3.229}, {2.825, 3.442}, {2.961, 3.679}, {3.093, 3.893}};
  return d;
}

MartinMoyceReference::MartinMoyceReference(const Scene& scene, const StateView& state) {
  if (!(scene.reference.columnWidth > 0.0))
    throw std::invalid_argument(
        "reference.column_width: is missing (required for reference.type martin_moyce: the initial "
        "column width a > 0 [m])");
  if (!scene.effects.gravity)
    throw std::invalid_argument("reference.type = martin_moyce: needs effects.gravity");
  a_ = scene.reference.columnWidth;
  g_ = std::hypot(scene.effects.gravity->g.x, scene.effects.gravity->g.y);
  d_ = scene.d;
  const Particles& P = state.particles;
  phase_ = densestPhase(state);
  xWall_ = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid && P.phase[i] == phase_) xWall_ = std::min(xWall_, P.x[i]);
  xWall_ = state.min(xWall_) - 0.5 * d_;
}

void MartinMoyceReference::sample(const StateView& state, std::vector<double>& values) {
  const double front = liquidFront(state, phase_);
  const double Z = (front + 0.5 * d_ - xWall_) / a_;
  const double T = state.time * std::sqrt(2.0 * g_ / a_);
  T_.push_back(T);
  Z_.push_back(Z);
  values.push_back(T);
  values.push_back(Z);
}

std::vector<std::pair<std::string, double>> MartinMoyceReference::errors() const {
  double maxErr = 0.0, sumErr = 0.0;
  int count = 0;
  for (const auto& [Td, Zd] : data()) {
    if (Td > 2.5 || T_.empty() || Td > T_.back()) continue;
    const auto it = std::lower_bound(T_.begin(), T_.end(), Td);
    const std::size_t k = static_cast<std::size_t>(it - T_.begin());
    double Z = Z_[k];
    if (k > 0 && T_[k] > T_[k - 1]) {
      const double t = (Td - T_[k - 1]) / (T_[k] - T_[k - 1]);
      Z = (1.0 - t) * Z_[k - 1] + t * Z_[k];
    }
    const double e = std::abs(Z - Zd);
    maxErr = std::max(maxErr, e);
    sumErr += e;
    ++count;
  }
  // no data point reached yet: no error to report (NaN, not a misleading 0)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{"front_error_max", count > 0 ? maxErr : nan},
          {"front_error_mean", count > 0 ? sumErr / count : nan},
          {"front_points_compared", static_cast<double>(count)}};
}

void MartinMoyceReference::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "T", std::span<const double>(T_));
  archive.put(prefix + "Z", std::span<const double>(Z_));
}

void MartinMoyceReference::restoreState(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "T", T_);
  archive.get(prefix + "Z", Z_);
  if (T_.size() != Z_.size()) throw StateError(prefix + "T, Z: series of different lengths");
}

}  // namespace fipsph
