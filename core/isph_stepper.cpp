#include "core/isph_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/effects/effect_registry.hpp"
#include "core/free_surface.hpp"
#include "core/hs_source.hpp"
#include "core/number_density.hpp"
#include "core/particle_generation.hpp"

namespace fipsph {

IsphStepper::IsphStepper(const Scene& scene, Particles particles,
                         std::unique_ptr<InterfaceModel> model,
                         std::unique_ptr<PressureSolver> solver)
    : scene_(scene),
      kernel_(scene.scheme.kernel, scene.scheme.hOverD * scene.d),
      lattice_(calibrateOnLattice(kernel_, scene.scheme.laplacian, scene.d)),
      force_(bodyForceOf(scene)),
      P_(std::move(particles)),
      model_(std::move(model)),
      solver_(std::move(solver)),
      // list radius r_s (1 + 2 alpha_dt): valid for a whole step (numerics.md 1, step 1)
      search_(kernel_.supportRadius(), kernel_.supportRadius() * (1.0 + 2.0 * scene.time.courant)) {
  double radius = 0.0;
  if (scene.effects.centralForce)
    radius = maxFluidDistance(P_, scene.effects.centralForce->center.x,
                              scene.effects.centralForce->center.y);
  effects_ = buildEffects(scene, kernel_, radius);
  for (const auto& e : effects_) effectsNeedPairs_ = effectsNeedPairs_ || e->needsPairs();

  dtCap_ = scene.time.dtMax;
  for (const auto& e : effects_)
    dtCap_ = std::min(dtCap_, e->timeStepLimit(scene.d, scene.time.courant));

  const Index n = P_.size();
  for (auto* a : {&n_, &ax_, &ay_, &us_, &vs_, &xs_, &ys_, &gradX_, &gradY_, &wallShiftX_, &wallShiftY_})
    a->assign(n, 0.0);
  surface_.assign(n, 0);
  role_.assign(n, PpeRole::Unknown);
  row_.assign(n, -1);
  if (scene.scheme.ecs) {
    nStart_.assign(n, 0.0);
    dndtStart_.assign(n, 0.0);
  }
  if (scene.fluids.size() > 1) distance_ = std::make_unique<InterfaceDistance>(kernel_, scene.d);
  search_.rebuild(P_);
  chooseNextDt();
}

StepContext IsphStepper::context() const {
  StepContext ctx{P_,  pairs_, kernel_, lattice_, scene_.scheme, force_, dt_, n_, role_, row_,
                  particleRows_, phi_, {}, {}};
  if (scene_.scheme.ecs) {
    ctx.nStart = nStart_;
    ctx.dndtStart = dndtStart_;
  }
  return ctx;
}

void IsphStepper::refreshGeometry() {
  search_.update(P_);
  updateGeometry();
}

void IsphStepper::chooseNextDt() {
  double umax2 = 0.0;
  for (Index i = 0; i < P_.size(); ++i)
    if (P_.kind[i] == Kind::Fluid) umax2 = std::max(umax2, P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i]);
  const double umax = std::sqrt(umax2);
  double dt = dtCap_;
  if (umax > 0.0) dt = std::min(dt, scene_.time.courant * scene_.d / umax);
  if (!std::isfinite(dt)) dt = scene_.time.courant * scene_.d;  // nothing moves, nothing pushes
  // land exactly on the end time without a sliver of a last step
  const double remaining = scene_.time.end - time_;
  if (remaining > 0.0 && dt >= remaining) dt = remaining;
  else if (remaining > 0.0 && dt > 0.5 * remaining) dt = 0.5 * remaining;
  dt_ = dt;
}

void IsphStepper::reorderParticles() {
  const auto order = search_.cellOrder();
  order_.assign(order.begin(), order.end());
  P_.permute(order_, scratch_, scratchBytes_, scratchIds_);
  search_.rebuild(P_);
}

