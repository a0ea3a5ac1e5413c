// The FIP rows that keep the FIP pressures p_iF as extra PPE unknowns, solved with the real
// pressures in one system (interface.options.row: flux_balance, flux_continuity,
// split_source, stiff_interface; docs/method.md section 11; the aggregates A_i, g_i, V_iF w_iF
// are those of fip_model.hpp):
//   real row  sum_L a_il (p_i - p_l) + A_i (p_i - p_iF) = b_i
//   FIP row   A_i (p_iF - p_i) + sum_K B_ik (p_iF - p_kF) = b_iF,  B_ik = 2 c_K V_k K_ik / (rho_i + rho_k)
// The rows differ in what i_F holds and in a few terms of these equations (FipUnknownRow
// names each term and the rows that set it):
//   flux_balance  (derived in docs/method.md section 11) i_F holds the interface
//        pressure between i and K_i. The pair (i, k) is cut at the interface, theta_ik = phi_i / (phi_i + phi_k)
//        on i's side (clamped to [theta_min, 1 - theta_min], theta_min = (d/4) / r_s), so
//        its two half-links are c_i = k_ik / (theta rho_i) and c_k = k_ik / ((1 - theta) rho_k):
//          real row  sum_L a~_il (p_i - p_l) + A~_i (p_i - p_iF) = b_i,
//                    A~_i = sum_K c_i - (1/rho_i) (L_i m_i) . g_i  (kept within [A'/2, 2 A'])
//        (a~ and the last term: the consistent Laplacian correction, m_i = sum_j k_ij (x_j - x_i)
//        over the whole support, applied to both parts of the gradient, fipMomentCorrection;
//        left out where the other phase holds more than half of i's kernel sum)
//          FIP row   sum_K [c_i (p_iF - p_i) + c_k (p_kF - p_k)] + sum_K s_ik (p_iF - p_kF) = 0,
//                    s_ik = k_ik / min(rho_i, rho_k)
//        The first sum says what leaves i through the interface arrives at k (the flux balance
//        of the pair, summed over K_i); the second ties the FIPs of one interface together.
//        A hydrostatic field solves every row exactly, at any density ratio. Not symmetric.
//   flux_continuity  the literal chain of the FIP paper: b_i from Dn_i/Dt over all
//        neighbours, b_iF = 0;
//   split_source  the FIP carries the cross-phase volume error: b_i from the
//        same-phase part of Dn_i/Dt, b_iF from the cross-phase part;
//   stiff_interface  i_F holds the interface pressure through stiff FIP-FIP links
//        only: A_i and g_i weight each pair by 1/theta_ik, B_ik = stiffness k_ik /
//        min(rho_i, rho_k), b_iF = 0; exact at rest as the stiffness grows, unstable in time.
// flux_continuity, split_source: B_ik uses the harmonic mean of 1/rho, or with
// interface_coefficient: interface_aware the series mean at the estimated interface position
// (pair_coefficients.hpp); the i <-> i_F link has the same coefficient in both rows and
// B_ik = B_ki for equal volumes, so the FIP block is symmetric. Momentum (eq. 6):
//   grad p_i = L_i [ sum_L V_l (p_l - p_i) grad W_il + (p_iF - p_i) g_i ]
// with g_i weighted by 1/theta for flux_balance and stiff_interface; the symmetric gradient
// meets the other phase pair by pair through the FIPs (pressureGradient). `source: adjoint`
// weights cross-phase pairs of the PPE source by rho_j beta_ij (cross_phase_source.hpp). FIP
// unknowns keep stable slots across steps (assignSlots), so warm starts and kept
// preconditioners stay valid.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/gradient_correction.hpp"
#include "core/interface_model.hpp"
#include "strategies/fip_shared.hpp"
#include "strategies/pressure_system_assembly.hpp"

