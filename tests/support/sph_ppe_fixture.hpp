// Test matrices for the PPE solvers, built here so the solver tests do not depend on core/:
// an SPH pressure Poisson matrix on a jittered 2D lattice (Wendland C2, h = 1.2 d, Morris /
// Shao-Lo Laplacian weights 2 V |W'(r)| / r, ~21 nonzeros per row), with the top layer as
// Dirichlet (scaled identity) rows, and a non-symmetric variant.
#pragma once

#include <cstdint>
#include <vector>

#include "solvers/pressure_system.hpp"

namespace fipsph::test {

struct LatticePpe {
  int nx = 56;                 // particles per row; d = 1 m / nx
  int ny = 56;
  double jitter = 0.1;         // uniform position noise, +- jitter * d
  std::uint64_t seed = 1;
  double move = 0.0;           // extra displacement (+- move * d) on top: "the next step"
  std::uint64_t moveSeed = 2;
  int dirichletLayers = 1;     // top layers held at p = 0
  // Non-symmetric variant: rows scaled by 1/rho(y), rho from 1 to 3 bottom to top, plus a
  // first-order term c dp/dx with c d = 0.5 (an SPH gradient with uncorrected kernel).
  bool nonSymmetric = false;
};

PressureSystem makeSphPpe(const LatticePpe& options);

// A^T of a square CSR system (rhs and coordinates copied).
PressureSystem transposed(const PressureSystem& system);

// Estimate of sigma_min(A) (smallest singular value) by inverse iteration on A^T A with the
// "direct" solver (until the estimate settles to 1e-10, at most 40 steps); it converges
// from above.
double smallestSingularValue(const PressureSystem& system);

// A test system with its direct solution and sigma_min, built once per process.
struct Reference {
  PressureSystem system;
  std::vector<double> exact;  // direct (Eigen) solution
  double directResidual = 0;  // its ||b - A x|| / ||b||
  double sigmaMin = 0;
};
const Reference& symmetricReference();     // LatticePpe{} (56 x 56 = 3136 unknowns)
const Reference& nonSymmetricReference();  // the same lattice, nonSymmetric = true
Reference makeReference(const LatticePpe& options);

// Bound on ||x - x*|| / ||x*|| for an x whose relative residual is `residual`:
//   x - x* = A^-1 (b - A x)  =>  ||x - x*|| <= ||b - A x|| / sigma_min
//                                           = residual ||b|| / sigma_min,
// and the oracle x_d carries the same kind of error with its own residual, so
//   ||x - x_d|| / ||x_d|| <= (residual + directResidual) ||b|| / (sigma_min ||x_d||)
// (<= kappa (residual + directResidual) since ||b|| <= ||A|| ||x||). The factor 2 covers
// sigma_min being estimated from above.
double errorBound(const Reference& ref, double residual);

double norm2(const std::vector<double>& v);
double relativeDifference(const std::vector<double>& x, const std::vector<double>& reference);

}  // namespace fipsph::test
