// Field-by-field comparison of two Scenes for the round-trip tests: returns the first field
// that differs ("" when equal), so a failure names it. sourceFile is not compared (it names
// where the text came from, not what it says).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "core/scene/scene.hpp"

namespace fipsph::test {

inline std::string diffParams(const ParamList& a, const ParamList& b, const std::string& path);

inline std::string diffParamValue(const ParamValue& a, const ParamValue& b, const std::string& path) {
  if (a.value.index() != b.value.index()) return path + " (type)";
  if (const auto* la = std::get_if<ParamList>(&a.value))
    return diffParams(*la, std::get<ParamList>(b.value), path);
  if (const auto* da = std::get_if<double>(&a.value))
    return *da == std::get<double>(b.value) ? "" : path;
  if (const auto* ia = std::get_if<long long>(&a.value))
    return *ia == std::get<long long>(b.value) ? "" : path;
  if (const auto* ba = std::get_if<bool>(&a.value)) return *ba == std::get<bool>(b.value) ? "" : path;
  return std::get<std::string>(a.value) == std::get<std::string>(b.value) ? "" : path;
}

inline std::string diffParams(const ParamList& a, const ParamList& b, const std::string& path) {
  if (a.entries.size() != b.entries.size()) return path + " (size)";
  for (std::size_t i = 0; i < a.entries.size(); ++i) {
    if (a.entries[i].key != b.entries[i].key) return path + " (key " + a.entries[i].key + ")";
    const std::string d = diffParamValue(a.entries[i].value, b.entries[i].value,
                                         path + "." + a.entries[i].key);
    if (!d.empty()) return d;
  }
  return "";
}

// Exact comparison: toYaml writes doubles in their shortest round-trip form.
inline bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
inline bool same(Point a, Point b) { return same(a.x, b.x) && same(a.y, b.y); }

inline std::string diffRegion(const Region& a, const Region& b, const std::string& path) {
  if (a.shape != b.shape) return path + ".shape";
  switch (a.shape) {
    case Region::Shape::Rectangle:
      return same(a.min, b.min) && same(a.max, b.max) ? "" : path + ".rectangle";
    case Region::Shape::Circle:
      return same(a.center, b.center) && same(a.radius, b.radius) ? "" : path + ".circle";
    case Region::Shape::Expression:
      return a.expression == b.expression && same(a.min, b.min) && same(a.max, b.max)
                 ? ""
                 : path + ".expression";
    default:
      if (a.parts.size() != b.parts.size()) return path + ".parts";
      for (std::size_t i = 0; i < a.parts.size(); ++i) {
        const std::string d = diffRegion(a.parts[i], b.parts[i], fmt::format("{}[{}]", path, i));
        if (!d.empty()) return d;
      }
      return "";
  }
}

// The first field in which two scenes differ ("" if none), by part.
#define FIPSPH_SAME(expr, name) \
  if (!(expr)) return name

inline std::string diffGeometry(const Scene& a, const Scene& b) {
  FIPSPH_SAME(a.name == b.name, "name");
  FIPSPH_SAME(a.description == b.description, "description");
  FIPSPH_SAME(same(a.d, b.d), "resolution");
  FIPSPH_SAME(same(a.domainMin, b.domainMin) && same(a.domainMax, b.domainMax), "domain");
  FIPSPH_SAME(same(a.latticeOrigin, b.latticeOrigin), "lattice.origin");
  FIPSPH_SAME(a.latticeStreamFunction == b.latticeStreamFunction, "lattice.stream_function");
  FIPSPH_SAME(a.fluids.size() == b.fluids.size(), "fluids (count)");
  for (std::size_t i = 0; i < a.fluids.size(); ++i) {
    const FluidSpec& fa = a.fluids[i];
    const FluidSpec& fb = b.fluids[i];
    const std::string p = fmt::format("fluids[{}]", i);
    FIPSPH_SAME(fa.name == fb.name && same(fa.density, fb.density) && same(fa.viscosity, fb.viscosity), p);
    if (std::string d = diffRegion(fa.region, fb.region, p + ".region"); !d.empty()) return d;
  }
  FIPSPH_SAME(a.walls.size() == b.walls.size(), "walls (count)");
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    const WallSpec& wa = a.walls[i];
    const WallSpec& wb = b.walls[i];
    FIPSPH_SAME(same(wa.min, wb.min) && same(wa.max, wb.max) && wa.left == wb.left &&
                    wa.right == wb.right && wa.bottom == wb.bottom && wa.top == wb.top &&
                    wa.layers == wb.layers && wa.slipLeft == wb.slipLeft && wa.slipRight == wb.slipRight &&
                    wa.slipBottom == wb.slipBottom && wa.slipTop == wb.slipTop,
                fmt::format("walls[{}]", i));
  }
  return "";
}

