// Pluggable SPH Laplacian, written as a radial pair weight K(r) >= 0 (for Morris):
//
//   <lap phi>_i = c_K * sum_j V_j K(r_ij) (phi_j - phi_i)
//
// c_K is calibrated once on the initial lattice so that lap(x^2) = 2 there (docs/method.md section 7).
// Only K changes between variants, so a researcher who wants to try another Laplacian adds one
// case here and one name in the scene parser.
#pragma once

#include <cmath>
#include <string_view>

#include "core/kernel.hpp"

namespace fipsph {

// How the PPE Laplacian is made consistent where the kernel support is not symmetric
// (docs/method.md, "the PPE Laplacian").
enum class LaplacianCorrection {
  None,             // the calibrated Laplacian as it is: symmetric matrix
  SurfaceDiagonal,  // free-surface rows get the missing flux |m_i|/delta_i on the diagonal: symmetric
  Consistent,       // every row exact for linear pressure: a_ij - V_j m_i . L_i grad W_ij; not symmetric
};
enum class LaplacianType {
  // Morris (1997) / Shao & Lo (2003): K = -2 W'(r) r / (r^2 + eta^2), eta = 0.01 h (only guards r -> 0).
  // Positive for every pair, so the PPE matrix is an M-matrix.
  Morris,
  // Higher-order Laplacian (Khayyer & Gotoh) in the SPH reading "W'' + W'/r" (docs/method.md
  // section 7: the 2D Laplacian of the kernel). Negative for q < 0.8 with Wendland C2.
  HigherOrder,
};

std::string_view laplacianName(LaplacianType t);

// K(r) [1/m^4] from the squared distance r2 [m^2] and f = W'(r)/r [1/m^4] of the pair.
inline double laplacianWeight(LaplacianType type, const Kernel& kernel, double r2, double f) {
  if (type == LaplacianType::Morris) {
    const double eta2 = 1e-4 * kernel.h() * kernel.h();
    return -2.0 * f * r2 / (r2 + eta2);
  }
  return kernel.d2wdr2(std::sqrt(r2)) + f;
}

}  // namespace fipsph
