#include "app/references/drop_ellipse_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/diagnostics.hpp"
#include "app/references/series_extremum.hpp"
#include "core/particle_generation.hpp"

namespace fipsph {

namespace {
constexpr double kStep = 1e-4;  // RK4 step of the exact solution [s]
}

DropEllipseSolution::DropEllipseSolution(double A0, double omega, double R)
    : omega2_(omega * omega), R_(R), s0_{A0, R, R}, s_{A0, R, R} {}

void DropEllipseSolution::rk4(DropEllipseState& s, double h) const {
  const auto rhs = [this](const DropEllipseState& q) {
    const double a2 = q.a * q.a, b2 = q.b * q.b;
    return DropEllipseState{(q.A * q.A + omega2_) * (b2 - a2) / (a2 + b2), q.A * q.a, -q.A * q.b};
  };
  const auto add = [](const DropEllipseState& q, const DropEllipseState& k, double c) {
    return DropEllipseState{q.A + c * k.A, q.a + c * k.a, q.b + c * k.b};
  };
  const DropEllipseState k1 = rhs(s), k2 = rhs(add(s, k1, 0.5 * h)), k3 = rhs(add(s, k2, 0.5 * h)),
                         k4 = rhs(add(s, k3, h));
  s.A += h / 6.0 * (k1.A + 2 * k2.A + 2 * k3.A + k4.A);
  s.a += h / 6.0 * (k1.a + 2 * k2.a + 2 * k3.a + k4.a);
  s.b += h / 6.0 * (k1.b + 2 * k2.b + 2 * k3.b + k4.b);
}

DropEllipseState DropEllipseSolution::at(double t) {
  if (t < t_) {  // restart: queries normally come in increasing time
    s_ = s0_;
    t_ = 0.0;
  }
  while (t_ + kStep <= t) {
    rk4(s_, kStep);
    t_ += kStep;
  }
  DropEllipseState s = s_;
  if (t > t_) rk4(s, t - t_);
  return s;
}

void DropEllipseSolution::characteristics(double& period, double& aMax, double& tMax) {
  // First maximum of a (A changes sign from + to -), then the period as the first return
  // of a to R from below, refined linearly between steps.
  DropEllipseState s = s0_;
  double t = 0.0;
  aMax = s.a;
  tMax = 0.0;
  bool pastMin = false;
  period = std::numeric_limits<double>::quiet_NaN();
  for (int n = 0; n < 10'000'000; ++n) {
    const DropEllipseState prev = s;
    rk4(s, kStep);
    t += kStep;
    if (s.a > aMax && !pastMin) {
      aMax = s.a;
      tMax = t;
    }
    if (prev.A < 0.0 && s.A >= 0.0) pastMin = true;  // minimum of a
    if (pastMin && prev.a < R_ && s.a >= R_) {
      period = t - kStep + kStep * (R_ - prev.a) / (s.a - prev.a);
      return;
    }
  }
}

DropEllipseReference::DropEllipseReference(const Scene& scene, const IsphStepper& stepper)
    : exact_(scene.initialVelocity.rate,
             scene.effects.centralForce ? scene.effects.centralForce->omega : 0.0, 1.0) {
  if (!scene.effects.centralForce)
    throw std::invalid_argument("reference.type = drop_ellipse: needs effects.central_force");
  if (scene.initialVelocity.type != InitialVelocitySpec::Type::Strain)
    throw std::invalid_argument("reference.type = drop_ellipse: needs initial_velocity.type = strain");
  if (scene.fluids.size() < 1)
    throw std::invalid_argument("reference.type = drop_ellipse: needs a fluid");
  d_ = scene.d;
  // R from the extent of all fluids, r from the densest one (both circles about the centre)
  Point lo, hi;
  fluidBounds(scene, lo, hi);
  R_ = 0.5 * (hi.x - lo.x);
  for (std::size_t f = 1; f < scene.fluids.size(); ++f)
    if (scene.fluids[f].density > scene.fluids[heavy_].density) heavy_ = static_cast<std::uint8_t>(f);
  Point a, b;
  scene.fluids[heavy_].region.bounds(a, b);
  r_ = scene.fluids.size() > 1 ? 0.5 * (b.x - a.x) : R_;
  exact_ = DropEllipseSolution(scene.initialVelocity.rate, scene.effects.centralForce->omega, R_);
  exact_.characteristics(exactPeriod_, exactAMax_, exactTMax_);
  e0_ = Diagnostics(stepper).initialEnergy();
  (void)stepper;
}

std::vector<std::string> DropEllipseReference::columns() const {
  return {"drop_a", "drop_a_exact", "drop_heavy_outside", "drop_energy_drift"};
}

void DropEllipseReference::sample(const IsphStepper& stepper, std::vector<double>& values) {
  const Particles& P = stepper.particles();
  const DropEllipseState ex = exact_.at(stepper.time());
  const double ain = ex.a * r_ / R_ + 2.0 * d_, bin = ex.b * r_ / R_ + 2.0 * d_;
  const BodyForce& f = stepper.bodyForce();
  double sx2 = 0.0, sV = 0.0, energy = 0.0;
  std::int64_t outside = 0;
  for (Index i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double rx = P.x[i] - f.cx, ry = P.y[i] - f.cy;
    energy += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.v[i] * P.v[i] + f.omega2 * (rx * rx + ry * ry));
    if (P.phase[i] != heavy_) continue;
    sx2 += P.V[i] * rx * rx;
    sV += P.V[i];
    if ((rx / ain) * (rx / ain) + (ry / bin) * (ry / bin) > 1.0) ++outside;
  }
  const double a = (R_ / r_) * 2.0 * std::sqrt(sx2 / sV);
  t_.push_back(stepper.time());
  a_.push_back(a);
  maxOutside_ = std::max(maxOutside_, outside);
  lastDrift_ = (energy - e0_) / std::abs(e0_);
  maxAbsDrift_ = std::max(maxAbsDrift_, std::abs(lastDrift_));
  values.push_back(a);
  values.push_back(ex.a);
  values.push_back(static_cast<double>(outside));
  values.push_back(lastDrift_);
}