inline std::string diffInitialAndEffects(const Scene& a, const Scene& b) {
  const auto& va = a.initialVelocity;
  const auto& vb = b.initialVelocity;
  FIPSPH_SAME(va.type == vb.type && same(va.value, vb.value) && same(va.rate, vb.rate) &&
                  same(va.center, vb.center) && va.u == vb.u && va.v == vb.v,
              "initial_velocity");
  const auto* ga = a.effects.find<GravitySpec>();
  const auto* gb = b.effects.find<GravitySpec>();
  FIPSPH_SAME(!ga == !gb && (!ga || same(ga->g, gb->g)), "effects.gravity");
  FIPSPH_SAME(!a.effects.find<ViscositySpec>() == !b.effects.find<ViscositySpec>(), "effects.viscosity");
  const auto* ca = a.effects.find<CentralForceSpec>();
  const auto* cb = b.effects.find<CentralForceSpec>();
  FIPSPH_SAME(!ca == !cb && (!ca || (same(ca->omega, cb->omega) && same(ca->center, cb->center))),
              "effects.central_force");
  const auto* ta = a.effects.find<SurfaceTensionSpec>();
  const auto* tb = b.effects.find<SurfaceTensionSpec>();
  FIPSPH_SAME(!ta == !tb && (!ta || same(ta->sigma, tb->sigma)), "effects.surface_tension");
  return "";
}

inline std::string diffSchemeAndInterface(const Scene& a, const Scene& b) {
  const SchemeSpec& sa = a.scheme;
  const SchemeSpec& sb = b.scheme;
  FIPSPH_SAME(sa.kernel == sb.kernel && same(sa.hOverD, sb.hOverD) && sa.laplacian == sb.laplacian &&
                  sa.gradient == sb.gradient && same(sa.correctionMinDet, sb.correctionMinDet) &&
                  sa.ecs == sb.ecs && sa.stabilisation == sb.stabilisation &&
                  same(sa.stabilisationDistance, sb.stabilisationDistance) &&
                  same(sa.freeSurfaceBeta, sb.freeSurfaceBeta) &&
                  same(sa.freeSurfaceOffset, sb.freeSurfaceOffset) &&
                  same(sa.freeSurfaceBetaLow, sb.freeSurfaceBetaLow) &&
                  sa.wallPressure == sb.wallPressure && sa.laplacianCorrection == sb.laplacianCorrection && sa.source == sb.source && sa.densityInvariance == sb.densityInvariance && sa.freeSurfaceZeroLevel == sb.freeSurfaceZeroLevel && sa.shifting == sb.shifting && sa.shiftingCoefficient == sb.shiftingCoefficient && sa.shiftingMax == sb.shiftingMax && sa.freeSurfaceLambda == sb.freeSurfaceLambda && sa.freeSurfaceLambdaSupports == sb.freeSurfaceLambdaSupports &&
                  sa.reorderEvery == sb.reorderEvery,
              "scheme");
  FIPSPH_SAME(a.interface.model == b.interface.model, "interface.model");
  if (std::string d = diffParams(a.interface.options, b.interface.options, "interface.options"); !d.empty())
    return d;
  return "";
}

inline std::string diffSolver(const Scene& a, const Scene& b) {
  const SolverSpec& pa = a.solver;
  const SolverSpec& pb = b.solver;
  FIPSPH_SAME(pa.method == pb.method && pa.preconditioner == pb.preconditioner &&
                  same(pa.tolerance, pb.tolerance) && pa.maxIterations == pb.maxIterations &&
                  pa.warmStart == pb.warmStart && pa.preconditionerReuse == pb.preconditionerReuse &&
                  pa.onFailure == pb.onFailure && pa.fallbackMethod == pb.fallbackMethod &&
                  pa.fallbackPreconditioner == pb.fallbackPreconditioner,
              "solver");
  if (std::string d = diffParams(pa.belos, pb.belos, "solver.belos"); !d.empty()) return d;
  if (std::string d = diffParams(pa.preconditionerParams, pb.preconditionerParams,
                                 "solver.preconditioner_params");
      !d.empty())
    return d;
  return "";
}

inline std::string diffRunControl(const Scene& a, const Scene& b) {
  FIPSPH_SAME(same(a.time.end, b.time.end) && same(a.time.courant, b.time.courant) &&
                  same(a.time.dtMax, b.time.dtMax) && same(a.time.dtMin, b.time.dtMin) &&
                  a.time.maxSteps == b.time.maxSteps,
              "time");
  FIPSPH_SAME(same(a.output.every, b.output.every) && a.output.vtu == b.output.vtu &&
                  same(a.output.progressSeconds, b.output.progressSeconds),
              "output");
  FIPSPH_SAME(a.reference.type == b.reference.type &&
                  same(a.reference.columnWidth, b.reference.columnWidth) &&
                  a.reference.hasProbe == b.reference.hasProbe && a.reference.benchmark == b.reference.benchmark &&
                  (!a.reference.hasProbe || same(a.reference.probe, b.reference.probe)),
              "reference");
  FIPSPH_SAME(same(a.guard.maxVolumeError, b.guard.maxVolumeError) &&
                  a.guard.maxScattered == b.guard.maxScattered &&
                  same(a.guard.maxEnergyGrowth, b.guard.maxEnergyGrowth),
              "guard");
  return "";
}

#undef FIPSPH_SAME

inline std::string diffScenes(const Scene& a, const Scene& b) {
  for (auto part : {diffGeometry, diffInitialAndEffects, diffSchemeAndInterface, diffSolver, diffRunControl})
    if (std::string d = part(a, b); !d.empty()) return d;
  return "";
}

}  // namespace fipsph::test