namespace fipsph {

// The terms in which the four rows differ, set once from interface.options.row (FipUnknownRow::of,
// the one place that names the rows) and read in the loops as plain values.
struct FipUnknownRow {
  // stiff_interface, flux_balance: i_F holds the interface pressure between i and K_i, which
  // lies the fraction theta of the way to k, so each pair's link and gradient weight in A_i
  // and g_i are 1/theta times the full-pair ones; a wall wetted by the other phase carries
  // that phase's pressure, so its link and gradient weight are the series mean across the
  // interface, and the adjoint source's beta is the series mean at theta
  bool interfaceNode = false;
  // flux_balance: the FIP row is the pair flux balance (writeFluxBalanceRow), not symmetric;
  // the other three write the aggregate-link row (writeAggregateRow)
  bool fluxBalance = false;
  // flux_balance with moment_term: the real row's FIP link carries the FIP term of the
  // consistent Laplacian correction (fipMomentCorrection)
  bool momentTerm = false;
  // stiff_interface: B_ik = stiffness k_ik / min(rho_i, rho_k) (else the mean 1/rho)
  bool stiffLinks = false;
  // split_source: b_i from the same-phase part of Dn_i/Dt, b_iF from the cross-phase part
  bool splitSource = false;

  [[nodiscard]] static FipUnknownRow of(const FipOptions& options);
};

class FipInterfaceUnknowns {
 public:
  FipInterfaceUnknowns(const FipOptions& options, FipOptions::Correction correction)
      : options_(options), correction_(correction), row_(FipUnknownRow::of(options)) {}

  void prepare(const StepContext& ctx);
  void assemblePressureSystem(const StepContext& ctx, PressureSystem& system);
  void pressureGradient(const StepContext& ctx, std::span<const double> solution, std::span<double> gradX,
                        std::span<double> gradY);
  void smoothedDensity(const StepContext& ctx, std::span<double> rhoAvg) const;
  // FIP row of particle i in the last system (-1: no FIP)
  [[nodiscard]] const std::vector<std::int32_t>& fipRows() const { return fipRow_; }
  [[nodiscard]] ModelReport report() const;
  void saveState(StateArchive& archive, const std::string& prefix) const;
  void restoreState(const StateArchive& archive, const std::string& prefix);

 private:
  // option interface_coefficient: the series mean at the estimated interface
  [[nodiscard]] bool interfaceAware() const {
    return options_.interfaceCoefficient == InterfaceCoefficient::InterfaceAware;
  }
  // the slot machinery, shared by the four rows
  void assignSlots(const StepContext& ctx);
  [[nodiscard]] double fipGuess(const StepContext& ctx, Index i) const;
  void writeFipRows(const StepContext& ctx, PressureRowWriter& w) const;
  // the FIP row of flux_balance
  void writeFluxBalanceRow(const StepContext& ctx, Index i, PressureRowWriter& w) const;
  // the FIP row of flux_continuity, split_source and stiff_interface
  void writeAggregateRow(const StepContext& ctx, Index i, PressureRowWriter& w) const;
  // (m_i: the row's moment, from pressureRowCoefficients)
  [[nodiscard]] double fipMomentCorrection(const StepContext& ctx, Index i, double mx, double my) const;
  // A' - correction, kept within [A'/2, 2 A'] (fip_interface_unknowns.cpp says why)
  [[nodiscard]] static double boundedMomentTerm(double aggregate, double correction);
  // w_ij of `source: adjoint` (cross_phase_source.hpp)
  [[nodiscard]] double adjointWeight(const StepContext& ctx, Index i, Index j) const;

  FipOptions options_;
  FipOptions::Correction correction_;
  FipUnknownRow row_;
  CorrectionMatrices L_;
  PressureSystemAssembler assembler_;
  // per particle, rebuilt every step
  std::vector<std::int32_t> fipRow_;        // -1 where i has no FIP
  std::vector<double> aggLap_;              // A_i [1/(m^2) / (kg/m^3)]
  std::vector<double> aggGx_, aggGy_;       // g_i [1/m]
  std::vector<double> aggW_;                // V_iF w_iF [-]
  // stable FIP rows (assignSlots): slot of each particle id, the particle in each slot
  std::vector<std::uint8_t> active_;        // i has a FIP this step
  std::vector<std::int32_t> slotOfGid_;     // -1: no slot
  std::vector<Index> slotParticle_;         // -1: the slot's particle is gone
  std::vector<double> slotGuess_;           // last FIP pressure of each slot (NaN: none)
  std::vector<std::uint8_t> slotActive_;    // the slot had a FIP row in the last system
  std::vector<double> realDiagonal_;        // diagonal of each real row (scale of identity rows)
  std::int32_t slots_ = 0, lastParticleRows_ = -1;
  bool renumbered_ = false;
  std::int64_t fips_ = 0;
};

}  // namespace fipsph
