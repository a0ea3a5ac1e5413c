// toYaml: the resolved scene as YAML, every field written, units in comments.
//
// Written by hand rather than with YAML::Emitter so that strings are always quoted (a
// pass-through string "1.0" must come back as a string, not a number), reals always carry a
// decimal point or exponent (so 1000.0 does not come back as an integer), and each line can
// carry its unit.
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "core/scene/scene_checks.hpp"
#include "core/scene/scene_names.hpp"
#include "core/scene/scene_parser.hpp"

namespace fipsph {

namespace {

using namespace scene_detail;

std::string real(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  std::string s = fmt::format("{}", v);  // shortest text that reads back to the same double
  if (s.find_first_not_of("-0123456789") == std::string::npos) s += ".0";
  return s;
}

std::string count(std::int64_t v) {
  return v == std::numeric_limits<std::int64_t>::max() ? ".inf" : fmt::format("{}", v);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string key(const std::string& k) {
  bool plain = !k.empty() && (std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_');
  for (const char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) plain = false;
  // Keys that YAML would read as something other than a string stay quoted.
  if (k == "true" || k == "false" || k == "null" || k == "True" || k == "False" ||
      k == "TRUE" || k == "FALSE" || k == "Null" || k == "NULL" || k == "y" || k == "n" ||
      k == "yes" || k == "no" || k == "on" || k == "off")
    plain = false;
  return plain ? k : quote(k);
}

std::string point(Point p) { return fmt::format("[{}, {}]", real(p.x), real(p.y)); }

std::string region(const Region& r) {
  switch (r.shape) {
    case Region::Shape::Rectangle:
      return fmt::format("{{rectangle: {{min: {}, max: {}}}}}", point(r.min), point(r.max));
    case Region::Shape::Circle:
      return fmt::format("{{circle: {{center: {}, radius: {}}}}}", point(r.center), real(r.radius));
    case Region::Shape::Union:
    case Region::Shape::Difference: {
      std::string parts;
      for (const Region& p : r.parts) parts += (parts.empty() ? "" : ", ") + region(p);
      return fmt::format("{{{}: [{}]}}", r.shape == Region::Shape::Union ? "union" : "difference",
                         parts);
    }
    case Region::Shape::Expression:
      return fmt::format("{{expression: {}, bounds: {{min: {}, max: {}}}}}",
                         quote(r.expression.text()), point(r.min), point(r.max));
  }
  return "{}";
}

void params(std::string& out, const std::string& name, const ParamList& list, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (list.empty()) {
    out += fmt::format("{}{}: {{}}\n", pad, key(name));
    return;
  }
  out += fmt::format("{}{}:\n", pad, key(name));
  for (const ParamEntry& e : list.entries) {
    const auto& v = e.value.value;
    if (const auto* b = std::get_if<bool>(&v))
      out += fmt::format("{}  {}: {}\n", pad, key(e.key), *b ? "true" : "false");
    else if (const auto* i = std::get_if<long long>(&v))
      out += fmt::format("{}  {}: {}\n", pad, key(e.key), *i);
    else if (const auto* d = std::get_if<double>(&v))
      out += fmt::format("{}  {}: {}\n", pad, key(e.key), real(*d));
    else if (const auto* s = std::get_if<std::string>(&v))
      out += fmt::format("{}  {}: {}\n", pad, key(e.key), quote(*s));
    else
      params(out, e.key, std::get<ParamList>(v), indent + 2);
  }
}

}  // namespace

std::string toYaml(const Scene& s) {
  std::string o;
  auto line = [&o](const std::string& text) { o += text + "\n"; };
  line(fmt::format("# fipsph scene as resolved from {} (every field, defaults filled in)",
                   s.sourceFile.empty() ? std::string("<unknown>") : s.sourceFile));
  line(fmt::format("name: {}", quote(s.name)));
  line(fmt::format("description: {}", quote(s.description)));
  line(fmt::format("resolution: {}  # d [m]", real(s.d)));
  line("domain:  # a particle outside this box breaks the run [m]");
  line(fmt::format("  min: {}", point(s.domainMin)));
  line(fmt::format("  max: {}", point(s.domainMax)));
  line("lattice:");
  line(fmt::format("  origin: {}  # particles start at origin + (i d, j d) [m]", point(s.latticeOrigin)));

  line("fluids:");
  for (const FluidSpec& f : s.fluids) {
    line(fmt::format("  - name: {}", quote(f.name)));
    line(fmt::format("    density: {}  # [kg/m^3]", real(f.density)));
    line(fmt::format("    viscosity: {}  # dynamic, [Pa s]", real(f.viscosity)));
    line(fmt::format("    region: {}  # [m]", region(f.region)));
  }

  line("initial_velocity:");
  line(fmt::format("  type: {}", nameOf(initialVelocityNames(), s.initialVelocity.type)));
  if (s.initialVelocity.type == InitialVelocitySpec::Type::Uniform)
    line(fmt::format("  value: {}  # [m/s]", point(s.initialVelocity.value)));
  if (s.initialVelocity.type == InitialVelocitySpec::Type::Strain) {
    line(fmt::format("  rate: {}  # u = rate (x - cx), v = -rate (y - cy) [1/s]",
                     real(s.initialVelocity.rate)));
    line(fmt::format("  center: {}  # [m]", point(s.initialVelocity.center)));
  }
  if (s.initialVelocity.type == InitialVelocitySpec::Type::Expression) {
    line(fmt::format("  u: {}  # [m/s] in x, y [m]", quote(s.initialVelocity.u.text())));
    line(fmt::format("  v: {}  # [m/s] in x, y [m]", quote(s.initialVelocity.v.text())));
  }

  if (s.walls.empty()) {
    line("walls: []");
  } else {
    line("walls:");
    const double hOverD = s.scheme.hOverD;
    for (const WallSpec& w : s.walls) {
      std::string sides;
      for (const auto& [on, name] : {std::pair{w.left, "left"}, std::pair{w.right, "right"},
                                     std::pair{w.bottom, "bottom"}, std::pair{w.top, "top"}})
        if (on) sides += (sides.empty() ? "" : ", ") + std::string(name);
      line(fmt::format("  - box: {{min: {}, max: {}}}  # inner faces [m]", point(w.min), point(w.max)));
      line(fmt::format("    sides: [{}]", sides));
      line(fmt::format("    layers: {}  # 0 = ceil(2 h/d) = {}", w.layers,
                       scene_detail::resolvedWallLayers(WallSpec{}, hOverD)));
    }
  }

  const bool anyEffect = s.effects.gravity || s.effects.viscosity || s.effects.centralForce;
  line(anyEffect ? "effects:  # only the effects named here exist in the run" : "effects: {}");
  if (s.effects.gravity) {
    line("  gravity:");
    line(fmt::format("    g: {}  # [m/s^2]", point(s.effects.gravity->g)));
  }
  if (s.effects.viscosity) {
    line("  viscosity:  # laminar, each fluid's viscosity");
    line(fmt::format("    phases: {}  # within: own phase only; across: every fluid",
                     nameOf(viscosityPhasesNames(), s.effects.viscosity->phases)));
  }
  if (s.effects.centralForce) {
    line("  central_force:  # f = -omega^2 (x - center)");
    line(fmt::format("    omega: {}  # [1/s]", real(s.effects.centralForce->omega)));
    line(fmt::format("    center: {}  # [m]", point(s.effects.centralForce->center)));
  }

  const SchemeSpec& sc = s.scheme;
  line("scheme:");
  line(fmt::format("  kernel: {}", nameOf(kernelNames(), sc.kernel)));
  line(fmt::format("  h_over_d: {}  # h / d [-]", real(sc.hOverD)));
  line(fmt::format("  laplacian: {}", nameOf(laplacianNames(), sc.laplacian)));
  line(fmt::format("  gradient: {}", nameOf(gradientNames(), sc.gradient)));
  line(fmt::format("  correction_min_det: {}  # [-]", real(sc.correctionMinDet)));
  line(fmt::format("  source: {}", nameOf(sourceNames(), sc.source)));
  line(fmt::format("  ecs: {}", sc.ecs ? "true" : "false"));
  line(fmt::format("  density_invariance: {}  # gamma of gamma (n* - n0)/(n0 dt^2); 0 = off [-]", real(sc.densityInvariance)));
  line(fmt::format("  stabilisation: {}", nameOf(stabilisationNames(), sc.stabilisation)));
  line(fmt::format("  stabilisation_distance: {}  # d_DS / d [-]", real(sc.stabilisationDistance)));
  line(fmt::format("  stabilisation_isolated: {}  # fewer same-phase neighbours: cross-phase DS by volume; 0 = off", sc.stabilisationIsolated));
  line(fmt::format("  stabilisation_cap: {}  # max separation per pair and step / d_DS; 0 = unbounded [-]", real(sc.stabilisationCap)));
  line(fmt::format("  shifting: {}", nameOf(shiftingNames(), sc.shifting)));
  line(fmt::format("  shifting_coefficient: {}  # A in dr = -A h |u| dt grad C [-]", real(sc.shiftingCoefficient)));
  line(fmt::format("  shifting_max: {}  # cap per step / d [-]", real(sc.shiftingMax)));
  line("  free_surface:");
  line(fmt::format("    beta: {}  # n < beta n0 ... [-]", real(sc.freeSurfaceBeta)));
  line(fmt::format("    offset: {}  # ... and centroid offset > offset d [-]", real(sc.freeSurfaceOffset)));
  line(fmt::format("    beta_low: {}  # ... or n < beta_low n0 [-]", real(sc.freeSurfaceBetaLow)));
  line(fmt::format("    zero_level: {}  # p = 0 at the surface particles or d/2 outside them", nameOf(zeroLevelNames(), sc.freeSurfaceZeroLevel)));
  line(fmt::format("    lambda: {}  # ... or lambda_min(M) < lambda x lattice value [-]", real(sc.freeSurfaceLambda)));
  line(fmt::format("  wall_pressure: {}", nameOf(wallPressureNames(), sc.wallPressure)));
  line(fmt::format("  laplacian_correction: {}", nameOf(laplacianCorrectionNames(), sc.laplacianCorrection)));
  line(fmt::format("  reorder_every: {}  # neighbour rebuilds; 0 = never", sc.reorderEvery));

  line("interface:");
  line(fmt::format("  model: {}", s.interface.model));
  params(o, "options", s.interface.options, 2);

  const SolverSpec& so = s.solver;
  line("solver:");
  line(fmt::format("  method: {}", quote(so.method)));
  line(fmt::format("  preconditioner: {}", quote(so.preconditioner)));
  line(fmt::format("  tolerance: {}  # relative residual [-]", real(so.tolerance)));
  line(fmt::format("  max_iterations: {}", so.maxIterations));
  line(fmt::format("  warm_start: {}", so.warmStart ? "true" : "false"));
  line(fmt::format("  preconditioner_reuse: {}  # rebuild every k solves", so.preconditionerReuse));
  line(fmt::format("  on_failure: {}", so.onFailure));
  line("  fallback:");
  line(fmt::format("    method: {}", quote(so.fallbackMethod)));
  line(fmt::format("    preconditioner: {}", quote(so.fallbackPreconditioner)));
  params(o, "belos", so.belos, 2);
  params(o, "preconditioner_params", so.preconditionerParams, 2);

  line("time:");
  line(fmt::format("  end: {}  # [s]", real(s.time.end)));
  line(fmt::format("  courant: {}  # alpha_dt [-]", real(s.time.courant)));
  line(fmt::format("  dt_max: {}  # [s]", real(s.time.dtMax)));
  line(fmt::format("  dt_min: {}  # [s]", real(s.time.dtMin)));
  line(fmt::format("  max_steps: {}", count(s.time.maxSteps)));
  line(fmt::format("  pressure_acceleration: {}  # dt <= c sqrt(h / max|a_p|); 0 = off [-]", real(s.time.pressureAccelerationLimit)));
  line(fmt::format("  max_displacement: {}  # reject a step moving a particle further / d; 0 = off [-]", real(s.time.maxStepDisplacement)));

  line("gauge:  # closed domains only: fixes the pressure constant");
  line(fmt::format("  type: {}", nameOf(gaugeNames(), s.gauge.type)));
  if (s.gauge.point) line(fmt::format("  point: {}  # [m]", point(*s.gauge.point)));
  line(fmt::format("  pressure: {}  # [Pa]", real(s.gauge.pressure)));

  line("output:");
  line(fmt::format("  every: {}  # simulated time between frames [s]; 0 = first and last", real(s.output.every)));
  line(fmt::format("  vtu: {}", s.output.vtu ? "true" : "false"));
  line(fmt::format("  progress_seconds: {}  # wall time between progress lines [s]; 0 = none",
                   real(s.output.progressSeconds)));

  line("reference:");
  line(fmt::format("  type: {}", s.reference.type));
  if (s.reference.columnWidth > 0.0)
    line(fmt::format("  column_width: {}  # martin_moyce: a [m]", real(s.reference.columnWidth)));
  if (s.reference.hasProbe) line(fmt::format("  probe: {}  # pressure probe [m]", point(s.reference.probe)));

  line("guard:");
  line(fmt::format("  max_volume_error: {}  # max |n/n0 - 1| [-]", real(s.guard.maxVolumeError)));
  line(fmt::format("  max_scattered: {}", count(s.guard.maxScattered)));
  line(fmt::format("  max_energy_growth: {}  # (E - E0)/|E0| [-]", real(s.guard.maxEnergyGrowth)));
  return o;
}

}  // namespace fipsph
