// CISPH gradient correction (Khayyer, Gotoh & Shao 2008; docs/method.md section 5):
//   L_i = [ sum_j V_j grad_i W_ij (x) (x_j - x_i) ]^-1
// so that sum_j V_j (phi_j - phi_i) L_i grad_i W_ij is exact for any linear phi on any particle
// set. Where the moment matrix is nearly singular (det below `minDet`, e.g. an isolated
// particle), L falls back to the identity: an uncorrected gradient is better than an
// amplified one.
//
// Which neighbours build L is the caller's choice (a pair filter): single phase uses all of
// them, FIP may use only the particle's own phase (docs/method.md section 11).
#pragma once

#include <span>
#include <vector>

#include "core/particles.hpp"
#include "core/support_list.hpp"

namespace fipsph {

// The form of the pressure gradient the corrector uses (scheme.gradient; docs/method.md section 5).
enum class GradientType {
  CorrectedDifference,     // sum V_j (p_j - p_i) L_i grad W: exact for linear p
  CorrectedAntisymmetric,  // sum V_j (p_j - p_i) (L_i + L_j)/2 grad W: docs/method.md section 5 literally
  CorrectedSymmetric,      // sum V_j (p_j + p_i) (L_i + L_j)/2 grad W: conserves momentum
};

struct CorrectionMatrices {
  std::vector<double> xx, xy, yy;  // symmetric 2x2 per particle [-]
  std::int64_t fallbacks = 0;      // particles that got the identity this step

  void resize(Index n) {
    xx.resize(n);
    xy.resize(n);
    yy.resize(n);
  }

  // `include(i, k)` says whether pair k of particle i enters L_i. Fallbacks are counted over
  // the first `counted` particles (a rank's own, not its halo copies; -1: all).
  template <class PairFilter>
  void compute(const Particles& P, const SupportList& pairs, double minDet, PairFilter include, Index counted = -1) {
    if (counted < 0) counted = P.size();
    resize(P.size());
    fallbacks = 0;
    for (Index i = 0; i < P.size(); ++i) {
      if (P.kind[i] == Kind::Dummy) {
        setIdentity(i);
        continue;
      }
      // M = -sum V f dx (x) dx with dx = x_i - x_j and f = W'/r <= 0: positive semi-definite.
      double mxx = 0.0, mxy = 0.0, myy = 0.0;
      for (std::int64_t k = pairs.begin(i); k < pairs.end(i); ++k) {
        if (!include(i, k)) continue;
        const double c = -P.V[pairs.j[k]] * pairs.f[k];
        mxx += c * pairs.dx[k] * pairs.dx[k];
        mxy += c * pairs.dx[k] * pairs.dy[k];
        myy += c * pairs.dy[k] * pairs.dy[k];
      }
      const double det = mxx * myy - mxy * mxy;
      if (!(det > minDet)) {
        setIdentity(i);
        fallbacks += i < counted;
        continue;
      }
      const double inv = 1.0 / det;
      xx[i] = myy * inv;
      xy[i] = -mxy * inv;
      yy[i] = mxx * inv;
    }
  }

 private:
  void setIdentity(Index i) {
    xx[i] = 1.0;
    xy[i] = 0.0;
    yy[i] = 1.0;
  }
};

}  // namespace fipsph
