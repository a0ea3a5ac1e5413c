#include "app/pressure_probe.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace fipsph {

double PressureProbe::sample(const StateView& state) const {
  const Particles& P = state.particles;
  const Kernel& kernel = state.kernel;
  const double rs2 = kernel.supportRadius() * kernel.supportRadius();
  double sw = 0.0, swp = 0.0;
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] == Kind::Dummy) continue;
    const double dx = P.x[i] - x_, dy = P.y[i] - y_;
    const double r2 = dx * dx + dy * dy;
    if (r2 >= rs2) continue;
    const double w = P.V[i] * kernel.w(std::sqrt(r2));
    sw += w;
    swp += w * P.p[i];
  }
  if (state.distributed()) {
    std::array<double, 2> sums{sw, swp};
    state.sum(sums);
    sw = sums[0];
    swp = sums[1];
  }
  return sw > 0.0 ? swp / sw : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace fipsph
