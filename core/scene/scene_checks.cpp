// Whole-scene checks on the particle lattice (see scene_checks.hpp).
//
// Particles start on the lattice origin + (i d, j d); a fluid gets the lattice points its
// region contains (Region::contains). These checks walk exactly those points, so what they
// accept is what particle generation will produce.
#include "core/scene/scene_checks.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "core/scene/stream_function_map.hpp"

namespace fipsph::scene_detail {

namespace {

// More lattice points than this in one region's box is a typo in `resolution`, not a scene.
constexpr double kMaxLatticePoints = 4.0e7;

std::string pt(Point p) { return fmt::format("({:.6g}, {:.6g})", p.x, p.y); }

std::string fluidLabel(const Scene& s, std::size_t f) {
  return fmt::format("'{}' (fluids[{}])", s.fluids[f].name, f);
}

// Box of the wall particle centres: rows at (k + 1/2) d outside each listed inner face.
void wallParticleBounds(const WallSpec& w, double d, double hOverD, Point& lo, Point& hi) {
  const double reach = (resolvedWallLayers(w, hOverD) - 0.5) * d;
  lo = {w.min.x - (w.left ? reach : 0.0), w.min.y - (w.bottom ? reach : 0.0)};
  hi = {w.max.x + (w.right ? reach : 0.0), w.max.y + (w.top ? reach : 0.0)};
}

// Strictly inside the inner faces of the sides the wall has.
bool insideTank(const WallSpec& w, double x, double y) {
  if (w.left && !(x > w.min.x)) return false;
  if (w.right && !(x < w.max.x)) return false;
  if (w.bottom && !(y > w.min.y)) return false;
  if (w.top && !(y < w.max.y)) return false;
  return true;
}

std::string describeTank(const WallSpec& w) {
  std::vector<std::string> parts;
  if (w.left) parts.push_back(fmt::format("x > {:.6g}", w.min.x));
  if (w.right) parts.push_back(fmt::format("x < {:.6g}", w.max.x));
  if (w.bottom) parts.push_back(fmt::format("y > {:.6g}", w.min.y));
  if (w.top) parts.push_back(fmt::format("y < {:.6g}", w.max.y));
  return joinNames(parts);
}

bool insideBox(Point lo, Point hi, double x, double y) {
  return x >= lo.x && x <= hi.x && y >= lo.y && y <= hi.y;
}

void growBox(Point& lo, Point& hi, Point l, Point h, bool& first) {
  if (first) {
    lo = l;
    hi = h;
    first = false;
    return;
  }
  lo = {std::min(lo.x, l.x), std::min(lo.y, l.y)};
  hi = {std::max(hi.x, h.x), std::max(hi.y, h.y)};
}

// An expression that is not finite somewhere, reported once, at the field that holds it.
// Where the expression field `field` was written, else `fallback`.
const YAML::Mark& expressionMark(const SceneMarks& marks, const std::string& field, const YAML::Mark& fallback) {
  const auto mark = marks.expressions.find(field);
  return mark != marks.expressions.end() ? mark->second : fallback;
}

class NonFiniteReport {
 public:
  NonFiniteReport(IssueLog& log, const SceneMarks& marks) : log_(log), marks_(marks) {}

  void add(const std::string& field, const std::string& text, double value, Point at,
           const char* requirement, const YAML::Mark& fallback) {
    if (!reported_.insert(field).second) return;
    log_.add(expressionMark(marks_, field, fallback), field,
             "\"" + (text.size() > 60 ? text.substr(0, 57) + "..." : text) + "\"",
             fmt::format("evaluates to {} at x = {:.6g}, y = {:.6g}: {}",
                         std::isnan(value) ? std::string("nan") : fmt::format("{}", value), at.x,
                         at.y, requirement));
  }
  void add(const ExpressionValueError& e, const char* requirement, const YAML::Mark& fallback) {
    const auto& v = e.values();
    add(e.name(), e.text(), e.result(), {v.size() > 0 ? v[0] : 0.0, v.size() > 1 ? v[1] : 0.0},
        requirement, fallback);
  }