std::vector<std::pair<std::string, double>> DropEllipseReference::errors() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // first maximum of a_sim, then the first minimum after it (parabolic refinement)
  const auto refine = [&](std::size_t k, double& tk, double& vk) {
    tk = t_[k];
    vk = a_[k];
    if (k == 0 || k + 1 >= a_.size()) return;
    const double t0 = t_[k - 1], t1 = t_[k], t2 = t_[k + 1];
    const double y0 = a_[k - 1], y1 = a_[k], y2 = a_[k + 1];
    const double d1 = (y1 - y0) / (t1 - t0), d2 = (y2 - y1) / (t2 - t1);
    const double c = (d2 - d1) / (t2 - t0);  // second divided difference
    if (c == 0.0) return;
    const double tm = 0.5 * (t0 + t1) - d1 / (2.0 * c);
    if (tm < t0 || tm > t2) return;
    tk = tm;
    vk = y1 + d1 * (tm - t1) + c * (tm - t0) * (tm - t1);
  };
  std::size_t kMax = 0, kMin = 0;
  bool haveMax = false, haveMin = false;
  for (std::size_t k = 1; k + 1 < a_.size(); ++k) {
    if (!haveMax && a_[k] >= a_[k - 1] && a_[k] > a_[k + 1] && a_[k] > R_) {
      kMax = k;
      haveMax = true;
    } else if (haveMax && !haveMin && a_[k] <= a_[k - 1] && a_[k] < a_[k + 1] && a_[k] < R_) {
      kMin = k;
      haveMin = true;
    }
  }
  double tMax = nan, aMax = nan, tMin = nan, aMin = nan;
  if (haveMax) refine(kMax, tMax, aMax);
  if (haveMin) refine(kMin, tMin, aMin);
  // the times from a least-squares parabola over a tenth of the period on either side
  // (series_extremum.hpp); the three-point vertex is the fallback of a short series
  const double halfWidth = 0.1 * exactPeriod_;
  if (haveMax)
    if (const auto e = fitExtremum(t_, a_, tMax, halfWidth)) tMax = e->t;
  if (haveMin)
    if (const auto e = fitExtremum(t_, a_, tMin, halfWidth)) tMin = e->t;
  const double period = haveMin ? 2.0 * (tMin - tMax) : nan;
  return {{"period", period},
          {"period_exact", exactPeriod_},
          {"period_error", haveMin ? std::abs(period - exactPeriod_) / exactPeriod_ : nan},
          {"a_max", aMax},
          {"a_max_exact", exactAMax_},
          {"a_max_error", haveMax ? std::abs(aMax - exactAMax_) / exactAMax_ : nan},
          {"energy_drift_final", lastDrift_},
          {"energy_drift_max_abs", maxAbsDrift_},
          {"heavy_outside_inner_ellipse_max", static_cast<double>(maxOutside_)}};
}

}  // namespace fipsph
