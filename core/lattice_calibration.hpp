// Constants measured on a perfect square lattice of spacing d, never typed in by hand
// (docs/method.md section 1): the reference number density n0, and the factors that make the HS source
// and the Laplacian exact for linear and quadratic fields on that lattice.
#pragma once

#include "core/kernel.hpp"
#include "core/laplacian.hpp"

namespace fipsph {

struct LatticeConstants {
  double d = 0.0;        // particle spacing [m]
  double n0 = 0.0;       // sum_j V_j W_ij with the self term, V = d^2 [-]
  double rawGradient = 0.0;  // d(x)/dx from the uncorrected kernel gradient [-] (0.9638 for Wendland h = 1.2 d)
  double cS = 0.0;       // HS source factor: cS * Dn/Dt = -n0 div u on the lattice [-]
  double cK = 0.0;       // Laplacian factor: cK * <lap x^2> = 2 on the lattice [-]
  double fullDetM = 0.0; // det of the (uncorrected) gradient moment matrix at an interior particle [-]
};

LatticeConstants calibrateOnLattice(const Kernel& kernel, LaplacianType laplacian, double d);

}  // namespace fipsph
