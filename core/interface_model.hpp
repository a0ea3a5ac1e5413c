// The interface treatment: the one place where single phase, plain multiphase and FIP differ.
//
// The shared ISPH loop (core/isph_stepper) calls these once per step, never per pair, in this
// order: prepare -> assemblePressureSystem -> (solve) -> pressureGradient. A treatment answers:
//   - which scenes it can run (phases, densities);
//   - how neighbours of other phases enter the operators (FIP eqs. 3-7);
//   - the PPE rows, including extra unknowns it adds (FIP pressures);
//   - the pressure gradient from the solved pressures;
//   - the smoothed density <rho_i> (FIP eq. 3 / 5) for the diagnostics.
// (Whether viscosity couples phases directly is the viscosity effect's option, phases.)
// It lives in core/ next to its one consumer; the implementations are in strategies/, and
// nothing but their registry (strategies/registry.hpp, used by app/) knows which one runs.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/pressure_gradient_terms.hpp"
#include "core/scene/scene.hpp"
#include "core/state_archive.hpp"
#include "core/step_context.hpp"
#include "solvers/pressure_system.hpp"

namespace fipsph {

struct ModelReport {
  std::int64_t extraUnknowns = 0;       // e.g. FIP pressures in the last PPE
  std::int64_t interfaceParticles = 0;  // particles with other-phase neighbours
  std::int64_t correctionFallbacks = 0; // particles whose correction matrix fell back to I
  // the last system numbered its extra unknowns differently from the one before (the model
  // then bumped PressureSystem::layout, so that a kept preconditioner is rebuilt)
  bool renumberedExtraUnknowns = false;
};

class InterfaceModel {
 public:
  virtual ~InterfaceModel() = default;

  [[nodiscard]] virtual std::string_view name() const = 0;

  // Throws std::invalid_argument naming the field when the scene does not suit the treatment
  // (e.g. a multiphase treatment on a one-phase scene).
  virtual void checkScene(const Scene& scene) const = 0;

  // Which of the generated particles the treatment simulates (single phase drops the gas).
  // Called once, before the first step.
  virtual void selectParticles(const Scene& scene, Particles& particles) const {
    (void)scene;
    (void)particles;
  }

  // The phase and density of the wall and dummy particles this step, from what wets them:
  // wetting[i] is a wall's nearest fluid neighbour, a dummy's nearest wall particle (-1:
  // none; dummies only in scenes with several fluids), walls first. The treatments here all
  // make a wall belong to the phase that wets it now (a wall is no phase of its own: every
  // fluid sees it as a wall of the fluid next to it) and a dummy to its wall's.
  virtual void wetWalls(std::span<const Index> wetting, Particles& particles) const {
    for (Index i = 0; i < particles.size(); ++i)
      if (particles.kind[i] == Kind::Wall && wetting[i] >= 0) {
        particles.rho[i] = particles.rho[wetting[i]];
        particles.phase[i] = particles.phase[wetting[i]];
      }
    for (Index i = 0; i < particles.size(); ++i)
      if (particles.kind[i] == Kind::Dummy && wetting[i] >= 0) {
        particles.rho[i] = particles.rho[wetting[i]];
        particles.phase[i] = particles.phase[wetting[i]];
      }
  }

  // Per-step data the treatment needs before assembly (correction matrices, FIP links).
  virtual void prepare(const StepContext& ctx) = 0;

  // Rows for every particle row (ctx.row) followed by the treatment's extra unknowns; the
  // right-hand side, an initial guess and the row coordinates. A treatment that renumbers its
  // extra unknowns bumps system.layout (a kept preconditioner no longer fits).
  virtual void assemblePressureSystem(const StepContext& ctx, PressureSystem& system) = 0;

  // Pressure gradient (grad p)_i [Pa/m] for every fluid particle from the solved system.
  virtual void pressureGradient(const StepContext& ctx, std::span<const double> solution,
                                std::span<double> gradX, std::span<double> gradY) = 0;

  // The same gradient as pressureGradient, written as terms (core/pressure_gradient_terms.hpp)
  // for the exact projection (scheme.ppe: exact). Called after assemblePressureSystem, whose
  // numbering the columns use. A treatment that writes them says so in
  // writesPressureGradientTerms (the stepper refuses scheme.ppe = exact otherwise, before the
  // first step); one that can for some options only refuses the others in checkScene.
  virtual bool pressureGradientTerms(const StepContext& ctx, PressureGradientTerms& terms) {
    (void)ctx;
    (void)terms;
    return false;
  }
  [[nodiscard]] virtual bool writesPressureGradientTerms() const { return false; }

  // Smoothed density <rho_i> = sum_j rho_j V_j W_ij as the treatment sees it [kg/m^3].
  virtual void smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const = 0;

  [[nodiscard]] virtual ModelReport report() const = 0;

  // On several MPI ranks a treatment gets particles [0, ctx.owned) of its own and halo copies
  // after them, writes rows for every particle with a row (the stepper keeps the owned ones)
  // and counts the owned ones only.
  // Extra unknowns that belong to particles (FIP: a particle's interface pressure), for the
  // stepper to number them across MPI ranks: the column of each particle's unknown in the
  // last assembled system (-1: none), or nullptr when the treatment adds none. On several
  // ranks the treatment writes rows for the unknowns of its owned particles only, as its extra
  // rows; an unknown of a halo copy gets a column after them (ctx.particleRows + extra rows,
  // +1, ... in particle order): the stepper asks its owner for its global number
  // (docs/parallel.md section 7).
  [[nodiscard]] virtual const std::vector<std::int32_t>* particleUnknowns() const { return nullptr; }

  // On several ranks: how many support radii beyond its owned particles a rank's halo must
  // hold complete (a row reads its neighbours' roles, the gradient their correction matrices:
  // two); a treatment that reads further asks for more.
  [[nodiscard]] virtual int haloSupports() const { return 2; }

  // Checkpoints: what the treatment carries from one step to the next (FIP: its stable
  // rows and their last pressures), under names beginning with `prefix`. A treatment that
  // rebuilds everything every step keeps nothing.
  virtual void saveState(StateArchive& archive, const std::string& prefix) const {
    (void)archive;
    (void)prefix;
  }
  virtual void restoreState(const StateArchive& archive, const std::string& prefix) {
    (void)archive;
    (void)prefix;
  }
};

}  // namespace fipsph
