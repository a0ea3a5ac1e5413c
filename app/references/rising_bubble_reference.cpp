#include "app/references/rising_bubble_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "app/references/reference_phase.hpp"
#include "app/references/series_extremum.hpp"

namespace fipsph {

namespace {

// Hysing et al. (2009), test case 1 (rho 1000 / 100, mu 10 / 1, g 0.98, sigma 24.5): the target
// reference values the three groups' finest results establish.
constexpr double kHysing1CircularityMin = 0.9013;  // [-], at t = 1.90 s
constexpr double kHysing1RiseVelocityMax = 0.2417;  // [m/s], at t = 0.921 s
constexpr double kHysing1CentroidFinal = 1.0813;   // y at t = 3 s [m]

// The extremum's window, +-0.25 s: test case 1's extrema are broad (the reference velocity stays
// within 1 % of its maximum for about 0.5 s, the circularity within 1 % of its minimum for
// about 1 s), and a particle run's series carries sample-to-sample noise of several percent
// that a narrower window follows
constexpr double kExtremumHalfWidth = 0.25;  // [s]
// the running mean that finds where to start the fit: +-0.05 s
constexpr double kRunningMeanHalfWidth = 0.05;  // [s]

// The extremum of a series: the least-squares parabola over +-kExtremumHalfWidth around the
// extremum of its running mean, or that running mean's extremum where the fit fails (too few
// samples, the extremum at an end of the run).
Extremum extremumOf(const std::vector<double>& t, const std::vector<double>& y, bool largest) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (t.empty()) return {nan, nan};
  Extremum best{nan, nan};
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    while (hi < t.size() && t[hi] <= t[k] + kRunningMeanHalfWidth) sum += y[hi++];
    while (t[lo] < t[k] - kRunningMeanHalfWidth) sum -= y[lo++];
    const double mean = sum / static_cast<double>(hi - lo);
    if (std::isnan(best.y) || (largest ? mean > best.y : mean < best.y)) best = {t[k], mean};
  }
  if (const auto fit = fitExtremum(t, y, best.t, kExtremumHalfWidth, largest ? 1 : -1)) return *fit;
  return best;
}

}  // namespace

RisingBubbleReference::RisingBubbleReference(const Scene& scene, const StateView& state)
    : d_(scene.d), benchmark_(scene.reference.benchmark), smoothing_(state.kernel.type(), 2.0 * state.kernel.h()) {
  const auto refuse = [](const std::string& why) { throw std::invalid_argument("reference.type = rising_bubble: " + why); };
  if (scene.fluids.size() < 2) refuse(fmt::format("needs two fluids; the scene has {}", scene.fluids.size()));
  if (state.distributed()) refuse("measures the bubble's contour on one rank; run it without mpirun");
  if (!scene.reference.phase.empty()) {
    bubble_ = referencePhase(scene, state, "rising_bubble");
  } else {
    for (std::size_t f = 1; f < scene.fluids.size(); ++f)
      if (scene.fluids[f].density < scene.fluids[bubble_].density) bubble_ = static_cast<std::uint8_t>(f);
  }
}

std::vector<std::string> RisingBubbleReference::columns() const {
  return {"bubble_centroid_y", "bubble_rise_velocity", "bubble_circularity", "bubble_area"};
}

void RisingBubbleReference::sample(const StateView& state, std::vector<double>& values) {
  const Particles& P = state.particles;
  double volume = 0.0, y = 0.0, v = 0.0;
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid || P.phase[i] != bubble_) continue;
    volume += P.V[i];
    y += P.V[i] * P.y[i];
    v += P.V[i] * P.v[i];
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double centroid = volume > 0.0 ? y / volume : nan, velocity = volume > 0.0 ? v / volume : nan;
  const ContourMeasure m = contour_.measure(P, state.owned, bubble_, smoothing_, d_);
  const double circularity = m.perimeter > 0.0 ? 2.0 * std::sqrt(std::numbers::pi * m.area) / m.perimeter : nan;
  if (t_.empty()) area0_ = m.area;
  if (area0_ > 0.0) maxAreaChange_ = std::max(maxAreaChange_, std::abs(m.area / area0_ - 1.0));
  lastY_ = centroid;
  if (std::isfinite(circularity) && std::isfinite(velocity)) {
    t_.push_back(state.time);
    circularity_.push_back(circularity);
    velocity_.push_back(velocity);
  }
  values.push_back(centroid);
  values.push_back(velocity);
  values.push_back(circularity);
  values.push_back(m.area);
}

std::vector<std::pair<std::string, double>> RisingBubbleReference::errors() const {
  const Extremum cMin = extremumOf(t_, circularity_, false);
  const Extremum vMax = extremumOf(t_, velocity_, true);
  std::vector<std::pair<std::string, double>> e = {
      {"circularity_min", cMin.y},       {"circularity_min_time", cMin.t},
      {"rise_velocity_max", vMax.y},     {"rise_velocity_max_time", vMax.t},
      {"centroid_y_final", lastY_},      {"bubble_area_change_max", maxAreaChange_},
  };
  if (benchmark_ == ReferenceSpec::Benchmark::Hysing1) {
    e.emplace_back("circularity_min_error", cMin.y / kHysing1CircularityMin - 1.0);
    e.emplace_back("rise_velocity_max_error", vMax.y / kHysing1RiseVelocityMax - 1.0);
    e.emplace_back("centroid_y_final_error", lastY_ / kHysing1CentroidFinal - 1.0);
  }
  return e;
}

void RisingBubbleReference::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "t", std::span<const double>(t_));
  archive.put(prefix + "circularity", std::span<const double>(circularity_));
  archive.put(prefix + "velocity", std::span<const double>(velocity_));
  const double scalars[3] = {area0_, maxAreaChange_, lastY_};
  archive.put(prefix + "scalars", std::span<const double>(scalars));
}

void RisingBubbleReference::restoreState(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "t", t_);
  archive.get(prefix + "circularity", circularity_);
  archive.get(prefix + "velocity", velocity_);
  if (t_.size() != circularity_.size() || t_.size() != velocity_.size())
    throw StateError(prefix + "t, circularity, velocity: series of different lengths");
  std::vector<double> s;
  archive.get(prefix + "scalars", s);
  if (s.size() != 3) throw StateError(prefix + "scalars: expected 3 values");
  area0_ = s[0];
  maxAreaChange_ = s[1];
  lastY_ = s[2];
}

}  // namespace fipsph
