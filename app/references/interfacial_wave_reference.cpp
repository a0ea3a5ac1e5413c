#include "app/references/interfacial_wave_reference.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "app/references/reference_phase.hpp"
#include "app/references/series_extremum.hpp"
#include "core/particle_generation.hpp"

namespace fipsph {

double interfacialWaveOmega(double g, double k, double rho1, double h1, double rho2, double h2) {
  const double lower = rho1 / std::tanh(k * h1);
  const double upper = rho2 > 0.0 ? rho2 / std::tanh(k * h2) : 0.0;
  return std::sqrt(g * k * (rho1 - rho2) / (lower + upper));
}

InterfacialWaveReference::InterfacialWaveReference(const Scene& scene, const StateView& state) {
  const auto refuse = [](const std::string& why) {
    throw std::invalid_argument("reference.type = interfacial_wave: " + why);
  };
  if (!scene.effects.gravity) refuse("needs effects.gravity, pointing down (-y)");
  const Point g = scene.effects.gravity->g;
  if (!(g.y < 0.0) || g.x != 0.0)
    refuse(fmt::format("needs gravity along -y; effects.gravity.g = [{}, {}]", g.x, g.y));
  if (scene.fluids.empty() || scene.fluids.size() > 2)
    refuse(fmt::format("needs one fluid (a free surface) or two (an interface); the scene has {}",
                       scene.fluids.size()));
  Point lo, hi;
  fluidBounds(scene, lo, hi);
  x0_ = lo.x;
  L_ = hi.x - lo.x;
  k_ = std::numbers::pi / L_;
  lower_ = referencePhase(scene, state, "interfacial_wave");

  // densities and mean depths of the layers (their area over the box's width)
  const Particles& P = state.particles;
  double area[2] = {0.0, 0.0}, rho[2] = {0.0, 0.0};
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const int layer = P.phase[i] == lower_ ? 0 : 1;
    area[layer] += P.m[i] / P.rho[i];
    rho[layer] = P.rho[i];
  }
  area[0] = state.sum(area[0]);
  area[1] = state.sum(area[1]);
  rho[0] = state.max(rho[0]);
  rho[1] = state.max(rho[1]);
  if (!(area[0] > 0.0)) refuse("the lower fluid has no particles");
  if (rho[1] >= rho[0])
    refuse(fmt::format("the lower fluid (rho = {} kg/m^3) must be the denser; the upper has {} kg/m^3",
                       rho[0], rho[1]));
  const double h1 = area[0] / L_, h2 = area[1] / L_;
  omega_ = interfacialWaveOmega(-g.y, k_, rho[0], h1, rho[1], h2);
  a0_ = amplitude(state);
  // a flat layer's a0 is round-off; below a thousandth of a spacing the wave is lost in the
  // particles' own noise
  if (!(std::abs(a0_) > 1e-3 * scene.d))
    refuse(fmt::format("the interface is not displaced along cos(pi (x - x0) / L): its amplitude is {:.3g} m, "
                       "it must exceed d / 1000 = {:.3g} m",
                       a0_, 1e-3 * scene.d));
}

double InterfacialWaveReference::amplitude(const StateView& state) const {
  const Particles& P = state.particles;
  double s = 0.0;
  for (Index i = 0; i < state.owned; ++i)
    if (P.kind[i] == Kind::Fluid && P.phase[i] == lower_)
      s += P.m[i] / P.rho[i] * std::cos(k_ * (P.x[i] - x0_));
  return 2.0 / L_ * state.sum(s);
}

std::vector<std::string> InterfacialWaveReference::columns() const {
  return {"wave_amplitude", "wave_amplitude_exact"};
}

void InterfacialWaveReference::sample(const StateView& state, std::vector<double>& values) {
  const double a = amplitude(state);
  t_.push_back(state.time);
  a_.push_back(a);
  values.push_back(a);
  values.push_back(a0_ * std::cos(omega_ * state.time));
}

std::vector<std::pair<std::string, double>> InterfacialWaveReference::errors() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double exactPeriod = 2.0 * std::numbers::pi / omega_;
  // zero crossings of a(t), linearly interpolated
  std::vector<double> crossings;
  for (std::size_t k = 1; k < a_.size(); ++k)
    if ((a_[k - 1] > 0.0) != (a_[k] > 0.0))
      crossings.push_back(t_[k - 1] + (t_[k] - t_[k - 1]) * a_[k - 1] / (a_[k - 1] - a_[k]));
  const std::size_t n = crossings.size();
  const double period = n >= 2 ? 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(n - 1) : nan;
  // the amplitude at the first return (the extremum near t = T; a least-squares parabola over
  // +-T/10, series_extremum.hpp), over a0: 1 for the inviscid exact wave
  double returned = nan;
  if (!t_.empty() && t_.back() >= 1.1 * exactPeriod)
    if (const auto e = fitExtremum(t_, a_, exactPeriod, 0.1 * exactPeriod)) returned = e->y / a0_;
  return {{"wave_period", period},
          {"wave_period_exact", exactPeriod},
          {"wave_period_error", n >= 2 ? std::abs(period - exactPeriod) / exactPeriod : nan},
          {"wave_crossings", static_cast<double>(n)},
          {"wave_amplitude_initial", a0_},
          {"wave_return_ratio", returned}};
}

void InterfacialWaveReference::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "t", std::span<const double>(t_));
  archive.put(prefix + "a", std::span<const double>(a_));
}

void InterfacialWaveReference::restoreState(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "t", t_);
  archive.get(prefix + "a", a_);
  if (t_.size() != a_.size()) throw StateError(prefix + "t, a: series of different lengths");
}

}  // namespace fipsph
