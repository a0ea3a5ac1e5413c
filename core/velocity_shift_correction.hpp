// The velocity a particle should carry after it is moved by a shift s (DS/ADS and particle
// shifting): u(x + s) ~ u(x) + (grad u) s, with the corrected velocity gradient
// grad u = L sum_j V_j (u_j - u_i) grad W_ij, L the inverse of the moment matrix. Accumulated
// pair by pair inside the caller's neighbour loop so the loop is walked once.
#pragma once

namespace fipsph {

struct VelocityShiftCorrection {
  double mxx = 0, mxy = 0, myy = 0;  // moment matrix -sum_j V_j f_ij (dx dx^T)
  double gux = 0, guy = 0, gvx = 0, gvy = 0;

  // One fluid neighbour j: c = V_j f_ij (grad_i W = f (dx, dy)), (dx, dy) = x_i - x_j,
  // (du, dv) = u_j - u_i.
  void add(double c, double dx, double dy, double du, double dv) {
    mxx -= c * dx * dx;
    mxy -= c * dx * dy;
    myy -= c * dy * dy;
    gux += c * du * dx;
    guy += c * du * dy;
    gvx += c * dv * dx;
    gvy += c * dv * dy;
  }

  // (grad u) s and (grad v) s for the shift (sx, sy) [m/s]; zero in a degenerate support
  // (det <= minDet, the scene's scheme.correction_min_det, as for the gradient correction
  // matrix): no Taylor correction there.
  void forShift(double sx, double sy, double minDet, double& cu, double& cv) const {
    cu = cv = 0.0;
    const double det = mxx * myy - mxy * mxy;
    if (det <= minDet) return;
    const double lxx = myy / det, lxy = -mxy / det, lyy = mxx / det;
    cu = (lxx * gux + lxy * guy) * sx + (lxy * gux + lyy * guy) * sy;
    cv = (lxx * gvx + lxy * gvy) * sx + (lxy * gvx + lyy * gvy) * sy;
  }
};

}  // namespace fipsph
