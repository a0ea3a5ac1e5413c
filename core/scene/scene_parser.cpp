// The scene schema: YAML tree -> Scene, field by field (docs/scene-reference.md).
//
// Every read goes through MapNode, which logs an issue and carries on, so one pass reports
// every problem in the file. Whole-scene checks on the lattice follow in scene_checks.cpp.
#include "core/scene/scene_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "core/scene/expression_field.hpp"
#include "core/scene/scene_checks.hpp"
#include "core/scene/scene_names.hpp"
#include "core/scene/scene_overrides.hpp"
#include "core/scene/region_parser.hpp"
#include "core/scene/yaml_reader.hpp"

namespace fipsph {

namespace {

using namespace scene_detail;

constexpr std::size_t kMaxFluids = 255;  // phase ids are 8-bit

bool isName(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return s != "." && s != "..";
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// A string field that must be a file-name-safe name.
bool nameField(MapNode& m, const std::string& key, std::string& out, bool required) {
  std::string s = out;
  if (!m.string(key, s, required)) return false;
  if (!m.has(key)) return true;
  if (!isName(s)) {
    m.log().add(m.markOf(key), m.childPath(key), "\"" + s + "\"",
                "must be a non-empty name of letters, digits, '_', '-' and '.' (it names "
                "output files)");
    return false;
  }
  out = s;
  return true;
}

// ---------------------------------------------------------------------------- blocks

void parseFluids(MapNode& root, Scene& scene, SceneMarks& marks) {
  IssueLog& log = root.log();
  const std::string allowed = fmt::format("a list of 1 to {} fluids", kMaxFluids);
  if (!root.present("fluids")) {
    root.requiredMissing("fluids", allowed);
    return;
  }
  const YAML::Node list = root.get("fluids");
  const YAML::Mark listMark = root.markOf("fluids");
  if (!list.IsSequence()) {
    log.add(listMark, "fluids", displayValue(list),
            "must be " + allowed + " ({name: ..., density: ..., region: ...} each)");
    return;
  }
  if (list.size() == 0) {
    log.add(listMark, "fluids", "[]", "must be " + allowed + ": a scene needs a fluid");
    return;
  }
  if (list.size() > kMaxFluids) {
    log.add(listMark, "fluids", fmt::format("{} fluids", list.size()),
            fmt::format("must be {} (phase ids are 8-bit)", allowed));
    return;
  }
  std::map<std::string, std::size_t> firstByName;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = fmt::format("fluids[{}]", i);
    MapNode f(log, list[i], path, markOr(list[i], listMark));
    FluidSpec fluid;
    bool regionOk = false;
    YAML::Mark regionMark = f.mark();
    if (f.ok()) {
      if (nameField(f, "name", fluid.name, true)) {
        const auto [it, inserted] = firstByName.emplace(fluid.name, i);
        if (!inserted)
          log.add(f.markOf("name"), f.childPath("name"), "\"" + fluid.name + "\"",
                  fmt::format("duplicate fluid name (fluids[{}] is also called that): names must "
                              "be unique",
                              it->second));
      }
      f.real("density", fluid.density, positive("kg/m^3"), true);
      f.real("viscosity", fluid.viscosity, nonNegative("Pa s"));
      if (!f.present("region")) {
        f.requiredMissing("region", "a region, e.g. {rectangle: {min: [x, y], max: [x, y]}}");
      } else {
        regionMark = f.markOf("region");
        regionOk = parseRegion(log, f.get("region"), f.childPath("region"), regionMark,
                               fluid.region, marks.expressions);
      }
      f.finish();
    }
    scene.fluids.push_back(std::move(fluid));
    marks.fluidOk.push_back(regionOk);
    marks.fluidRegion.push_back(regionMark);
  }
}

void parseWalls(MapNode& root, Scene& scene, SceneMarks& marks) {
  IssueLog& log = root.log();
  if (!root.has("walls")) {
    if (root.present("walls")) root.requiredMissing("walls", "a list of walls (or leave it out)");
    return;
  }
  const YAML::Node list = root.get("walls");
  const YAML::Mark listMark = root.markOf("walls");
  if (!list.IsSequence()) {
    log.add(listMark, "walls", displayValue(list),
            "must be a list of walls ({box: {min: [x, y], max: [x, y]}, sides: [...]} each)");
    marks.wallsOk = false;
    return;
  }
  static const std::vector<std::string> kSides = {"left", "right", "bottom", "top"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = fmt::format("walls[{}]", i);
    MapNode w(log, list[i], path, markOr(list[i], listMark));
    WallSpec wall;
    bool ok = w.ok();
    if (ok) {
      if (!w.present("box")) {
        w.requiredMissing("box", "{min: [x, y], max: [x, y]}, the tank's inner faces [m]");
        ok = false;
      } else {
        MapNode box(log, w.get("box"), w.childPath("box"), w.markOf("box"));
        ok = box.ok();
        if (ok) {
          ok = box.point("min", wall.min, "m", true);
          ok = box.point("max", wall.max, "m", true) && ok;
          box.finish();
          if (ok && !(wall.min.x < wall.max.x && wall.min.y < wall.max.y)) {
            log.add(box.markOf("max"), w.childPath("box"), displayValue(w.get("box")),
                    "min must be below max in both x and y");
            ok = false;
          }
        }
      }
      if (w.has("sides")) {
        const YAML::Node sides = w.get("sides");
        const std::string sidesPath = w.childPath("sides");
        if (!sides.IsSequence() || sides.size() == 0) {
          log.add(w.markOf("sides"), sidesPath, displayValue(sides),
                  "must be a non-empty list of " + joinNames(kSides));
          ok = false;
        } else {
          wall.left = wall.right = wall.bottom = wall.top = false;
          for (std::size_t k = 0; k < sides.size(); ++k) {
            const std::string sp = fmt::format("{}[{}]", sidesPath, k);
            std::string side;
            if (!readString(log, sides[k], sp, w.markOf("sides"), side)) {
              ok = false;
              continue;
            }
            bool* flag = side == "left"     ? &wall.left
                         : side == "right"  ? &wall.right
                         : side == "bottom" ? &wall.bottom
                         : side == "top"    ? &wall.top
                                            : nullptr;
            if (flag == nullptr) {
              std::string message = "must be one of " + joinNames(kSides);
              if (const std::string near = closestMatch(side, kSides); !near.empty())
                message += " (did you mean '" + near + "'?)";
              log.add(markOr(sides[k], w.markOf("sides")), sp, side, message);
              ok = false;
            } else if (*flag) {
              log.add(markOr(sides[k], w.markOf("sides")), sp, side, "is listed twice");
              ok = false;
            } else {
              *flag = true;
            }
          }
        }
      } else if (w.present("sides")) {
        w.requiredMissing("sides", "a non-empty list of " + joinNames(kSides));
        ok = false;
      }
      IntegerRule layers;
      layers.lo = 0;
      layers.hi = 20;
      ok = w.integer("layers", wall.layers, layers) && ok;
      w.finish();
    }
    scene.walls.push_back(wall);
    marks.wall.push_back(w.mark());
    marks.wallsOk = marks.wallsOk && ok;
  }
}

void parseInitialVelocity(MapNode& root, Scene& scene, SceneMarks& marks) {
  if (!root.present("initial_velocity")) return;
  MapNode m(root.log(), root.get("initial_velocity"), "initial_velocity",
            root.markOf("initial_velocity"));
  if (!m.ok()) return;
  InitialVelocitySpec& v = scene.initialVelocity;
  using T = InitialVelocitySpec::Type;
  const bool typeOk = m.choice("type", v.type, initialVelocityNames());
  if (typeOk) {
    if (v.type == T::Uniform) m.point("value", v.value, "m/s", true);
    if (v.type == T::Strain) {
      m.real("rate", v.rate, anyFinite("1/s"), true);
      m.point("center", v.center, "m");
    }
    if (v.type == T::Expression)
      for (const auto& [key, field] : {std::pair{"u", &v.u}, std::pair{"v", &v.v}})
        readExpression(m, key, *field,
                       fmt::format("{} [m/s] as an expression in x, y [m], e.g. "
                                   "\"0.01*sin(2*pi*x)\" or \"0\"",
                                   key),
                       true, marks.expressions);
    const std::string typeName = nameOf(initialVelocityNames(), v.type);
    const std::vector<std::pair<std::string, T>> uses = {{"value", T::Uniform},
                                                         {"rate", T::Strain},
                                                         {"center", T::Strain},
                                                         {"u", T::Expression},
                                                         {"v", T::Expression}};
    for (const auto& [key, user] : uses)
      if (user != v.type && m.present(key))
        m.log().add(m.markOf(key), m.childPath(key), displayValue(m.get(key)),
                    fmt::format("is only used with type: {} (this is type: {})",
                                nameOf(initialVelocityNames(), user), typeName));
  } else {
    for (const char* key : {"value", "rate", "center", "u", "v"}) m.get(key);
  }
  m.finish();
}

void parseEffects(MapNode& root, Scene& scene) {
  if (!root.present("effects")) return;
  MapNode m(root.log(), root.get("effects"), "effects", root.markOf("effects"));
  if (!m.ok()) return;
  if (m.present("gravity")) {
    MapNode g(m.log(), m.get("gravity"), "effects.gravity", m.markOf("gravity"));
    GravitySpec spec;
    if (g.ok()) {
      g.point("g", spec.g, "m/s^2");
      g.finish();
    }
    scene.effects.gravity = spec;
  }
  if (m.present("viscosity")) {
    MapNode v(m.log(), m.get("viscosity"), "effects.viscosity", m.markOf("viscosity"));
    ViscositySpec spec;
    if (v.ok()) {
      v.choice("phases", spec.phases, viscosityPhasesNames());
      v.finish();
    }
    scene.effects.viscosity = spec;
  }
  if (m.present("central_force")) {
    MapNode c(m.log(), m.get("central_force"), "effects.central_force", m.markOf("central_force"));
    CentralForceSpec spec;
    if (c.ok()) {
      c.real("omega", spec.omega, nonNegative("1/s"));
      c.point("center", spec.center, "m");
      c.finish();
    }
    scene.effects.centralForce = spec;
  }
  m.finish();
}

void parseScheme(MapNode& root, Scene& scene, SceneMarks& marks) {
  marks.hOverDOk = true;
  if (!root.present("scheme")) return;
  MapNode m(root.log(), root.get("scheme"), "scheme", root.markOf("scheme"));
  if (!m.ok()) {
    marks.hOverDOk = false;
    return;
  }
  SchemeSpec& s = scene.scheme;
  m.choice("kernel", s.kernel, kernelNames());
  marks.hOverDOk = m.real("h_over_d", s.hOverD, interval(1.0, false, 2.0, false, "-"));
  m.choice("laplacian", s.laplacian, laplacianNames());
  m.choice("gradient", s.gradient, gradientNames());
  m.real("correction_min_det", s.correctionMinDet, interval(0.0, false, 1.0, true, "-"));
  m.choice("source", s.source, sourceNames());
  m.boolean("ecs", s.ecs);
  m.real("density_invariance", s.densityInvariance, interval(0.0, false, 1.0, false, "-"));
  if (m.has("stabilisation") && m.get("stabilisation").IsScalar() && m.get("stabilisation").Scalar() == "shift")
    fmt::print(stderr, "note: scheme.stabilisation = shift is deprecated; it is now called ds_positions "
                       "(the DS displacement applied to positions; Fickian shifting is scheme.shifting)\n");
  m.choice("stabilisation", s.stabilisation, stabilisationNames());
  m.real("stabilisation_distance", s.stabilisationDistance, interval(0.0, true, 1.0, false, "d"));
  m.real("stabilisation_cap", s.stabilisationCap, interval(0.0, false, 1.0, false, "d_DS"));
  {
    IntegerRule isolated;
    isolated.lo = 0;
    isolated.hi = 100;
    m.integer("stabilisation_isolated", s.stabilisationIsolated, isolated);
  }
  m.choice("shifting", s.shifting, shiftingNames());
  m.real("shifting_coefficient", s.shiftingCoefficient, interval(0.0, true, 100.0, false, "-"));
  m.real("shifting_max", s.shiftingMax, interval(0.0, true, 0.5, false, "d"));
  if (m.present("free_surface")) {
    MapNode fs(m.log(), m.get("free_surface"), "scheme.free_surface", m.markOf("free_surface"));
    if (fs.ok()) {
      const bool betaOk = fs.real("beta", s.freeSurfaceBeta, interval(0.0, true, 1.0, false, "n0"));
      fs.real("offset", s.freeSurfaceOffset, nonNegative("d"));
      const bool lowOk =
          fs.real("beta_low", s.freeSurfaceBetaLow, interval(0.0, true, 1.0, false, "n0"));
      fs.choice("zero_level", s.freeSurfaceZeroLevel, zeroLevelNames());
      fs.real("lambda", s.freeSurfaceLambda, interval(0.0, false, 1.0, true, "lattice lambda_min"));
      if (betaOk && lowOk && s.freeSurfaceBetaLow > s.freeSurfaceBeta)
        fs.log().add(fs.markOf("beta_low"), fs.childPath("beta_low"),
                     fmt::format("{}", s.freeSurfaceBetaLow),
                     fmt::format("must be <= beta = {} (beta_low is the stricter threshold)",
                                 s.freeSurfaceBeta));
      fs.finish();
    }
  }
  m.choice("wall_pressure", s.wallPressure, wallPressureNames());
  m.choice("laplacian_correction", s.laplacianCorrection, laplacianCorrectionNames());
  IntegerRule reorder;
  reorder.lo = 0;
  m.integer("reorder_every", s.reorderEvery, reorder);
  m.finish();
}

void parseInterface(MapNode& root, Scene& scene) {
  if (!root.present("interface")) return;
  MapNode m(root.log(), root.get("interface"), "interface", root.markOf("interface"));
  if (!m.ok()) return;
  std::string model = scene.interface.model;
  if (m.string("model", model) && m.has("model")) {
    if (!isIdentifier(model))
      m.log().add(m.markOf("model"), "interface.model", "\"" + model + "\"",
                  "must be a model name (letters, digits and '_'), e.g. single_phase, "
                  "plain_multiphase, fip");
    else
      scene.interface.model = model;
  }
  m.params("options", scene.interface.options);
  m.finish();
}

void nonEmptyString(MapNode& m, const std::string& key, std::string& out, const char* what) {
  std::string s = out;
  if (!m.string(key, s) || !m.has(key)) return;
  if (s.empty()) {
    m.log().add(m.markOf(key), m.childPath(key), "\"\"", std::string("must name ") + what);
    return;
  }
  out = s;
}

void parseSolver(MapNode& root, Scene& scene) {
  if (!root.present("solver")) return;
  MapNode m(root.log(), root.get("solver"), "solver", root.markOf("solver"));
  if (!m.ok()) return;
  SolverSpec& s = scene.solver;
  // Method and preconditioner names are checked by makePressureSolver (it owns the list).
  nonEmptyString(m, "method", s.method, "a Krylov method (e.g. CG, GMRES, BICGSTAB, direct)");
  nonEmptyString(m, "preconditioner", s.preconditioner, "a preconditioner (e.g. none, muelu)");
  m.real("tolerance", s.tolerance, interval(0.0, true, 1.0, true, "-"));
  IntegerRule atLeastOne;
  atLeastOne.lo = 1;
  m.integer("max_iterations", s.maxIterations, atLeastOne);
  m.boolean("warm_start", s.warmStart);
  m.integer("preconditioner_reuse", s.preconditionerReuse, atLeastOne);
  m.choice("on_failure", s.onFailure, onFailureNames());
  if (m.present("fallback")) {
    MapNode f(m.log(), m.get("fallback"), "solver.fallback", m.markOf("fallback"));
    if (f.ok()) {
      nonEmptyString(f, "method", s.fallbackMethod, "a Krylov method");
      nonEmptyString(f, "preconditioner", s.fallbackPreconditioner, "a preconditioner");
      f.finish();
    }
  }
  m.params("belos", s.belos);
  m.params("preconditioner_params", s.preconditionerParams);
  m.finish();
}

void parseTime(MapNode& root, Scene& scene) {
  if (!root.present("time")) return;
  MapNode m(root.log(), root.get("time"), "time", root.markOf("time"));
  if (!m.ok()) return;
  TimeSpec& t = scene.time;
  m.real("end", t.end, positive("s"));
  m.real("courant", t.courant, interval(0.0, true, 0.5, false, "-"));
  NumberRule dtMax = positive("s");
  dtMax.allowInfinity = true;
  const bool maxOk = m.real("dt_max", t.dtMax, dtMax);
  const bool minOk = m.real("dt_min", t.dtMin, positive("s"));
  if (maxOk && minOk && !(t.dtMin < t.dtMax))
    m.log().add(m.markOf("dt_min"), "time.dt_min", fmt::format("{}", t.dtMin),
                fmt::format("must be below time.dt_max = {}", t.dtMax));
  IntegerRule steps;
  steps.lo = 1;
  steps.allowInfinity = true;
  m.integer("max_steps", t.maxSteps, steps);
  m.real("pressure_acceleration", t.pressureAccelerationLimit, interval(0.0, false, 10.0, false, "-"));
  m.real("max_displacement", t.maxStepDisplacement, interval(0.0, false, 10.0, false, "d"));
  m.finish();
}

void parseGauge(MapNode& root, Scene& scene) {
  if (!root.present("gauge")) return;
  MapNode m(root.log(), root.get("gauge"), "gauge", root.markOf("gauge"));
  if (!m.ok()) return;
  m.choice("type", scene.gauge.type, gaugeNames());
  if (m.present("point")) {
    Point p;
    if (m.point("point", p, "m")) scene.gauge.point = p;
  }
  m.real("pressure", scene.gauge.pressure, anyFinite("Pa"));
  m.finish();
}

void parseOutput(MapNode& root, Scene& scene) {
  if (!root.present("output")) return;
  MapNode m(root.log(), root.get("output"), "output", root.markOf("output"));
  if (!m.ok()) return;
  m.real("every", scene.output.every, nonNegative("s"));
  m.boolean("vtu", scene.output.vtu);
  m.real("progress_seconds", scene.output.progressSeconds, nonNegative("s"));
  m.finish();
}

void parseReference(MapNode& root, Scene& scene, SceneMarks& marks) {
  if (!root.present("reference")) return;
  MapNode m(root.log(), root.get("reference"), "reference", root.markOf("reference"));
  if (!m.ok()) return;
  ReferenceSpec& r = scene.reference;
  const bool typeOk = m.choice("type", r.type, referenceNames());
  if (typeOk && r.type == "martin_moyce" && !m.present("column_width"))
    m.requiredMissing("column_width", "the initial column width a > 0 [m] for type martin_moyce");
  else
    m.real("column_width", r.columnWidth, positive("m"));
  if (m.present("probe")) {
    marks.probeGiven = true;
    marks.probe = m.markOf("probe");
    r.hasProbe = m.point("probe", r.probe, "m");
  }
  m.finish();
}

void parseGuard(MapNode& root, Scene& scene) {
  if (!root.present("guard")) return;
  MapNode m(root.log(), root.get("guard"), "guard", root.markOf("guard"));
  if (!m.ok()) return;
  NumberRule volume = positive("-");
  volume.allowInfinity = true;
  m.real("max_volume_error", scene.guard.maxVolumeError, volume);
  IntegerRule scattered;
  scattered.lo = 0;
  scattered.allowInfinity = true;
  m.integer("max_scattered", scene.guard.maxScattered, scattered);
  NumberRule growth = positive("-");
  growth.allowInfinity = true;
  m.real("max_energy_growth", scene.guard.maxEnergyGrowth, growth);
  m.finish();
}

void parseDomainAndLattice(MapNode& root, Scene& scene, SceneMarks& marks) {
  if (root.present("domain")) {
    marks.domainGiven = true;
    MapNode m(root.log(), root.get("domain"), "domain", root.markOf("domain"));
    marks.domain = m.mark();
    if (m.ok()) {
      bool ok = m.point("min", scene.domainMin, "m", true);
      ok = m.point("max", scene.domainMax, "m", true) && ok;
      m.finish();
      if (ok && !(scene.domainMin.x < scene.domainMax.x && scene.domainMin.y < scene.domainMax.y)) {
        root.log().add(m.markOf("max"), "domain", displayValue(root.get("domain")),
                       "min must be below max in both x and y");
        ok = false;
      }
      marks.domainOk = ok;
    }
  }
  if (root.present("lattice")) {
    marks.originGiven = false;
    MapNode m(root.log(), root.get("lattice"), "lattice", root.markOf("lattice"));
    if (m.ok()) {
      marks.originGiven = m.present("origin");
      marks.originOk = m.point("origin", scene.latticeOrigin, "m");
      m.finish();
    } else {
      marks.originGiven = true;  // unusable: skip the lattice checks
      marks.originOk = false;
    }
  }
}

Scene parseScene(const YAML::Node& rootNode, IssueLog& log) {
  Scene scene;
  SceneMarks marks;
  marks.root = rootNode.Mark();
  MapNode root(log, rootNode, "", rootNode.Mark());
  nameField(root, "name", scene.name, true);
  root.string("description", scene.description);
  marks.dOk = root.real("resolution", scene.d, positive("m"), true);
  parseDomainAndLattice(root, scene, marks);
  parseFluids(root, scene, marks);
  parseInitialVelocity(root, scene, marks);
  parseWalls(root, scene, marks);
  parseEffects(root, scene);
  parseScheme(root, scene, marks);
  parseInterface(root, scene);
  // the viscous coupling FIP implies (its phases meet through the pressure only)
  if (scene.effects.viscosity && scene.effects.viscosity->phases == ViscositySpec::Phases::Auto)
    scene.effects.viscosity->phases =
        scene.interface.model == "fip" ? ViscositySpec::Phases::Within : ViscositySpec::Phases::Across;
  parseSolver(root, scene);
  parseTime(root, scene);
  parseGauge(root, scene);
  parseOutput(root, scene);
  parseReference(root, scene, marks);
  parseGuard(root, scene);
  root.finish();
  resolveAndCheckLattice(scene, marks, log);
  return scene;
}

}  // namespace

Scene loadSceneFromText(const std::string& text, const std::string& sourceName,
                        const std::vector<std::string>& overrides) {
  IssueLog log(sourceName);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    log.add(e.mark, "", "", "YAML syntax error: " + e.msg);
    throw SceneError(std::move(log.issues()));
  }
  if (!root.IsDefined() || root.IsNull()) {
    log.add(YAML::Mark::null_mark(), "", "",
            "the scene is empty: it needs at least name, resolution and fluids");
    throw SceneError(std::move(log.issues()));
  }
  if (!root.IsMap()) {
    log.add(root.Mark(), "", displayValue(root),
            "the top level of a scene must be a map (name: ..., resolution: ..., fluids: ...)");
    throw SceneError(std::move(log.issues()));
  }
  log.setOverrides(applyOverrides(root, overrides, log));
  Scene scene = parseScene(root, log);
  if (!log.empty()) {
    // In file order (the parse visits blocks in schema order); --set issues first.
    auto& issues = log.issues();
    std::stable_sort(issues.begin(), issues.end(), [](const SceneIssue& a, const SceneIssue& b) {
      const bool ao = !a.fromOverride.empty(), bo = !b.fromOverride.empty();
      if (ao != bo) return ao;
      if (a.line != b.line) return a.line < b.line;
      return a.column < b.column;
    });
    throw SceneError(std::move(issues));
  }
  scene.sourceFile = sourceName;
  return scene;
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    SceneIssue issue;
    issue.file = path;
    issue.message = "is a directory, not a scene file";
    throw SceneError({issue});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    SceneIssue issue;
    issue.file = path;
    issue.message = fmt::format("cannot read the scene file: {}", std::strerror(errno));
    throw SceneError({issue});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return loadSceneFromText(text.str(), path, overrides);
}

}  // namespace fipsph