void IsphStepper::updateGeometry() {
  const Index n = P_.size();
  pairs_.build(P_, search_, kernel_);
  fipsph::numberDensity(P_, pairs_, kernel_, n_);
  FreeSurfaceParams fs{lattice_.n0, scene_.d, scene_.scheme.freeSurfaceBeta,
                       scene_.scheme.freeSurfaceOffset, scene_.scheme.freeSurfaceBetaLow,
                       scene_.scheme.freeSurfaceLambda, lattice_.rawGradient};
  detectFreeSurface(P_, pairs_, n_, fs, surface_);
  assignWetting();
  if (distance_) {
    distance_->compute(P_, pairs_, n_, phi_);
    // walls take the interface distance of the fluid that wets them, dummies their wall's
    for (Index i = 0; i < n; ++i)
      if (P_.kind[i] == Kind::Wall && wetting_[i] >= 0) phi_[i] = phi_[wetting_[i]];
    for (Index i = 0; i < n; ++i)
      if (P_.kind[i] == Kind::Dummy && wetting_[i] >= 0) phi_[i] = phi_[wetting_[i]];
  }
  // Roles and rows. Every fluid and wall particle keeps a row (so the row map only changes
  // when particles are reordered); dummies have none.
  const bool halfSpacing = scene_.scheme.freeSurfaceZeroLevel == SchemeSpec::ZeroLevel::HalfSpacing;
  std::int32_t r = 0;
  for (Index i = 0; i < n; ++i) {
    switch (P_.kind[i]) {
      case Kind::Fluid:
        role_[i] = !surface_[i] ? PpeRole::Unknown : halfSpacing ? PpeRole::Surface : PpeRole::Dirichlet;
        row_[i] = r++;
        break;
      case Kind::Wall:
        // A wall particle is a PPE unknown when it is submerged: the fluid that wets it (its
        // nearest fluid neighbour) is an interior, not a free-surface, particle. Walls that
        // are dry, or level with or above the free surface, act like dummies (Neumann): a
        // fluid particle then sees them with its own hydrostatic continuation, which keeps the
        // corner where the free surface meets a wall exact for a fluid at rest.
        role_[i] = wetting_[i] >= 0 && !surface_[wetting_[i]] ? PpeRole::Unknown : PpeRole::Neumann;
        row_[i] = r++;
        break;
      case Kind::Dummy:
        role_[i] = PpeRole::Neumann;
        row_[i] = -1;
        break;
    }
  }
  particleRows_ = r;
}

void IsphStepper::assignWetting() {
  // A wall particle belongs to the phase of its nearest fluid neighbour (the phase that wets
  // it now) and takes its density; a dummy takes its nearest wall particle's. The wall is no
  // phase of its own: every fluid sees it as a wall of the fluid next to it.
  const Index n = P_.size();
  wetting_.assign(n, -1);
  nearest2_.assign(n, std::numeric_limits<double>::infinity());
  for (Index i = 0; i < n; ++i) {
    if (P_.kind[i] != Kind::Wall) continue;
    for (std::int64_t k = pairs_.begin(i); k < pairs_.end(i); ++k) {
      const Index j = pairs_.j[k];
      if (P_.kind[j] != Kind::Fluid) continue;
      const double r2 = pairs_.dx[k] * pairs_.dx[k] + pairs_.dy[k] * pairs_.dy[k];
      if (r2 < nearest2_[i]) {
        nearest2_[i] = r2;
        wetting_[i] = j;
      }
    }
    if (wetting_[i] >= 0) {
      P_.rho[i] = P_.rho[wetting_[i]];
      P_.phase[i] = P_.phase[wetting_[i]];
    }
  }
  if (scene_.fluids.size() < 2) return;  // one fluid: every wall and dummy already has it
  for (Index i = 0; i < n; ++i) {
    if (P_.kind[i] != Kind::Wall) continue;
    for (std::int64_t k = pairs_.begin(i); k < pairs_.end(i); ++k) {
      const Index j = pairs_.j[k];
      if (P_.kind[j] != Kind::Dummy) continue;
      const double r2 = pairs_.dx[k] * pairs_.dx[k] + pairs_.dy[k] * pairs_.dy[k];
      if (r2 >= nearest2_[j]) continue;
      nearest2_[j] = r2;
      wetting_[j] = i;
      P_.rho[j] = P_.rho[i];
      P_.phase[j] = P_.phase[i];
    }
  }
}

