#include "app/references/drop_ellipse_reference.hpp"

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/diagnostics.hpp"
#include "app/references/series_extremum.hpp"
#include "core/particle_generation.hpp"

namespace fipsph {

namespace {

namespace odeint = boost::numeric::odeint;
using OdeState = std::array<double, 3>;  // A [1/s], a [m], b [m]

// Error control of the exact solution: |error| <= kAbsTol + kRelTol |x| per step (Dormand-
// Prince 5(4)); the characteristic times are refined to kTimeTol by bisection on the
// stepper's dense output.
constexpr double kAbsTol = 1e-13;  // [1/s], [m]
constexpr double kRelTol = 1e-12;  // [-]
constexpr double kTimeTol = 1e-12;  // [s]
constexpr double kFirstStep = 1e-3;  // [s], adapted by the controller

auto makeStepper() {
  return odeint::make_dense_output(kAbsTol, kRelTol, odeint::runge_kutta_dopri5<OdeState>());
}

}  // namespace

struct DropEllipseSolution::Integrator {
  decltype(makeStepper()) stepper = makeStepper();
};

DropEllipseSolution::DropEllipseSolution(double A0, double omega, double R)
    : omega2_(omega * omega), R_(R), s0_{A0, R, R} {}

DropEllipseSolution::~DropEllipseSolution() = default;
DropEllipseSolution::DropEllipseSolution(DropEllipseSolution&&) noexcept = default;
DropEllipseSolution& DropEllipseSolution::operator=(DropEllipseSolution&&) noexcept = default;

void DropEllipseSolution::restart() {
  if (!integrator_) integrator_ = std::make_unique<Integrator>();
  integrator_->stepper.initialize(OdeState{s0_.A, s0_.a, s0_.b}, 0.0, kFirstStep);
}

void DropEllipseSolution::rhs(const std::array<double, 3>& q, std::array<double, 3>& dqdt) const {
  const double A = q[0], a2 = q[1] * q[1], b2 = q[2] * q[2];
  dqdt = {(A * A + omega2_) * (b2 - a2) / (a2 + b2), A * q[1], -A * q[2]};
}

DropEllipseState DropEllipseSolution::at(double t) {
  // queries normally come in increasing time; an earlier one restarts from t = 0
  if (!integrator_ || t < integrator_->stepper.previous_time()) restart();
  auto& st = integrator_->stepper;
  const auto f = [this](const OdeState& q, OdeState& dq, double) { rhs(q, dq); };
  while (st.current_time() < t) st.do_step(f);
  OdeState q;
  st.calc_state(t, q);
  return {q[0], q[1], q[2]};
}

void DropEllipseSolution::characteristics(double& period, double& aMax, double& tMax) {
  // First maximum of a (A changes sign from + to -), then the period as the first return of
  // a to R from below after its minimum (A from - to +); each crossing located by bisection
  // on the dense output.
  restart();
  auto& st = integrator_->stepper;
  const auto f = [this](const OdeState& q, OdeState& dq, double) { rhs(q, dq); };
  const auto stateAt = [&](double t) {
    OdeState q;
    st.calc_state(t, q);
    return q;
  };
  // the time in [lo, hi] where g(state) changes sign (g(lo) and g(hi) of opposite signs)
  const auto crossing = [&](double lo, double hi, auto g) {
    const bool lowSign = g(stateAt(lo)) < 0.0;
    while (hi - lo > kTimeTol) {
      const double mid = 0.5 * (lo + hi);
      ((g(stateAt(mid)) < 0.0) == lowSign ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  period = std::numeric_limits<double>::quiet_NaN();
  aMax = s0_.a;
  tMax = 0.0;
  bool pastMax = false, pastMin = false;
  for (int n = 0; n < 10'000'000; ++n) {
    st.do_step(f);
    const double t0 = st.previous_time(), t1 = st.current_time();
    const OdeState q0 = st.previous_state(), q1 = st.current_state();
    if (!pastMax && q0[0] > 0.0 && q1[0] <= 0.0) {  // da/dt = A a: the maximum of a at A = 0
      tMax = crossing(t0, t1, [](const OdeState& q) { return q[0]; });
      aMax = stateAt(tMax)[1];
      pastMax = true;
    }
    if (pastMax && q0[0] < 0.0 && q1[0] >= 0.0) pastMin = true;  // minimum of a
    if (pastMin && q0[1] < R_ && q1[1] >= R_) {
      period = crossing(t0, t1, [this](const OdeState& q) { return q[1] - R_; });
      return;
    }
  }
}

DropEllipseReference::DropEllipseReference(const Scene& scene, const StateView& state)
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
  e0_ = Diagnostics(state).initialEnergy();
  (void)state;
}

std::vector<std::string> DropEllipseReference::columns() const {
  return {"drop_a", "drop_a_exact", "drop_heavy_outside", "drop_energy_drift"};
}

void DropEllipseReference::sample(const StateView& state, std::vector<double>& values) {
  const Particles& P = state.particles;
  const DropEllipseState ex = exact_.at(state.time);
  const double ain = ex.a * r_ / R_ + 2.0 * d_, bin = ex.b * r_ / R_ + 2.0 * d_;
  const BodyForce& f = state.bodyForce;
  double sx2 = 0.0, sV = 0.0, energy = 0.0;
  std::int64_t outside = 0;
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    const double rx = P.x[i] - f.cx, ry = P.y[i] - f.cy;
    energy += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.v[i] * P.v[i] + f.omega2 * (rx * rx + ry * ry));
    if (P.phase[i] != heavy_) continue;
    sx2 += P.V[i] * rx * rx;
    sV += P.V[i];
    if ((rx / ain) * (rx / ain) + (ry / bin) * (ry / bin) > 1.0) ++outside;
  }
  if (state.distributed()) {
    std::array<double, 4> sums{sx2, sV, energy, static_cast<double>(outside)};
    state.sum(sums);
    sx2 = sums[0];
    sV = sums[1];
    energy = sums[2];
    outside = static_cast<std::int64_t>(sums[3]);
  }
  const double a = (R_ / r_) * 2.0 * std::sqrt(sx2 / sV);
  t_.push_back(state.time);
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

void DropEllipseReference::saveState(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "t", std::span<const double>(t_));
  archive.put(prefix + "a", std::span<const double>(a_));
  archive.put(prefix + "max_outside", maxOutside_);
  archive.put(prefix + "last_drift", lastDrift_);
  archive.put(prefix + "max_abs_drift", maxAbsDrift_);
}

void DropEllipseReference::restoreState(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "t", t_);
  archive.get(prefix + "a", a_);
  maxOutside_ = archive.integer(prefix + "max_outside");
  lastDrift_ = archive.real(prefix + "last_drift");
  maxAbsDrift_ = archive.real(prefix + "max_abs_drift");
  if (t_.size() != a_.size()) throw StateError(prefix + "t, a: series of different lengths");
}

}  // namespace fipsph