 private:
  IssueLog& log_;
  const SceneMarks& marks_;
  std::set<std::string> reported_;
};

// Bytes a run needs per particle, from a measured peak (docs/scene-reference.md, "Error
// messages", the limits table): a round estimate, so a scene is refused only when even that
// cannot fit.
constexpr double kBytesPerParticle = 4096.0;

// Memory available to a new process [bytes]: MemAvailable of /proc/meminfo; +inf if unknown.
double availableMemory() {
  std::ifstream in("/proc/meminfo");
  for (std::string key; in >> key;) {
    double kb = 0.0;
    std::string unit;
    in >> kb >> unit;
    if (key == "MemAvailable:") return kb * 1024.0;
  }
  return std::numeric_limits<double>::infinity();
}

// An upper estimate of the particle count (fluid bounding boxes and wall layers / d^2), checked
// against the memory available before any particle is generated, so that a resolution that
// cannot fit is an error naming `resolution`, not a bad_alloc minutes later.
bool fitsInMemory(const Scene& scene, const std::vector<Point>& lo, const std::vector<Point>& hi, double hOverD,
                  const SceneMarks& marks, IssueLog& log) {
  const double d = scene.d;
  double count = 0.0;
  for (std::size_t f = 0; f < lo.size(); ++f) count += (hi[f].x - lo[f].x) / d * ((hi[f].y - lo[f].y) / d);
  for (const WallSpec& w : scene.walls) {
    Point l, h;
    wallParticleBounds(w, d, hOverD, l, h);
    count += 2.0 * ((h.x - l.x) / d + (h.y - l.y) / d) * (2.0 * hOverD + 1.0);
  }
  if (!std::isfinite(count)) {
    log.add(marks.resolution, "resolution", fmt::format("{}", d),
            "gives a particle count that is not a finite number (the walls' layers, a few d thick, overflow at this "
            "spacing): the spacing must be small against the scene",
            {"resolution"});
    return false;
  }
  const double need = count * kBytesPerParticle, have = availableMemory();
  if (need <= have) return true;
  log.add(marks.resolution, "resolution", fmt::format("{}", d),
          fmt::format("gives up to {:.3g} particles (the fluid regions' bounding boxes and the walls / d^2), "
                      "about {:.3g} GiB at {} KiB a particle; {:.3g} GiB of memory is available: use a coarser "
                      "resolution or smaller regions",
                      count, need / 1073741824.0, kBytesPerParticle / 1024.0, have / 1073741824.0),
          {"resolution"});
  return false;
}

}  // namespace

int resolvedWallLayers(const WallSpec& wall, double hOverD) {
  if (wall.layers > 0) return wall.layers;
  // ceil(2 h / d), the rows the kernel support of a fluid particle at d/2 can reach; the
  // tolerance keeps h/d = 1.5 at 3 rows despite rounding.
  return static_cast<int>(std::ceil(2.0 * hOverD - 1e-9));
}

namespace {

// What the lattice checks of one scene share: the spacing, each fluid's region box and
// whether the other blocks read without errors.
struct LatticeView {
  LatticeView(Scene& s, const SceneMarks& m, IssueLog& l) : scene(s), marks(m), log(l), d(s.d) {}
  Scene& scene;
  const SceneMarks& marks;
  IssueLog& log;
  double d = 0.0;
  double hOverD = 1.2;
  std::vector<Point> lo, hi;  // each fluid's region box
  bool allFluidsOk = true;
  bool domainOk = true;
  std::string domainText;
};

// Defaults: one lattice point half a spacing inside the first tank's corner. False when the
// given origin did not read.
bool resolveLatticeOrigin(Scene& scene, const SceneMarks& marks) {
  if (!marks.originGiven) {
    const Point corner = scene.walls.empty() || !marks.wallsOk ? Point{} : scene.walls.front().min;
    scene.latticeOrigin = {corner.x + 0.5 * scene.d, corner.y + 0.5 * scene.d};
    return true;
  }
  return marks.originOk;
}

// Default domain: the fluids' and wall particles' box, grown by 10 % on each side. False when
// it cannot be derived (a fluid or the walls did not read, or there is no fluid).
bool resolveDomain(const LatticeView& v) {
  Scene& scene = v.scene;
  if (v.marks.domainGiven) return true;
  if (!v.allFluidsOk || !v.marks.wallsOk || scene.fluids.empty()) return false;
  Point blo, bhi;
  bool first = true;
  for (std::size_t f = 0; f < scene.fluids.size(); ++f) growBox(blo, bhi, v.lo[f], v.hi[f], first);
  for (const WallSpec& w : scene.walls) {
    Point l, h;
    wallParticleBounds(w, v.d, v.hOverD, l, h);
    growBox(blo, bhi, l, h, first);
  }
  const double mx = 0.1 * (bhi.x - blo.x);
  const double my = 0.1 * (bhi.y - blo.y);
  scene.domainMin = {blo.x - mx, blo.y - my};
  scene.domainMax = {bhi.x + mx, bhi.y + my};
  return true;
}

// Wall particles sit at box.min + ((i + 1/2) d, (j + 1/2) d): the box must span whole
// spacings, or the wall lattice would not meet the fluid lattice (same tolerance as particle
// generation).
void checkWallSpacing(const LatticeView& v) {
  const double d = v.d;
  for (std::size_t w = 0; w < v.scene.walls.size(); ++w) {
    const WallSpec& wall = v.scene.walls[w];
    for (const auto& [length, what] : {std::pair{wall.max.x - wall.min.x, "width"},
                                       std::pair{wall.max.y - wall.min.y, "height"}}) {
      const double q = length / d;
      if (std::abs(q - std::round(q)) > 1e-6 * std::max(1.0, q) || std::round(q) < 1.0)
        v.log.add(v.marks.wall[w], fmt::format("walls[{}].box", w), "",
                  fmt::format("its {} {:.6g} m is {:.6g} d (d = {:.6g} m): must be a whole number "
                              "of particle spacings, so that the wall lattice meets the fluid "
                              "lattice without gaps",
                              what, length, q, d),
                  {"resolution"});
    }
  }
}

void checkWallsInsideDomain(const LatticeView& v) {
  const Scene& scene = v.scene;
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    Point l, h;
    wallParticleBounds(scene.walls[w], v.d, v.hOverD, l, h);
    if (!insideBox(scene.domainMin, scene.domainMax, l.x, l.y) ||
        !insideBox(scene.domainMin, scene.domainMax, h.x, h.y))
      v.log.add(v.marks.wall[w], fmt::format("walls[{}]", w), "",
                fmt::format("its particles span {} .. {} ({} layers at d = {:.6g} m), outside "
                            "the {}: enlarge the domain",
                            pt(l), pt(h), resolvedWallLayers(scene.walls[w], v.hOverD), v.d, v.domainText),
                {"domain", "resolution"});
  }
}

// Walks the lattice points of each fluid's region once: every fluid has particles, inside
// the walls and the domain, no two fluids share a point, and every expression (region,
// initial velocity) is finite where it is evaluated.
class FluidLatticeWalk {
 public:
  explicit FluidLatticeWalk(const LatticeView& v)
      : v_(v), scene_(v.scene), nonFinite_(v.log, v.marks), broken_(v.scene.fluids.size(), false) {
    velocity_ = scene_.initialVelocity.type == InitialVelocitySpec::Type::Expression ? &scene_.initialVelocity
                                                                                   : nullptr;
  }

