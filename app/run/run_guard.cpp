#include "app/run/run_guard.hpp"

#include <cmath>
#include <span>
#include <fmt/format.h>

namespace fipsph {

std::string RunGuard::check(const StateView& state, const StepReport& rep,
                            const StepDiagnostics& diag) const {
  const auto broke = [&](const std::string& why) {
    return fmt::format("broke at t = {:.6g} s, step {}, because {}", rep.time, rep.step, why);
  };
  if (!rep.finite) return broke("a fluid position or velocity is not finite (NaN or infinity)");
  if (!rep.solve.converged)
    return broke(fmt::format("the PPE solve failed: {}", rep.solve.message.empty() ? "not converged" : rep.solve.message));
  const Particles& P = state.particles;
  const Point lo = scene_.domainMin, hi = scene_.domainMax;
  // the first fluid particle outside the domain (several ranks: the lowest rank's first, so
  // that every rank stops with the same message)
  double outside[4] = {0.0, 0.0, 0.0, 0.0};  // found, global id, x, y
  for (Index i = 0; i < state.owned; ++i) {
    if (P.kind[i] != Kind::Fluid) continue;
    if (P.x[i] < lo.x || P.x[i] > hi.x || P.y[i] < lo.y || P.y[i] > hi.y) {
      outside[0] = 1.0;
      outside[1] = static_cast<double>(P.gid[i]);
      outside[2] = P.x[i];
      outside[3] = P.y[i];
      break;
    }
  }
  std::span<const double> all(outside);
  if (state.distributed()) all = state.domain->allGather(all);
  for (std::size_t r = 0; r < all.size(); r += 4)
    if (all[r] > 0.0)
      return broke(fmt::format("particle {} left the domain [{}, {}] x [{}, {}] m at ({:.4g}, {:.4g}) m",
                               static_cast<GlobalId>(all[r + 1]), lo.x, hi.x, lo.y, hi.y, all[r + 2], all[r + 3]));
  if (state.time < scene_.time.end * (1.0 - 1e-12) && state.nextDt < scene_.time.dtMin)
    return broke(fmt::format("the time step collapsed to {:.3e} s (time.dt_min = {:.3e} s); max |u| = {:.4g} m/s",
                             state.nextDt, scene_.time.dtMin, rep.maxSpeed));
  if (diag.volumeErrorMax > scene_.guard.maxVolumeError)
    return broke(fmt::format("the volume error max |n/n0 - 1| = {:.3g} exceeds guard.max_volume_error = {:.3g}",
                             diag.volumeErrorMax, scene_.guard.maxVolumeError));
  if (diag.scattered > scene_.guard.maxScattered)
    return broke(fmt::format("{} scattered particles (same-phase neighbours fill < 0.2 of a lattice support, app/scattered.hpp) exceed guard.max_scattered = {}",
                             diag.scattered, scene_.guard.maxScattered));
  if (diag.energyDrift > scene_.guard.maxEnergyGrowth)
    return broke(fmt::format("the total energy grew to {:.3g} E0 ((E - E0)/|E0| = {:.3g} exceeds guard.max_energy_growth = {:.3g})",
                             1.0 + diag.energyDrift, diag.energyDrift, scene_.guard.maxEnergyGrowth));
  return {};
}

}  // namespace fipsph
