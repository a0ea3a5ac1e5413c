#include "app/run/growth.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "app/io/output_directory.hpp"
#include "app/io/vtu_writer.hpp"
#include "core/isph_stepper.hpp"
#include "core/particle_generation.hpp"
#include "core/scene/scene_names.hpp"
#include "strategies/registry.hpp"
#include "strategies/run_parts.hpp"

namespace fipsph {

namespace {

// One step from `start`; returns the particles after it and the step length.
Particles stepFrom(const Scene& scene, const Particles& start, double& dt) {
  IsphStepper stepper(scene, buildRunParts(scene, start));
  dt = stepper.nextDt();
  const StepReport rep = stepper.step();
  if (!rep.finite || !rep.solve.converged)
    throw std::runtime_error(fmt::format("growth: the step from the perturbed state failed ({})",
                                         rep.solve.converged ? "non-finite state" : rep.solve.message));
  return stepper.particles();
}

}  // namespace

GrowthResult measureGrowth(const Scene& sceneIn, const GrowthOptions& opt) {
  Scene scene = withTreatmentDefaults(sceneIn);
  double f = 0.0;  // body force scale [m/s^2]
  if (scene.effects.gravity) f = std::hypot(scene.effects.gravity->g.x, scene.effects.gravity->g.y);
  if (scene.effects.centralForce) f = std::max(f, scene.effects.centralForce->omega * scene.effects.centralForce->omega);
  if (!(f > 0.0))
    throw std::invalid_argument("growth: the scene has no body force (effects.gravity or central_force): no rest state to perturb");
  // The map is taken with the step the rest state takes (the body-force cap); fixing dt keeps
  // the perturbed and the unperturbed step the same length.
  const Kernel kernel(scene.scheme.kernel, scene.scheme.hOverD * scene.d);  // for the mode's support
  Particles rest = buildRunParts(scene).particles;  // as a run starts: generated, then selected
  for (Index i = 0; i < rest.size(); ++i) rest.u[i] = rest.v[i] = 0.0;
  scene.initialVelocity = {};
  GrowthResult res;
  res.restPositions = opt.restPositions;
  Particles base = stepFrom(scene, rest, res.dt);
  scene.time.dtMax = res.dt;
  scene.time.courant = 0.5;  // so that the perturbation never sets dt below the cap
  base = stepFrom(scene, rest, res.dt);

  const double uScale = opt.amplitude * std::sqrt(f * scene.d);  // [m/s]
  const double xScale = uScale * res.dt;                          // [m], for the mode's location
  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const Index n = rest.size();
  std::vector<double> dx(n, 0.0), dy(n, 0.0), du(n, 0.0), dv(n, 0.0);
  for (Index i = 0; i < n; ++i)
    if (rest.kind[i] == Kind::Fluid) {
      du[i] = uScale * uni(rng);
      dv[i] = uScale * uni(rng);
    }
  // |delta|^2 = sum m |du|^2: the kinetic energy of the perturbation. Positions are carried
  // but not measured: a displacement that no force restores (a rearrangement that keeps n)
  // is neutral, and measured it would make a stable scheme read 1 + 1/k after k iterations.
  const auto norm = [&] {
    double s = 0.0;
    for (Index i = 0; i < n; ++i) s += rest.m[i] * (du[i] * du[i] + dv[i] * dv[i]);
    return std::sqrt(s);
  };
  double size = norm();
  const double target = size;
  // staged like a run's output: an interrupted or failing measurement leaves what was there
  std::optional<io::OutputDirectory> out;
  std::ofstream csv;
  if (!opt.outDir.empty()) {
    out.emplace(opt.outDir);
    csv.open(out->path("growth.csv"));
    csv << "iteration,factor,per_second\n";
  }
  for (int it = 0; it < opt.iterations; ++it) {
    Particles start = rest;
    for (Index i = 0; i < n; ++i) {
      if (!opt.restPositions) {
        start.x[i] += dx[i];
        start.y[i] += dy[i];
      }
      start.u[i] += du[i];
      start.v[i] += dv[i];
    }
    double dt = 0.0;
    const Particles after = stepFrom(scene, start, dt);
    for (Index i = 0; i < n; ++i) {
      if (rest.kind[i] != Kind::Fluid) continue;
      dx[i] = after.x[i] - base.x[i];
      dy[i] = after.y[i] - base.y[i];
      du[i] = after.u[i] - base.u[i];
      dv[i] = after.v[i] - base.v[i];
    }
    const double grown = norm();
    const double factor = grown / size;
    res.factors.push_back(factor);
    if (csv) csv << fmt::format("{},{:.10g},{:.10g}\n", it + 1, factor, std::pow(factor, 1.0 / res.dt));
    if (!(grown > 0.0) || !std::isfinite(grown)) break;
    for (Index i = 0; i < n; ++i) {  // rescale to the starting amplitude
      dx[i] *= target / grown;
      dy[i] *= target / grown;
      du[i] *= target / grown;
      dv[i] *= target / grown;
    }
    size = target;
  }
  // The estimate: the geometric mean of the factors over the second half of the iterations.
  // A single factor is enough for a real dominant eigenvalue; a complex pair (an oscillating
  // mode) makes the single factors swing about its modulus.
  {
    double logSum = 0.0;
    const std::size_t from = res.factors.size() / 2;
    for (std::size_t k = from; k < res.factors.size(); ++k) logSum += std::log(res.factors[k]);
    res.factor = res.factors.empty() ? 0.0 : std::exp(logSum / static_cast<double>(res.factors.size() - from));
  }
  res.perSecond = std::pow(res.factor, 1.0 / res.dt);

  // where the mode sits: by its kinetic energy m |du|^2 (what the factor measures)
  double best = -1.0, wsum = 0.0, cx = 0.0, cy = 0.0;
  Index peak = -1;
  std::vector<double> amp(n, 0.0);
  res.phaseShare.assign(sceneIn.fluids.size(), 0.0);
  for (Index i = 0; i < n; ++i) {
    if (rest.kind[i] != Kind::Fluid) continue;
    const double e = rest.m[i] * (du[i] * du[i] + dv[i] * dv[i]);
    amp[i] = std::sqrt((du[i] * du[i] + dv[i] * dv[i])) / uScale;
    wsum += e;
    cx += e * rest.x[i];
    cy += e * rest.y[i];
    if (rest.phase[i] < res.phaseShare.size()) res.phaseShare[rest.phase[i]] += e;
    if (e > best) {
      best = e;
      peak = i;
    }
  }
  if (wsum > 0.0) {
    res.centroidX = cx / wsum;
    res.centroidY = cy / wsum;
    for (double& v : res.phaseShare) v /= wsum;
  }
  (void)xScale;
  if (peak >= 0) {
    res.peakX = rest.x[peak];
    res.peakY = rest.y[peak];
    res.peakPhase = rest.phase[peak];
    const double r2 = kernel.supportRadius() * kernel.supportRadius();
    for (Index j = 0; j < n; ++j) {
      if (j == peak) continue;
      const double ex = rest.x[j] - rest.x[peak], ey = rest.y[j] - rest.y[peak];
      if (ex * ex + ey * ey >= r2) continue;
      if (rest.kind[j] != Kind::Fluid) ++res.peakWallNeighbours;
      else if (rest.phase[j] == rest.phase[peak]) ++res.peakSamePhaseNeighbours;
      else ++res.peakOtherPhaseNeighbours;
    }
  }
  if (!opt.outDir.empty()) {
    io::VtuWriter vtu;
    vtu.setPoints(rest.x, rest.y);
    vtu.addVector("mode_displacement", dx, dy);
    vtu.addVector("mode_velocity", du, dv);
    vtu.addScalar("mode_amplitude", std::span<const double>(amp));
    vtu.addScalar("phase", std::span<const std::uint8_t>(rest.phase));
    vtu.addScalar("kind", rest.kind);
    vtu.write(out->path("mode.vtu").string());
    {
      std::ofstream md(out->path("growth.md"));
      md << formatGrowth(scene, res);
    }
    csv.close();
    out->publish();
  }
  return res;
}

std::string formatGrowth(const Scene& scene, const GrowthResult& r) {
  std::string s = fmt::format(
      "growth of the step map at rest{}, scene '{}', interface {}, {} iterations, dt = {:.4g} s\n"
      "  factor per step {:.6f} (geometric mean of the second half; {:.4g} per simulated second): the rest state is {}\n"
      "  mode (by kinetic energy): peak at ({:.4g}, {:.4g}) m, phase {}, neighbours {} same-phase / {} other-phase / {} wall;\n"
      "        centroid ({:.4g}, {:.4g}) m; share of its kinetic energy by phase: {}\n",
      r.restPositions ? " (velocities only, rest positions)" : "", scene.name, scene.interface.model, r.factors.size(), r.dt, r.factor, r.perSecond,
      r.factor > 1.0 + 1e-6 ? "UNSTABLE" : "stable", r.peakX, r.peakY, r.peakPhase,
      r.peakSamePhaseNeighbours, r.peakOtherPhaseNeighbours, r.peakWallNeighbours, r.centroidX,
      r.centroidY, fmt::join(r.phaseShare, " / "));
  s += "  factors:";
  for (std::size_t k = 0; k < r.factors.size(); ++k) s += fmt::format("{}{:.5f}", k % 10 ? " " : "\n    ", r.factors[k]);
  s += "\n";
  return s;
}

}  // namespace fipsph