  void check(std::size_t f) {
    const double d = v_.d;
    const Point o = scene_.latticeOrigin;
    const std::size_t nf = scene_.fluids.size();
    const std::string field = fmt::format("fluids[{}].region", f);
    const YAML::Mark mark = v_.marks.fluidRegion[f];
    const Point lo = v_.lo[f], hi = v_.hi[f];
    const long long i0 = static_cast<long long>(std::floor((lo.x - o.x) / d));
    const long long i1 = static_cast<long long>(std::ceil((hi.x - o.x) / d));
    const long long j0 = static_cast<long long>(std::floor((lo.y - o.y) / d));
    const long long j1 = static_cast<long long>(std::ceil((hi.y - o.y) / d));
    const double count = double(i1 - i0 + 1) * double(j1 - j0 + 1);
    if (!(count <= kMaxLatticePoints)) {
      v_.log.add(mark, field, "",
                 fmt::format("its bounding box {} .. {} holds {:.3g} lattice points at d = {:.6g} m, "
                             "more than the {:.0e} allowed per fluid: check 'resolution'",
                             pt(lo), pt(hi), count, d, kMaxLatticePoints));
      return;
    }
    found_ = Found{};
    found_.overlap.assign(nf, std::nullopt);
    for (long long j = j0; j <= j1 && !broken_[f] && !streamFunctionBroken_; ++j)
      for (long long i = i0; i <= i1 && !broken_[f] && !streamFunctionBroken_; ++i)
        visit(f, o.x + double(i) * d, o.y + double(j) * d);
    if (!broken_[f] && !streamFunctionBroken_) report(f, field, mark);
  }

