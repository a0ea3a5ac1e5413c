// The interface treatment: the one place where single phase, plain multiphase and FIP differ.
//
// The shared ISPH loop (core/isph_stepper) calls these once per step, never per pair, in this
// order: prepare -> assemblePressureSystem -> (solve) -> pressureGradient. A treatment answers:
//   - which scenes it can run (phases, densities);
//   - how neighbours of other phases enter the operators (seed eqs. 3-7);
//   - the PPE rows, including extra unknowns it adds (FIP pressures);
//   - the pressure gradient from the solved pressures;
//   - the smoothed density <rho_i> (seed eq. 3 / 5) for the diagnostics;
//   - whether viscosity couples phases directly.
// It lives in core/ next to its one consumer; the implementations are in strategies/, and
// nothing but their registry (strategies/registry.hpp, used by app/) knows which one runs.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/step_context.hpp"
#include "solvers/pressure_system.hpp"

namespace fipsph {

struct ModelReport {
  std::int64_t extraUnknowns = 0;       // e.g. FIP pressures in the last PPE
  std::int64_t interfaceParticles = 0;  // particles with other-phase neighbours
  std::int64_t correctionFallbacks = 0; // particles whose correction matrix fell back to I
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

  // Per-step data the treatment needs before assembly (correction matrices, FIP links).
  virtual void prepare(const StepContext& ctx) = 0;

  // Rows for every particle row (ctx.row) followed by the treatment's extra unknowns; the
  // right-hand side, an initial guess and the row coordinates.
  virtual void assemblePressureSystem(const StepContext& ctx, PressureSystem& system) = 0;

  // Pressure gradient (grad p)_i [Pa/m] for every fluid particle from the solved system.
  virtual void pressureGradient(const StepContext& ctx, std::span<const double> solution,
                                std::span<double> gradX, std::span<double> gradY) = 0;

  // Smoothed density <rho_i> = sum_j rho_j V_j W_ij as the treatment sees it [kg/m^3].
  virtual void smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const = 0;

  // Did the last assemblePressureSystem number its extra unknowns differently from the one
  // before (so that a kept preconditioner no longer fits)?
  [[nodiscard]] virtual bool renumberedExtraUnknowns() const { return false; }

  // May the viscosity effect sum over neighbours of another phase?
  [[nodiscard]] virtual bool viscousCouplingAcrossPhases() const { return true; }

  [[nodiscard]] virtual ModelReport report() const = 0;
};

}  // namespace fipsph
