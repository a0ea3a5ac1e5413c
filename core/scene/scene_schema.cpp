// Every field of the scene file, block by block: key, type, unit, default (the struct's own
// default in scene.hpp), what is allowed and what it means. To add a field: a member with its
// default in scene.hpp and one line here; the parser, `fipsph validate`, the resolved scene and
// the tables of docs/scene-reference.md follow (tests/unit/scene/test_scene_fields.cpp fails
// until the page is regenerated).
#include "core/scene/scene_schema.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "core/scene/region_parser.hpp"
#include "core/scene/scene_checks.hpp"
#include "core/scene/scene_names.hpp"

namespace fipsph::scene_detail {

namespace {

// ------------------------------------------------------------------- the scene's own kinds of field

// A string that must name something (a solver method): checked where it is used, which names
// where the scene wrote it when `where` is given.
template <class B>
Field<B> nonEmpty(std::string key, std::string B::*m, std::string what, std::string doc,
                  std::string B::*where = nullptr) {
  Field<B> f = field<B>(std::move(key), "string", "", "non-empty", std::move(doc));
  f.read = [m, what, where](MapNode& n, const std::string& k, B& b, FieldReadContext&) {
    std::string s = b.*m;
    if (!n.string(k, s)) return false;
    if (!n.has(k)) return true;
    if (where != nullptr) b.*where = n.log().where(n.markOf(k), n.childPath(k));
    if (s.empty()) {
      n.log().add(n.markOf(k), n.childPath(k), "\"\"", "must name " + what);
      return false;
    }
    b.*m = s;
    return true;
  };
  f.write = [m](const B& b) { return yamlQuote(b.*m); };
  return f;
}

bool isFileName(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return s != "." && s != "..";
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// A name that becomes part of output file names (the scene's, a fluid's).
constexpr std::size_t kMaxFileNameLength = 100;
template <class B>
Field<B> fileName(std::string key, std::string B::*m, std::string doc) {
  Field<B> f = field<B>(std::move(key), "name", "", "letters, digits, '_', '-' and '.', at most 100 characters", std::move(doc));
  f.read = [m](MapNode& n, const std::string& k, B& b, FieldReadContext& c) {
    std::string s = b.*m;
    if (!n.string(k, s, c.required)) return false;
    if (!n.has(k)) return true;
    if (!isFileName(s)) {
      n.log().add(n.markOf(k), n.childPath(k), "\"" + (s.size() > 60 ? s.substr(0, 57) + "..." : s) + "\"",
                  "must be a non-empty name of letters, digits, '_', '-' and '.' (it names "
                  "output files)");
      return false;
    }
    if (s.size() > kMaxFileNameLength) {
      // a frame is <name>_000000.vtu, a staging folder <name>.partial-<pid>: a file name has 255 bytes
      n.log().add(n.markOf(k), n.childPath(k), "\"" + s.substr(0, 57) + "...\"",
                  fmt::format("is {} characters long: at most {} (it names output files and folders)", s.size(),
                              kMaxFileNameLength));
      return false;
    }
    b.*m = s;
    return true;
  };
  f.write = [m](const B& b) { return yamlQuote(b.*m); };
  return f;
}

// The name of something a registry outside core/scene owns (an interface model, a reference):
// only its spelling is checked here, the registry checks that it exists when the run is set up
// (`fipsph validate` does).
template <class B>
Field<B> registeredName(std::string key, std::string B::*m, std::string B::*where, std::string what,
                        std::string doc) {
  Field<B> f = field<B>(std::move(key), "name", "", "a registered " + what + " name (letters, digits and '_')", std::move(doc));
  f.read = [m, where, what](MapNode& n, const std::string& k, B& b, FieldReadContext& c) {
    std::string s = b.*m;
    if (!n.string(k, s, c.required)) return false;
    if (!n.has(k)) return true;
    b.*where = n.log().where(n.markOf(k), n.childPath(k));
    if (!isIdentifier(s)) {
      n.log().add(n.markOf(k), n.childPath(k), "\"" + s + "\"",
                  std::string("must be ") + (std::string("aeiou").find(what[0]) != std::string::npos ? "an " : "a ") +
                      what + " name (letters, digits and '_')");
      return false;
    }
    b.*m = s;
    return true;
  };
  f.write = [m](const B& b) { return b.*m; };
  return f;
}

template <class B>
Field<B> passThrough(std::string key, ParamList B::*m, std::string doc) {
  Field<B> f = field<B>(std::move(key), "pass-through", "", "a map of numbers, booleans, strings and maps", std::move(doc));
  f.read = [m](MapNode& n, const std::string& k, B& b, FieldReadContext&) { return n.params(k, b.*m); };
  f.writeLines = [m](std::string& out, const std::string& k, const B& b, int indent) {
    yamlParams(out, k, b.*m, indent);
  };
  return f;
}

template <class B>
Field<B> expression(std::string key, Expression B::*m, std::string what, std::string doc) {
  Field<B> f = field<B>(std::move(key), "expression", "", "an expression in x, y [m] (below)", std::move(doc));
  f.read = [m, what](MapNode& n, const std::string& k, B& b, FieldReadContext& c) {
    return readExpression(n, k, b.*m, what, c.required, c.expressions);
  };
  f.write = [m](const B& b) { return yamlQuote((b.*m).text()); };
  return f;
}

// lattice.stream_function: optional, written only when given.
Field<Scene> streamFunction() {
  Field<Scene> f = expression("lattice.stream_function", &Scene::latticeStreamFunction,
                              "psi [m^2] as an expression in x, y [m], e.g. \"-0.04/pi*sin(pi*x)*sin(pi*y/2)\"",
                              "psi [m^2]: each fluid lattice point is first carried for unit time along "
                              "(dpsi/dy, -dpsi/dx), an area-keeping flow (below); none: the lattice as it is");
  f.defaultText = "none";
  f.write = [](const Scene& s) {
    return s.latticeStreamFunction.empty() ? std::string() : yamlQuote(s.latticeStreamFunction.text());
  };
  return f;
}

std::string boxText(Point lo, Point hi) {
  return fmt::format("{{min: {}, max: {}}}", yamlPoint(lo.x, lo.y), yamlPoint(hi.x, hi.y));
}

// "min must be below max" for a box given as two point fields of one block.
template <class B>
void checkBox(const B& b, BlockRead& r, IssueLog& log, const std::string& box, Point B::*lo, Point B::*hi) {
  if (!r.present(box) || !r.ok(box) || !r.ok(box + ".min") || !r.ok(box + ".max")) return;
  if ((b.*lo).x < (b.*hi).x && (b.*lo).y < (b.*hi).y) return;
  log.add(r.mark(box + ".max"), r.path(box), boxText(b.*lo, b.*hi), "min must be below max in both x and y");
  r.fail(box);
}

}  // namespace

// ----------------------------------------------------------------------------- the blocks

const Block<Scene>& topLevelBlock() {
  static const Block<Scene> b = [] {
    Block<Scene> k{"", "", {}, nullptr};
    k.fields = {
        required(fileName("name", &Scene::name, "names the output files and the default output folder runs/<name>")),
        text("description", &Scene::description, "free text, recorded in the manifest"),
        required(number("resolution", &Scene::d, positive("m"), "d, the initial particle spacing")),
        required(defaultIs(point("domain.min", &Scene::domainMin, "m", "lower-left corner of the box the fluid must stay in (both corners when the block is given)"),
                           "derived (below)")),
        required(defaultIs(point("domain.max", &Scene::domainMax, "m", "upper-right corner; a fluid particle outside the box breaks the run"),
                           "derived (below)")),
        defaultIs(point("lattice.origin", &Scene::latticeOrigin, "m", "particles start at origin + (i d, j d)"),
                  "derived (below)"),
        streamFunction(),
    };
    k.check = [](const Scene& s, BlockRead& r, IssueLog& log) {
      checkBox(s, r, log, "domain", &Scene::domainMin, &Scene::domainMax);
    };
    return k;
  }();
  return b;
}

const Block<FluidSpec>& fluidBlock() {
  static const Block<FluidSpec> b = [] {
    Block<FluidSpec> k{"fluids[i]", "", {}, nullptr};
    Field<FluidSpec> region = field<FluidSpec>("region", "region", "m", "a region (below) with at least one lattice point",
        "where the fluid starts");
    region.required = true;
    region.read = [](MapNode& n, const std::string& key, FluidSpec& f, FieldReadContext& c) {
      if (!n.present(key)) {
        n.requiredMissing(key, "a region, e.g. {rectangle: {min: [x, y], max: [x, y]}}");
        return false;
      }
      return parseRegion(n.log(), n.get(key), n.childPath(key), n.markOf(key), f.region, c.expressions);
    };
    region.write = [](const FluidSpec& f) { return regionYaml(f.region); };
    k.fields = {
        required(fileName("name", &FluidSpec::name, "unique among the fluids; the list's order is the phase id")),
        required(number("density", &FluidSpec::density, positive("kg/m^3"), "rho; particle masses are rho d^2")),
        number("viscosity", &FluidSpec::viscosity, nonNegative("Pa s"),
               "dynamic viscosity mu, used only with the viscosity effect"),
        region,
    };
    return k;
  }();
  return b;
}

const Block<InitialVelocitySpec>& initialVelocityBlock() {
  using V = InitialVelocitySpec;
  static const Block<V> b = [] {
    Block<V> k{"initial_velocity", "", {}, nullptr};
    k.fields = {
        choice("type", &V::type, initialVelocityNames,
               "zero; uniform: u = value; strain: u = rate (x - cx), v = -rate (y - cy); expression: u, v"),
        required(when(point("value", &V::value, "m/s", "the uniform velocity"), "type", "uniform")),
        required(when(number("rate", &V::rate, anyFinite("1/s"), "the strain rate A0"), "type", "strain")),
        when(point("center", &V::center, "m", "the strain centre (cx, cy)"), "type", "strain"),
        required(when(expression("u", &V::u,
                                 "u [m/s] as an expression in x, y [m], e.g. \"0.01*sin(2*pi*x)\" or \"0\"",
                                 "u [m/s] at each fluid particle"),
                      "type", "expression")),
        required(when(expression("v", &V::v,
                                 "v [m/s] as an expression in x, y [m], e.g. \"0.01*sin(2*pi*x)\" or \"0\"",
                                 "v [m/s] at each fluid particle"),
                      "type", "expression")),
    };
    return k;
  }();
  return b;
}

namespace {

const std::vector<std::string> kSideNames = {"left", "right", "bottom", "top"};

// A list of a tank's sides into four flags (left, right, bottom, top). An empty list is refused
// for the sides themselves (within == nullptr) and allowed for a subset of them (within: the
// sides the tank has; a side it does not have is refused).
bool readSides(MapNode& w, const std::string& key, const std::array<bool*, 4>& flags,
               const std::array<bool, 4>* within) {
  const YAML::Node list = w.get(key);
  const std::string path = w.childPath(key);
  if (!list.IsSequence() || (within == nullptr && list.size() == 0)) {
    w.log().add(w.markOf(key), path, displayValue(list),
                std::string(within == nullptr ? "must be a non-empty list of " : "must be a list of ") +
                    joinNames(kSideNames));
    return false;
  }
  bool ok = true;
  for (bool* f : flags) *f = false;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string sp = fmt::format("{}[{}]", path, i);
    std::string side;
    if (!readString(w.log(), list[i], sp, w.markOf(key), side)) {
      ok = false;
      continue;
    }
    const auto at = std::find(kSideNames.begin(), kSideNames.end(), side);
    if (at == kSideNames.end()) {
      std::string message = "must be one of " + joinNames(kSideNames);
      if (const std::string near = closestMatch(side, kSideNames); !near.empty())
        message += " (did you mean '" + near + "'?)";
      w.log().add(markOr(list[i], w.markOf(key)), sp, side, message);
      ok = false;
      continue;
    }
    const auto s = static_cast<std::size_t>(at - kSideNames.begin());
    if (*flags[s]) {
      w.log().add(markOr(list[i], w.markOf(key)), sp, side, "is listed twice");
      ok = false;
    } else if (within != nullptr && !(*within)[s]) {
      w.log().add(markOr(list[i], w.markOf(key)), sp, side, "is not one of the tank's sides (walls[i].sides)");
      ok = false;
    } else {
      *flags[s] = true;
    }
  }
  return ok;
}

std::string sidesText(const std::array<bool, 4>& on) {
  std::string s;
  for (std::size_t k = 0; k < on.size(); ++k)
    if (on[k]) s += (s.empty() ? "" : ", ") + kSideNames[k];
  return "[" + s + "]";
}

}  // namespace

const Block<WallSpec>& wallBlock() {
  static const Block<WallSpec> b = [] {
    Block<WallSpec> k{"walls[i]", "", {}, nullptr};
    Field<WallSpec> box = field<WallSpec>("box", "`{min: point, max: point}`", "m", "min < max in x and y; width and height whole multiples of d",
        "the tank's inner faces; wall particles sit at box.min + ((i + 1/2) d, (j + 1/2) d)");
    box.required = true;
    box.read = [](MapNode& w, const std::string& key, WallSpec& wall, FieldReadContext&) {
      if (!w.present(key)) {
        w.requiredMissing(key, "{min: [x, y], max: [x, y]}, the tank's inner faces [m]");
        return false;
      }
      MapNode m(w.log(), w.get(key), w.childPath(key), w.markOf(key));
      if (!m.ok()) return false;
      bool ok = m.point("min", wall.min, "m", true);
      ok = m.point("max", wall.max, "m", true) && ok;
      m.finish();
      if (ok && !(wall.min.x < wall.max.x && wall.min.y < wall.max.y)) {
        w.log().add(m.markOf("max"), w.childPath(key), displayValue(w.get(key)),
                    "min must be below max in both x and y");
        ok = false;
      }
      return ok;
    };
    box.write = [](const WallSpec& w) { return boxText(w.min, w.max); };

    Field<WallSpec> sides = field<WallSpec>("sides", "list of `left` \\| `right` \\| `bottom` \\| `top`", "", "non-empty, no side twice",
        "the sides the tank has");
    sides.defaultText = "`[left, right, bottom]` (open top)";
    sides.read = [](MapNode& w, const std::string& key, WallSpec& wall, FieldReadContext&) {
      if (!w.has(key)) {
        if (!w.present(key)) return true;
        w.requiredMissing(key, "a non-empty list of " + joinNames(kSideNames));
        return false;
      }
      return readSides(w, key, {&wall.left, &wall.right, &wall.bottom, &wall.top}, nullptr);
    };
    sides.write = [](const WallSpec& w) { return sidesText({w.left, w.right, w.bottom, w.top}); };
    Field<WallSpec> slip = field<WallSpec>("free_slip", "list of `left` \\| `right` \\| `bottom` \\| `top`", "",
        "sides the tank has, no side twice",
        "the sides with a free-slip condition (no shear stress: the viscous term sees the wall mirror the "
        "fluid's velocity); the others are no-slip");
    slip.defaultText = "`[]` (every side no-slip)";
    slip.read = [](MapNode& w, const std::string& key, WallSpec& wall, FieldReadContext&) {
      if (!w.has(key)) {
        if (!w.present(key)) return true;
        w.requiredMissing(key, "a list of " + joinNames(kSideNames));
        return false;
      }
      const std::array<bool, 4> has = {wall.left, wall.right, wall.bottom, wall.top};
      return readSides(w, key, {&wall.slipLeft, &wall.slipRight, &wall.slipBottom, &wall.slipTop}, &has);
    };
    slip.write = [](const WallSpec& w) {
      const bool any = w.slipLeft || w.slipRight || w.slipBottom || w.slipTop;
      return any ? sidesText({w.slipLeft, w.slipRight, w.slipBottom, w.slipTop}) : std::string();
    };
    k.fields = {
        box,
        sides,
        integer("layers", &WallSpec::layers, between(0, 20),
                "rows of wall particles; 0 = ceil(2 h / d), enough to fill the kernel support (3 at h/d = 1.2)"),
        slip,
    };
    return k;
  }();
  return b;
}

const Block<GravitySpec>& gravityBlock() {
  static const Block<GravitySpec> b{
      "effects.gravity", "", {point("g", &GravitySpec::g, "m/s^2", "body force per unit mass")}, nullptr};
  return b;
}

const Block<ViscositySpec>& viscosityBlock() {
  static const Block<ViscositySpec> b{
      "effects.viscosity",
      "laminar (Morris form), each fluid's viscosity",
      {choice("phases", &ViscositySpec::phases, viscosityPhasesNames,
              "within: a particle's viscous sum runs over its own phase only; across: over every fluid "
              "(harmonic mean of mu); auto: the treatment's choice, across for the built-in ones (the "
              "resolved scene writes the value used)")},
      nullptr};
  return b;
}

const Block<CentralForceSpec>& centralForceBlock() {
  static const Block<CentralForceSpec> b{
      "effects.central_force",
      "f = -omega^2 (x - center)",
      {number("omega", &CentralForceSpec::omega, nonNegative("1/s"), "Omega in f = -Omega^2 (x - center)"),
       point("center", &CentralForceSpec::center, "m", "the centre c")},
      nullptr};
  return b;
}

const Block<SurfaceTensionSpec>& surfaceTensionBlock() {
  static const Block<SurfaceTensionSpec> b{
      "effects.surface_tension",
      "surface tension between the two fluids (docs/method.md section 18); needs exactly two fluids",
      {required(number("sigma", &SurfaceTensionSpec::sigma, positive("N/m"), "the surface tension coefficient")),
       choice("form", &SurfaceTensionSpec::form, surfaceTensionFormNames,
              "force: a continuum surface force in the momentum equation; jump: the Laplace jump sigma kappa "
              "across every link between the phases, in the PPE and in the pressure gradient (balanced: a "
              "drop of uniform curvature is held at rest exactly; not with scheme.ppe: exact)"),
       integer("curvature_passes", &SurfaceTensionSpec::curvaturePasses, between(1, 64),
               "how many times the curvature is averaged over the interface band (weights |grad c| W); each "
               "pass widens the average by about a support radius")},
      nullptr};
  return b;
}

const Block<SchemeSpec>& schemeBlock() {
  using S = SchemeSpec;
  static const Block<S> b = [] {
    Block<S> k{"scheme", "", {}, nullptr};
    k.fields = {
        choice("kernel", &S::kernel, kernelNames, "the smoothing kernel, support radius 2h for both"),
        number("h_over_d", &S::hOverD, interval(1.0, false, 2.0, false, "-"), "smoothing length h / d"),
        choice("laplacian", &S::laplacian, laplacianNames, "the PPE Laplacian (docs/method.md section 7)"),
        choice("gradient", &S::gradient, gradientNames, "the pressure gradient (docs/method.md section 5)"),
        number("correction_min_det", &S::correctionMinDet, interval(0.0, false, 1.0, true, "-"),
               "below this determinant of the moment matrix the gradient correction is the identity, "
               "and DS / shifting move a particle without the Taylor correction of its velocity"),
        choice("source", &S::source, sourceNames,
               "the PPE source: hs, the number-density rate (Khayyer et al. 2009); corrected_divergence, "
               "-div u*/dt, exact for linear velocity fields (docs/method.md section 6)"),
        choice("ppe", &S::ppe, ppeNames,
               "how the PPE is built: compact, the treatment's rows (one support); exact, G^T (V/rho) G "
               "from the treatment's pressure gradient G with the source G^T V u*/dt (two supports): the "
               "velocity is projected orthogonally in the kinetic energy, so the projection never adds "
               "kinetic energy (docs/method.md section 17)"),
        flag("ecs", &S::ecs, "error-compensating source with hs (Khayyer & Gotoh 2011; docs/method.md section 6)"),
        number("density_invariance", &S::densityInvariance, interval(0.0, false, 1.0, false, "-"),
               "gamma of the relaxed density-invariance source gamma (n* - n0)/(n0 dt^2) (Asai et al. "
               "2012), a restoring term for clustered particles; 0 = off"),
        choice("stabilisation", &S::stabilisation, stabilisationNames,
               "dynamic stabilisation (docs/method.md section 9); ds_positions applies the DS displacement "
               "to positions only (Fickian shifting is `shifting`), its first name shift still read with a "
               "note; ds_split changes velocities only to stop a pair's approach and moves positions for "
               "the rest",
               {{"shift", "ds_positions"}}),
        number("stabilisation_distance", &S::stabilisationDistance, interval(0.0, true, 1.0, false, "d"),
               "d_DS / d, the pair distance DS restores"),
        number("stabilisation_cap", &S::stabilisationCap, interval(0.0, false, 1.0, false, "d_DS"),
               "bounded DS: beyond undoing its approach in the step a pair is separated by at most cap "
               "d_DS per step; 0 = the published, unbounded DS (docs/method.md section 9)"),
        choice("stabilisation_cap_per", &S::stabilisationCapPerCourantStep, stabilisationCapPerNames,
               "the time the cap is for: one time step, or one Courant step alpha_dt d / max|u| (a step "
               "shorter than that gets its share of the cap, so the separation per unit time does not grow "
               "as dt shrinks; docs/method.md section 9)"),
        integer("stabilisation_isolated", &S::stabilisationIsolated, between(0, 100),
                "a particle with fewer same-phase fluid neighbours shares its cross-phase DS correction "
                "by volume, not by mass; 0 = off"),
        choice("shifting", &S::shifting, shiftingNames,
               "Fickian particle shifting after the corrector (Lind et al. 2012), velocity "
               "re-interpolated at the new position"),
        number("shifting_coefficient", &S::shiftingCoefficient, interval(0.0, true, 100.0, false, "-"),
               "A in dr = -A h |u| dt grad C (Skillen et al. 2013)"),
        number("shifting_max", &S::shiftingMax, interval(0.0, true, 0.5, false, "d"), "largest shift per step"),
        choice("shifting_normal", &S::shiftingNearSurface, shiftingNormalNames,
               "where the outward normal part of the shift is dropped: on the free surface, or also "
               "for the particles next to it (docs/method.md section 9)"),
        number("free_surface.beta", &S::freeSurfaceBeta, interval(0.0, true, 1.0, false, "n0"),
               "a particle is on the free surface where n < beta n0 ..."),
        number("free_surface.offset", &S::freeSurfaceOffset, nonNegative("d"),
               "... and its neighbour centroid is off by more than offset d ..."),
        number("free_surface.beta_low", &S::freeSurfaceBetaLow, interval(0.0, true, 1.0, false, "n0"),
               "... or where n < beta_low n0 alone (beta_low <= beta)"),
        choice("free_surface.zero_level", &S::freeSurfaceZeroLevel, zeroLevelNames,
               "where p = 0: at the surface particles (centre), or half a spacing outside them along the "
               "surface normal (docs/method.md section 4)"),
        number("free_surface.lambda", &S::freeSurfaceLambda, interval(0.0, false, 1.0, true, "lattice lambda_min"),
               "... or where the smallest eigenvalue of the kernel moment matrix is below lambda times its "
               "lattice value; 0 turns this test off"),
        choice("free_surface.lambda_supports", &S::freeSurfaceLambdaSupports, lambdaSupportsNames,
               "the particles the eigenvalue test applies to: all, or single_phase, those whose support "
               "holds no fluid of another phase (a compressed cluster among another phase is anisotropic "
               "without being cut; docs/method.md section 4)"),
        choice("wall_pressure", &S::wallPressure, wallPressureNames,
               "dummy-particle pressure: hydrostatic, the row particle's plus rho f . dx; copy, the row "
               "particle's (docs/method.md section 8)"),
        choice("laplacian_correction", &S::laplacianCorrection, laplacianCorrectionNames,
               "consistent: every PPE row exact for linear pressure (non-symmetric matrix); "
               "surface_diagonal: free-surface rows only (symmetric); none (symmetric)"),
        integer("reorder_every", &S::reorderEvery, atLeast(0),
                "reorder particles by cell every k neighbour rebuilds; 0 = never"),
    };
    k.check = [](const S& s, BlockRead& r, IssueLog& log) {
      const std::string low = "free_surface.beta_low";
      if (s.ppe == PpeType::Exact) {
        // the exact projection's source is the adjoint of the gradient alone
        if (r.ok("ecs") && s.ecs)
          log.add(r.mark("ecs"), r.path("ecs"), "true", "must be false with ppe: exact (its source is G^T V u*/dt)");
        if (r.ok("density_invariance") && s.densityInvariance > 0.0)
          log.add(r.mark("density_invariance"), r.path("density_invariance"), fmt::format("{}", s.densityInvariance),
                  "must be 0 with ppe: exact (its source is G^T V u*/dt)");
        if (r.ok("free_surface.zero_level") && s.freeSurfaceZeroLevel == S::ZeroLevel::HalfSpacing)
          log.add(r.mark("free_surface.zero_level"), r.path("free_surface.zero_level"), "half_spacing",
                  "must be centre with ppe: exact (p = 0 at the surface particles)");
      }
      if (r.ok("free_surface.beta") && r.ok(low) && s.freeSurfaceBetaLow > s.freeSurfaceBeta)
        log.add(r.mark(low), r.path(low), fmt::format("{}", s.freeSurfaceBetaLow),
                fmt::format("must be <= beta = {} (beta_low is the stricter threshold)", s.freeSurfaceBeta));
    };
    return k;
  }();
  return b;
}

const Block<InterfaceSpec>& interfaceBlock() {
  static const Block<InterfaceSpec> b{
      "interface",
      "",
      {registeredName("model", &InterfaceSpec::model, &InterfaceSpec::modelWhere, "interface model",
                      "the interface treatment: a registered model (docs/scene-reference.md lists them)"),
       passThrough("options", &InterfaceSpec::options, "the model's own options, checked by the model (below)")},
      nullptr};
  return b;
}

const Block<SolverSpec>& solverBlock() {
  using S = SolverSpec;
  static const Block<S> b{
      "solver",
      "",
      {nonEmpty("method", &S::method, "a Krylov method (e.g. CG, GMRES, BICGSTAB, direct)",
                "CG, GMRES, BICGSTAB (Belos) or direct (Eigen's sparse LU); checked when the solver is built",
                &S::methodWhere),
       nonEmpty("preconditioner", &S::preconditioner, "a preconditioner (e.g. none, muelu)",
                "none, jacobi, sgs, ilut, riluk, chebyshev (Ifpack2) or muelu; checked when the solver is built",
                &S::preconditionerWhere),
       number("tolerance", &S::tolerance, interval(0.0, true, 1.0, true, "-"),
              "relative residual ||b - A p|| / ||b|| the solve must reach"),
       integer("max_iterations", &S::maxIterations, atLeast(1), "Krylov iterations before the solve fails"),
       flag("warm_start", &S::warmStart, "start from the previous step's pressure"),
       integer("preconditioner_reuse", &S::preconditionerReuse, atLeast(1),
               "rebuild the preconditioner every k solves (the default is the fastest of the sweep in "
               "docs/performance.md)"),
       choice("on_failure", &S::onFailure, onFailureNames,
              "error: a solve that does not converge breaks the run; fallback: retry with fallback"),
       nonEmpty("fallback.method", &S::fallbackMethod, "a Krylov method", "the retry's method"),
       nonEmpty("fallback.preconditioner", &S::fallbackPreconditioner, "a preconditioner",
                "the retry's preconditioner"),
       passThrough("belos", &S::belos, "handed to the Belos solver as a Teuchos::ParameterList"),
       passThrough("preconditioner_params", &S::preconditionerParams, "handed to Ifpack2 or MueLu")},
      nullptr};
  return b;
}

const Block<TimeSpec>& timeBlock() {
  using T = TimeSpec;
  static const Block<T> b = [] {
    Block<T> k{"time", "", {}, nullptr};
    k.fields = {
        number("end", &T::end, positive("s"), "simulated end time"),
        number("courant", &T::courant, interval(0.0, true, 0.5, false, "-"), "alpha_dt of the time-step limits"),
        number("dt_max", &T::dtMax, orInfinity(positive("s")), "largest time step; .inf for no cap"),
        number("dt_min", &T::dtMin, positive("s"),
               "a step below it (and below dt_max) is a dt collapse and breaks the run"),
        integer("max_steps", &T::maxSteps, atLeast(1, true), "steps before the run stops; .inf for no limit"),
        number("pressure_acceleration", &T::pressureAccelerationLimit, interval(0.0, false, 10.0, false, "-"),
               "c in dt <= c sqrt(h / max|a_p|), a_p the last step's pressure acceleration; 0 = off"),
        number("max_displacement", &T::maxStepDisplacement, interval(0.0, false, 10.0, false, "d"),
               "a step that moves a fluid particle further is retaken with a shorter dt (at most 6 "
               "times); 0 = off"),
    };
    k.check = [](const T& t, BlockRead& r, IssueLog& log) {
      if (r.ok("dt_max") && r.ok("dt_min") && !(t.dtMin < t.dtMax))
        log.add(r.mark("dt_min"), r.path("dt_min"), fmt::format("{}", t.dtMin),
                fmt::format("must be below time.dt_max = {}", t.dtMax));
    };
    return k;
  }();
  return b;
}

const Block<GaugeSpec>& gaugeBlock() {
  static const Block<GaugeSpec> b{
      "gauge",
      "closed domains only: fixes the pressure constant",
      {choice("type", &GaugeSpec::type, gaugeNames,
              "point: the fluid particle nearest to point has pressure; mean: the volume-weighted mean "
              "fluid pressure is pressure"),
       optionalPoint("point", &GaugeSpec::point, "m", "where a point gauge holds the pressure",
                     "top centre of the fluids' bounding box"),
       number("pressure", &GaugeSpec::pressure, anyFinite("Pa"), "the gauge pressure")},
      nullptr};
  return b;
}

const Block<OutputSpec>& outputBlock() {
  static const Block<OutputSpec> b{
      "output",
      "",
      {number("every", &OutputSpec::every, nonNegative("s"),
              "simulated time between frames; 0 = the first and last frame only"),
       flag("vtu", &OutputSpec::vtu, "write VTU frames and the .pvd series (docs/output.md)"),
       number("progress_seconds", &OutputSpec::progressSeconds, nonNegative("s"),
              "wall time between progress lines on stderr; 0 = none"),
       number("checkpoint_every", &OutputSpec::checkpointEvery, nonNegative("s"),
              "simulated time between checkpoints (`fipsph resume`); 0 = none by simulated time"),
       number("checkpoint_wall_seconds", &OutputSpec::checkpointWallSeconds, nonNegative("s"),
              "wall time between checkpoints; 0 = none by wall time (a run also writes one when "
              "it ends or is interrupted)")},
      nullptr};
  return b;
}

const Block<ReferenceSpec>& referenceBlock() {
  using R = ReferenceSpec;
  static const Block<R> b = [] {
    Block<R> k{"reference", "", {}, nullptr};
    Field<R> width = defaultIs(
        number("column_width", &R::columnWidth, positive("m"),
               "the initial column width a, for martin_moyce (which requires it)"),
        "none");
    width.write = [](const R& r) { return r.columnWidth > 0.0 ? yamlReal(r.columnWidth) : std::string(); };
    Field<R> phase = defaultIs(
        text("phase", &R::phase,
             "the fluid (by name) that drop_ellipse measures as the drop and liquid_front and martin_moyce as "
             "the liquid"),
        "the densest fluid");
    phase.allowed = "the name of one of the fluids (checked when the reference is built)";
    phase.write = [](const R& r) { return r.phase.empty() ? std::string() : yamlQuote(r.phase); };
    Field<R> probe = field<R>("probe", "point", "m", "[x, y], two finite numbers, inside the domain",
        "optional pressure probe: adds the column probe_pressure to diagnostics.csv");
    probe.defaultText = "none";
    probe.read = [](MapNode& n, const std::string& key, R& r, FieldReadContext&) {
      if (!n.present(key)) return true;
      r.hasProbe = n.point(key, r.probe, "m");
      return r.hasProbe;
    };
    probe.write = [](const R& r) { return r.hasProbe ? yamlPoint(r.probe.x, r.probe.y) : std::string(); };
    Field<R> benchmark = choice("benchmark", &R::benchmark, benchmarkNames,
        "published target values the reference reports its errors against: hysing_1, Hysing et al. (2009) "
        "test case 1, for rising_bubble");
    benchmark.defaultText = "`none`";
    benchmark.write = [](const R& r) {
      return r.benchmark == R::Benchmark::None ? std::string() : nameOf(benchmarkNames(), r.benchmark);
    };
    k.fields = {
        registeredName("type", &R::type, &R::typeWhere, "reference",
                       "what the run's error is measured against: a registered reference (docs/scene-reference.md lists them)"),
        width,
        phase,
        probe,
        benchmark,
    };
    return k;
  }();
  return b;
}

const Block<GuardSpec>& guardBlock() {
  static const Block<GuardSpec> b{
      "guard",
      "",
      {number("max_volume_error", &GuardSpec::maxVolumeError, orInfinity(positive("-")),
              "max |n/n0 - 1| over non-surface fluid particles; .inf switches the check off"),
       integer("max_scattered", &GuardSpec::maxScattered, atLeast(0, true),
               "scattered fluid particles (same-phase neighbours fill < 0.2 of a lattice support, any phase); .inf for no limit"),
       number("max_energy_growth", &GuardSpec::maxEnergyGrowth, orInfinity(positive("-")),
              "(E - E0)/|E0| above which the run is broken (no scene has an energy source that "
              "multiplies its energy elevenfold; a blow-up does)")},
      nullptr};
  return b;
}

namespace {
std::vector<EffectDeclaration>& declaredEffects() {
  // The built-in effects, declared at the registry's first use (a registration at namespace
  // scope in a static library may be dropped by the linker), in the file's order: the parser,
  // the resolved scene and the docs table list them so. Their builders: core/effects/
  // effect_registry.cpp.
  static std::vector<EffectDeclaration> effects{
      declarationOf("gravity", gravityBlock()),
      declarationOf("viscosity", viscosityBlock()),
      declarationOf("central_force", centralForceBlock()),
      declarationOf("surface_tension", surfaceTensionBlock()),
  };
  return effects;
}
}  // namespace

void declareEffect(EffectDeclaration d) {
  if (!isIdentifier(d.key))
    throw std::logic_error("an effect's key must be a name of letters, digits and '_', not '" + d.key + "'");
  if (effectDeclaration(d.key) != nullptr) throw std::logic_error("effects." + d.key + " is already an effect");
  declaredEffects().push_back(std::move(d));
}

const std::vector<EffectDeclaration>& effectDeclarations() { return declaredEffects(); }

const EffectDeclaration* effectDeclaration(std::string_view key) {
  for (const EffectDeclaration& d : declaredEffects())
    if (d.key == key) return &d;
  return nullptr;
}

std::string_view effectKeyOf(const std::type_info& spec) {
  for (const EffectDeclaration& d : declaredEffects())
    if (*d.spec == spec) return d.key;
  return {};
}

}  // namespace fipsph::scene_detail

namespace fipsph {

std::vector<std::pair<std::string, std::string>> sceneFieldTables() {
  using namespace scene_detail;
  const std::string h = markdownHeader();
  std::string effects = h;
  for (const EffectDeclaration& d : effectDeclarations()) effects += d.markdownRows(d.key + ".");
  return {
      {"top level", h + markdownRows(topLevelBlock())},
      {"fluids[i]", h + markdownRows(fluidBlock())},
      {"initial_velocity", h + markdownRows(initialVelocityBlock())},
      {"walls[i]", h + markdownRows(wallBlock())},
      {"effects", effects},
      {"scheme", h + markdownRows(schemeBlock())},
      {"interface", h + markdownRows(interfaceBlock())},
      {"solver", h + markdownRows(solverBlock())},
      {"time", h + markdownRows(timeBlock())},
      {"gauge", h + markdownRows(gaugeBlock())},
      {"output", h + markdownRows(outputBlock())},
      {"reference", h + markdownRows(referenceBlock())},
      {"guard", h + markdownRows(guardBlock())},
  };
}

}  // namespace fipsph