 private:
  struct Found {
    long long inside = 0;
    std::optional<Point> outsideWalls, outsideDomain;
    std::vector<std::optional<Point>> overlap;  // a point also inside fluid g > f
    // a lattice point of fluid f that the stream function carries out of every fluid region,
    // and where it lands
    std::optional<Point> lostFrom, lostTo;
  };

  // Membership of fluid g at a point; an expression region that is not finite there is
  // reported (once) and its fluid left out of the remaining checks.
  bool contains(std::size_t g, double x, double y) {
    if (broken_[g]) return false;
    try {
      return scene_.fluids[g].region.contains(x, y);
    } catch (const ExpressionValueError& e) {
      nonFinite_.add(e,
                     "must be finite at every lattice point inside its bounds (guard it, e.g. "
                     "sqrt(abs(x)), or narrow the bounds)",
                     v_.marks.fluidRegion[g]);
      broken_[g] = true;
      return false;
    }
  }

  // A lattice point (x, y), carried by lattice.stream_function where the scene gives one: the
  // particle's start, where its fluid, the walls and the initial velocity are evaluated.
  void visit(std::size_t f, double latticeX, double latticeY) {
    Point q;
    try {
      q = carryAlongStreamFunction(scene_.latticeStreamFunction, latticeX, latticeY, v_.d);
    } catch (const ExpressionValueError& e) {
      nonFinite_.add(e, "must be finite along the path of every fluid lattice point (and 1e-4 d around it)",
                     v_.marks.root);
      streamFunctionBroken_ = true;
      return;
    }
    const double x = q.x, y = q.y;
    // A stream function must not carry fluid out of the regions: the particle would be dropped
    // and the fluid would lose volume without a word.
    if (!scene_.latticeStreamFunction.empty() && !found_.lostFrom && contains(f, latticeX, latticeY)) {
      bool held = false;
      for (std::size_t g = 0; g < scene_.fluids.size() && !held; ++g)
        held = insideBox(v_.lo[g], v_.hi[g], x, y) && contains(g, x, y);
      if (!held) {
        found_.lostFrom = Point{latticeX, latticeY};
        found_.lostTo = q;
      }
    }
    if (!contains(f, x, y)) return;
    ++found_.inside;
    const SceneMarks& marks = v_.marks;
    if (!found_.outsideWalls && marks.wallsOk && !scene_.walls.empty() &&
        std::none_of(scene_.walls.begin(), scene_.walls.end(),
                     [&](const WallSpec& w) { return insideTank(w, x, y); }))
      found_.outsideWalls = Point{x, y};
    if (!found_.outsideDomain && v_.domainOk && !insideBox(scene_.domainMin, scene_.domainMax, x, y))
      found_.outsideDomain = Point{x, y};
    for (std::size_t g = f + 1; g < scene_.fluids.size(); ++g)
      if (!found_.overlap[g] && marks.fluidOk[g] && insideBox(v_.lo[g], v_.hi[g], x, y) && contains(g, x, y))
        found_.overlap[g] = Point{x, y};
    // The initial velocity is evaluated at exactly these points (one per fluid particle).
    if (velocity_)
      for (const Expression* e : {&velocity_->u, &velocity_->v}) {
        if (e->empty()) continue;  // did not compile: reported already
        const double value = (*e)(x, y);
        if (!std::isfinite(value))
          nonFinite_.add(e->name(), e->text(), value, {x, y}, "must be a finite velocity [m/s] at every fluid particle",
                         marks.root);
      }
  }