StepReport IsphStepper::step() {
  StepReport rep;
  const double dt = dt_;
  const Index n = P_.size();

  // 1. neighbours at x^n
  {
    auto t = timer_.scope(Stage::NeighbourSearch);
    rep.neighbourRebuild = search_.update(P_);
    if (rep.neighbourRebuild && scene_.scheme.reorderEvery > 0 &&
        ++rebuildsSinceReorder_ >= scene_.scheme.reorderEvery) {
      rebuildsSinceReorder_ = 0;
      reorderParticles();
      reordered_ = true;
    }
  }

  // 2. start-of-step pairs, only when someone reads them
  if (effectsNeedPairs_ || scene_.scheme.ecs) {
    auto t = timer_.scope(Stage::Geometry);
    pairsStart_.build(P_, search_, kernel_);
    if (scene_.scheme.ecs) {
      fipsph::numberDensity(P_, pairsStart_, kernel_, nStart_);
      const PairVelocity vel{P_, force_, 0.0};  // walls at rest at the start of the step
      constexpr auto all = [](Index, std::int64_t) { return true; };
      for (Index i = 0; i < n; ++i)
        dndtStart_[i] = P_.kind[i] == Kind::Dummy ? 0.0 : numberDensityRate(i, pairsStart_, P_, vel, all);
    }
  }

  // 3. predictor
  {
    auto t = timer_.scope(Stage::Effects);
    std::fill(ax_.begin(), ax_.end(), 0.0);
    std::fill(ay_.begin(), ay_.end(), 0.0);
    const EffectContext ectx{P_, effectsNeedPairs_ ? &pairsStart_ : nullptr, kernel_, lattice_,
                             model_->viscousCouplingAcrossPhases()};
    for (const auto& e : effects_) e->accumulate(ectx, ax_, ay_);
    for (Index i = 0; i < n; ++i) {
      if (P_.kind[i] != Kind::Fluid) {
        // Walls are seen by the PPE in the frame that falls with the body force: shifted by
        // the displacement dt^2 f that the predictor gives resting fluid. Together with the
        // wall velocity dt f in the source (core/hs_source.hpp) this keeps fluid at rest on a
        // wall an exact lattice at x*; the shift is undone after the corrector.
        wallShiftX_[i] = dt * dt * force_.fx(P_.x[i]);
        wallShiftY_[i] = dt * dt * force_.fy(P_.y[i]);
        P_.x[i] += wallShiftX_[i];
        P_.y[i] += wallShiftY_[i];
        continue;
      }
      P_.u[i] += dt * ax_[i];
      P_.v[i] += dt * ay_[i];
      us_[i] = P_.u[i];
      vs_[i] = P_.v[i];
      P_.x[i] += dt * P_.u[i];
      P_.y[i] += dt * P_.v[i];
    }
  }

  // 4. geometry at x*
  {
    auto t = timer_.scope(Stage::NeighbourSearch);
    if (search_.update(P_)) rep.neighbourRebuild = true;
  }
  {
    auto t = timer_.scope(Stage::Geometry);
    updateGeometry();
    rep.surfaceParticles = 0;
    for (Index i = 0; i < n; ++i) rep.surfaceParticles += surface_[i];
  }

  // 5. PPE
  const StepContext ctx = [&] {
    StepContext c = context();
    c.dt = dt;
    return c;
  }();
  {
    auto t = timer_.scope(Stage::ModelPrepare);
    model_->prepare(ctx);
  }
  {
    auto t = timer_.scope(Stage::Assembly);
    model_->assemblePressureSystem(ctx, system_);
  }
  solution_.resize(system_.numRows);
  if (scene_.solver.warmStart)
    std::copy(system_.guess.begin(), system_.guess.end(), solution_.begin());
  else
    std::fill(solution_.begin(), solution_.end(), 0.0);
  // Row r means the same unknown as last step unless the particles were reordered or the
  // model appended extra unknowns (FIPs are rebuilt every step): a reused preconditioner
  // is only valid while the layout stays the same.
  if (reordered_ || system_.numExtraRows > 0) ++system_.layout;
  reordered_ = false;
  rep.solve = solver_->solve(system_, solution_);
  timer_.add(Stage::SolverSetup, rep.solve.setupSeconds);
  timer_.add(Stage::Solve, rep.solve.solveSeconds);

  // 6. corrector
  {
    auto t = timer_.scope(Stage::Corrector);
    for (Index i = 0; i < n; ++i)
      P_.p[i] = row_[i] >= 0 ? solution_[row_[i]] : 0.0;
    model_->pressureGradient(ctx, solution_, gradX_, gradY_);
    for (Index i = 0; i < n; ++i) {
      xs_[i] = P_.x[i];
      ys_[i] = P_.y[i];
      if (P_.kind[i] != Kind::Fluid) {
        P_.x[i] -= wallShiftX_[i];  // walls back where they are
        P_.y[i] -= wallShiftY_[i];
        continue;
      }
      const double c = dt / P_.rho[i];
      P_.u[i] = us_[i] - c * gradX_[i];
      P_.v[i] = vs_[i] - c * gradY_[i];
      P_.x[i] += dt * (P_.u[i] - us_[i]);
      P_.y[i] += dt * (P_.v[i] - vs_[i]);
    }
  }

  // 7. stabilisation
  {
    auto t = timer_.scope(Stage::Stabilisation);
    rep.stabilisation = stabilisation_.apply(scene_.scheme.stabilisation,
                                             scene_.scheme.stabilisationDistance * scene_.d, dt,
                                             P_, pairs_, xs_, ys_, surface_);
    if (scene_.scheme.shifting) {
      const ShiftingParams sp{scene_.scheme.shiftingCoefficient, kernel_.h(), scene_.d,
                              scene_.scheme.shiftingMax};
      shifting_.apply(sp, dt, P_, pairs_, surface_);
    }
  }

  // 8. bookkeeping and the next dt
  time_ += dt;
  ++steps_;
  double umax2 = 0.0;
  bool finite = true;
  for (Index i = 0; i < n; ++i) {
    if (P_.kind[i] != Kind::Fluid) continue;
    const double s = P_.u[i] * P_.u[i] + P_.v[i] * P_.v[i];
    finite = finite && std::isfinite(s) && std::isfinite(P_.x[i]) && std::isfinite(P_.y[i]);
    umax2 = std::max(umax2, s);
  }
  rep.step = steps_;
  rep.time = time_;
  rep.dt = dt;
  rep.finite = finite;
  rep.maxSpeed = std::sqrt(umax2);
  if (finite) chooseNextDt();
  return rep;
}

}  // namespace fipsph
