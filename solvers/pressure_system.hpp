// The PPE as a solver-neutral linear system A p = b in CSR form.
//
// An InterfaceModel fills it every step (rows for real particles, then rows for any extra
// unknowns such as FIP pressures); a PressureSolver solves it. No Trilinos type appears here,
// so strategies/ and core/ never include Trilinos headers.
//
// Row r of the system belongs to `rowParticle[r]` (a particle index) or, for an extra unknown,
// to -1 - k (extra unknown k). Dirichlet rows (free surface, inactive walls) are kept as
// scaled identity rows so that the row map does not change with the free surface; this is what
// lets a preconditioner be reused across steps.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace fipsph {

struct PressureSystem {
  std::int32_t numRows = 0;
  std::int32_t numExtraRows = 0;       // rows appended after the particle rows (FIP unknowns)
  std::vector<std::int64_t> rowPtr;    // size numRows + 1
  std::vector<std::int32_t> col;       // column indices, sorted within each row
  std::vector<double> val;
  std::vector<double> rhs;             // b
  // The continuity source in each row's right-hand side times the volume of the row's unknown,
  // V_r s_r [m^2/s^2]: b less the wall terms. Not read by the solvers; the energy ledger weighs
  // the pressure's work with it (core/energy_ledger.hpp).
  std::vector<double> source;
  std::vector<double> guess;           // initial guess for iterative solvers (warm start)
  std::vector<double> coordX, coordY;  // position of each row's unknown [m] (MueLu uses them)
  bool symmetric = true;               // the assembler's claim; tests check it numerically
  // Some row couples to an unknown whose row does not couple back (FIP flux-balance rows reach
  // the real pressures of the other phase): a structurally non-symmetric matrix, on which
  // MueLu's smoothed prolongator fails (docs/solvers.md); the solver then uses unsmoothed
  // aggregation.
  bool oneSidedCouplings = false;
  // Which unknown each row stands for. Whoever owns the system changes it when that mapping
  // changes (particles reordered, extra unknowns rebuilt); a solver may reuse a preconditioner
  // only for a system with the same layout as the one it was built from. Not reset by clear().
  std::uint64_t layout = 0;
  // Distributed systems (MPI, one part per rank): the rank holds its owned rows only. Empty
  // rowGlobal: one rank, row r is unknown r. Otherwise rowGlobal[r] is the global id of owned
  // row r, and a column index c >= numRows names the unknown haloGlobal[c - numRows], owned by
  // another rank (Tpetra's column map: the owned unknowns, then the halo). rhs, guess,
  // coordinates and the solution hold the owned rows only.
  std::vector<std::int64_t> rowGlobal, haloGlobal;

  [[nodiscard]] bool distributed() const { return !rowGlobal.empty() || !haloGlobal.empty(); }
  [[nodiscard]] std::int32_t numColumns() const {
    return numRows + static_cast<std::int32_t>(haloGlobal.size());
  }

  void clear() {
    numRows = 0;
    numExtraRows = 0;
    rowPtr.assign(1, 0);
    col.clear();
    val.clear();
    rhs.clear();
    source.clear();
    guess.clear();
    coordX.clear();
    coordY.clear();
    symmetric = true;
    oneSidedCouplings = false;
    rowGlobal.clear();
    haloGlobal.clear();
  }
  [[nodiscard]] std::int64_t nonZeros() const { return rowPtr.empty() ? 0 : rowPtr.back(); }
};

// Helpers shared by assemblers and tests.
// max_ij |A_ij - A_ji| / max |A_ij|, computed on the CSR pattern (0 for a symmetric matrix).
double asymmetry(const PressureSystem& system);
// ||b - A x||_2 / ||b||_2 (for b = 0: ||A x||_2, so that the exact answer x = 0 gives 0).
// Throws std::invalid_argument if the CSR arrays, rhs or x do not match numRows.
double relativeResidual(const PressureSystem& system, const std::vector<double>& x);
double relativeResidual(const PressureSystem& system, std::span<const double> x);

}  // namespace fipsph