  void report(std::size_t f, const std::string& field, const YAML::Mark& mark) {
    IssueLog& log = v_.log;
    if (found_.inside == 0)
      log.add(mark, field, "",
              fmt::format("fluid {} has no particles: its region (box {} .. {}) contains no "
                          "point of the {}; enlarge the region or refine 'resolution'",
                          fluidLabel(scene_, f), pt(v_.lo[f]), pt(v_.hi[f]),
                          fmt::format("lattice origin {} + (i d, j d), d = {:.6g} m", pt(scene_.latticeOrigin), v_.d)));
    if (found_.outsideWalls)
      log.add(mark, field, "",
              fmt::format("fluid {} has lattice point {} outside the inner faces of the walls "
                          "({}): fluid must start inside the tank",
                          fluidLabel(scene_, f), pt(*found_.outsideWalls), describeTank(scene_.walls.front())),
              {"walls", "lattice"});
    if (found_.outsideDomain)
      log.add(mark, field, "",
              fmt::format("fluid {} has lattice point {} outside the {}", fluidLabel(scene_, f),
                          pt(*found_.outsideDomain), v_.domainText),
              {"domain", "lattice"});
    if (found_.lostFrom)
      log.add(expressionMark(v_.marks, "lattice.stream_function", v_.marks.root), "lattice.stream_function", "\"" + scene_.latticeStreamFunction.text() + "\"",
              fmt::format("carries lattice point {} of fluid {} to {}, which no fluid region holds: the flow "
                          "must keep the fluid inside the regions (make psi constant along their outer boundary, "
                          "e.g. zero on the tank's walls)",
                          pt(*found_.lostFrom), fluidLabel(scene_, f), pt(*found_.lostTo)),
              {field});
    for (std::size_t g = f + 1; g < scene_.fluids.size(); ++g)
      if (found_.overlap[g])
        log.add(v_.marks.fluidRegion[g], fmt::format("fluids[{}].region", g), "",
                fmt::format("fluid {} overlaps fluid {}: lattice point {} is inside both "
                            "regions; regions must not overlap (cut one out of the other with "
                            "difference: [...])",
                            fluidLabel(scene_, g), fluidLabel(scene_, f), pt(*found_.overlap[g])),
                {fmt::format("fluids[{}].region", f), "lattice"});
  }

  const LatticeView& v_;
  const Scene& scene_;
  NonFiniteReport nonFinite_;
  std::vector<bool> broken_;  // an expression region that is not finite somewhere
  bool streamFunctionBroken_ = false;
  const InitialVelocitySpec* velocity_ = nullptr;
  Found found_;
};

}  // namespace

void resolveAndCheckLattice(Scene& scene, const SceneMarks& marks, IssueLog& log) {
  if (!marks.dOk) return;
  if (!resolveLatticeOrigin(scene, marks)) return;

  LatticeView v(scene, marks, log);
  const std::size_t nf = scene.fluids.size();
  v.lo.resize(nf);
  v.hi.resize(nf);
  v.allFluidsOk = marks.fluidOk.size() == nf;
  for (std::size_t f = 0; f < nf; ++f) {
    if (f < marks.fluidOk.size() && marks.fluidOk[f]) scene.fluids[f].region.bounds(v.lo[f], v.hi[f]);
    else v.allFluidsOk = false;
  }
  v.hOverD = marks.hOverDOk ? scene.scheme.hOverD : 1.2;

  if (!resolveDomain(v)) return;
  if (v.allFluidsOk && marks.wallsOk && !fitsInMemory(scene, v.lo, v.hi, v.hOverD, marks, log)) return;
  v.domainOk = !marks.domainGiven || marks.domainOk;
  v.domainText = fmt::format("domain {} .. {}", pt(scene.domainMin), pt(scene.domainMax));

  if (marks.wallsOk) checkWallSpacing(v);
  if (v.domainOk && marks.domainGiven && marks.wallsOk) checkWallsInsideDomain(v);
  if (v.domainOk && marks.probeGiven && scene.reference.hasProbe &&
      !insideBox(scene.domainMin, scene.domainMax, scene.reference.probe.x, scene.reference.probe.y))
    log.add(marks.probe, "reference.probe", pt(scene.reference.probe), "must lie inside the " + v.domainText,
            {"domain"});

  FluidLatticeWalk walk(v);
  for (std::size_t f = 0; f < nf; ++f)
    if (marks.fluidOk[f]) walk.check(f);
}

}  // namespace fipsph::scene_detail
