// The Laplace jump of surface tension carried by the pressure system itself (the jump form of
// effects.surface_tension; docs/method.md section 18): a ghost-fluid treatment of
// [p] = p_first - p_second = sigma kappa in the form of a pairwise discretisation. Every link
// from an unknown r to an unknown c of the other phase reads p_c - J_rc where it read p_c,
//   J_rc = sigma kappa_rc (chi_c - chi_r),  chi = 1 in the first fluid, 0 in the second,
//   kappa_rc = (kappa_r + kappa_c) / 2,
// in the PPE and in the pressure gradient alike:
//   row r:      sum_c A_rc p_c = b_r + sum_{c != r} A_rc J_rc
//   gradient:   (grad p)_i - sum_c K_ic J_ic      (K: the treatment's gradient)
// With a uniform curvature and no other source, p = sigma kappa chi + const then solves every
// row that holds a constant and has no net gradient wherever the gradient holds a constant: a
// drop of uniform curvature stays exactly at rest for any such Laplacian and gradient (the
// balanced-force property, which a force in the momentum equation has only when the PPE's
// operator is the divergence of its gradient, scheme.ppe: exact; the jump form is refused there,
// since its rows would then have to carry G^T V a_jump instead). The
// gradient's K is the treatment's own, applied to fields (InterfaceModel::pressureGradient is
// linear in the solution up to a constant part): no treatment knows of the jump.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/effects/effect.hpp"
#include "core/interface_model.hpp"
#include "core/particles.hpp"
#include "solvers/pressure_system.hpp"

namespace fipsph {

class LaplaceJump {
 public:
  // The rows' right-hand sides b_r += sum_{c != r} A_rc J_rc. row: each particle's row;
  // extra: the column of each particle's extra unknown (a FIP pressure, on the particle's own
  // side of the interface), or nullptr. One rank (no halo columns; the stepper refuses surface
  // tension on several).
  void addToRows(const Particles& P, std::span<const std::int32_t> row, const std::vector<std::int32_t>* extra,
                 const PressureJump& jump, PressureSystem& system);

  // The jump's acceleration (1 / rho_i) sum_c K_ic J_ic [m/s^2] for every fluid particle,
  // from five gradients of the treatment: a treatment whose pressureGradient keeps state for
  // the next step must be called with the true solution after this.
  void acceleration(InterfaceModel& model, const StepContext& ctx, const PressureSystem& system,
                    const std::vector<std::int32_t>* extra, const PressureJump& jump, std::span<double> ax,
                    std::span<double> ay);

 private:
  // chi and kappa of every unknown, by the particle it belongs to
  void unknowns(const Particles& P, std::span<const std::int32_t> row, const std::vector<std::int32_t>* extra,
                std::int32_t numRows, const PressureJump& jump);
  std::vector<double> chi_, kappa_;                 // per unknown: colour [-], curvature [1/m]
  std::vector<double> field_;                       // a field the gradient is applied to
  std::vector<double> g0x_, g0y_, gx_, gy_;          // gradients of the zero field and of one field
};

}  // namespace fipsph
