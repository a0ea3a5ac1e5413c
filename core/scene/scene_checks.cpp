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
class NonFiniteReport {
 public:
  NonFiniteReport(IssueLog& log, const SceneMarks& marks) : log_(log), marks_(marks) {}

  void add(const std::string& field, const std::string& text, double value, Point at,
           const char* requirement, const YAML::Mark& fallback) {
    if (!reported_.insert(field).second) return;
    const auto mark = marks_.expressions.find(field);
    log_.add(mark != marks_.expressions.end() ? mark->second : fallback, field,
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

// Bytes a run needs per particle, measured: the dam break at 86,018 particles peaks at 343 MiB
// resident (4.2 KB a particle with the neighbour lists, the PPE matrix and the preconditioner);
// 4 KiB is the estimate, so a scene is refused only when even that cannot fit.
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

void resolveAndCheckLattice(Scene& scene, const SceneMarks& marks, IssueLog& log) {
  if (!marks.dOk) return;
  const double d = scene.d;

  // Defaults: one lattice point half a spacing inside the first tank's corner.
  if (!marks.originGiven) {
    const Point corner = scene.walls.empty() || !marks.wallsOk ? Point{} : scene.walls.front().min;
    scene.latticeOrigin = {corner.x + 0.5 * d, corner.y + 0.5 * d};
  } else if (!marks.originOk) {
    return;
  }

  const std::size_t nf = scene.fluids.size();
  std::vector<Point> lo(nf), hi(nf);
  bool allFluidsOk = marks.fluidOk.size() == nf;
  for (std::size_t f = 0; f < nf; ++f) {
    if (f < marks.fluidOk.size() && marks.fluidOk[f]) scene.fluids[f].region.bounds(lo[f], hi[f]);
    else allFluidsOk = false;
  }
  const double hOverD = marks.hOverDOk ? scene.scheme.hOverD : 1.2;

  if (!marks.domainGiven) {
    if (!allFluidsOk || !marks.wallsOk || nf == 0) return;
    Point blo, bhi;
    bool first = true;
    for (std::size_t f = 0; f < nf; ++f) growBox(blo, bhi, lo[f], hi[f], first);
    for (const WallSpec& w : scene.walls) {
      Point l, h;
      wallParticleBounds(w, d, hOverD, l, h);
      growBox(blo, bhi, l, h, first);
    }
    const double mx = 0.1 * (bhi.x - blo.x);
    const double my = 0.1 * (bhi.y - blo.y);
    scene.domainMin = {blo.x - mx, blo.y - my};
    scene.domainMax = {bhi.x + mx, bhi.y + my};
  }
  if (allFluidsOk && marks.wallsOk && !fitsInMemory(scene, lo, hi, hOverD, marks, log)) return;
  const bool domainOk = !marks.domainGiven || marks.domainOk;
  const std::string domainText = fmt::format("domain {} .. {}", pt(scene.domainMin), pt(scene.domainMax));

  // Wall particles sit at box.min + ((i + 1/2) d, (j + 1/2) d): the box must span whole
  // spacings, or the wall lattice would not meet the fluid lattice (same tolerance as
  // particle generation).
  if (marks.wallsOk)
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      const WallSpec& wall = scene.walls[w];
      for (const auto& [length, what] : {std::pair{wall.max.x - wall.min.x, "width"},
                                         std::pair{wall.max.y - wall.min.y, "height"}}) {
        const double q = length / d;
        if (std::abs(q - std::round(q)) > 1e-6 * std::max(1.0, q) || std::round(q) < 1.0)
          log.add(marks.wall[w], fmt::format("walls[{}].box", w), "",
                  fmt::format("its {} {:.6g} m is {:.6g} d (d = {:.6g} m): must be a whole number "
                              "of particle spacings, so that the wall lattice meets the fluid "
                              "lattice without gaps",
                              what, length, q, d),
                  {"resolution"});
      }
    }

  if (domainOk && marks.domainGiven && marks.wallsOk) {
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
      Point l, h;
      wallParticleBounds(scene.walls[w], d, hOverD, l, h);
      if (!insideBox(scene.domainMin, scene.domainMax, l.x, l.y) ||
          !insideBox(scene.domainMin, scene.domainMax, h.x, h.y))
        log.add(marks.wall[w], fmt::format("walls[{}]", w), "",
                fmt::format("its particles span {} .. {} ({} layers at d = {:.6g} m), outside "
                            "the {}: enlarge the domain",
                            pt(l), pt(h), resolvedWallLayers(scene.walls[w], hOverD), d,
                            domainText),
                {"domain", "resolution"});
    }
  }
  if (domainOk && marks.probeGiven && scene.reference.hasProbe &&
      !insideBox(scene.domainMin, scene.domainMax, scene.reference.probe.x, scene.reference.probe.y))
    log.add(marks.probe, "reference.probe", pt(scene.reference.probe),
            "must lie inside the " + domainText, {"domain"});

  const Point o = scene.latticeOrigin;
  NonFiniteReport nonFinite(log, marks);
  std::vector<bool> broken(nf, false);  // an expression region that is not finite somewhere
  const InitialVelocitySpec* velocity =
      scene.initialVelocity.type == InitialVelocitySpec::Type::Expression ? &scene.initialVelocity
                                                                          : nullptr;
  const std::string latticeText =
      fmt::format("lattice origin {} + (i d, j d), d = {:.6g} m", pt(o), d);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!marks.fluidOk[f]) continue;
    const std::string field = fmt::format("fluids[{}].region", f);
    const YAML::Mark mark = marks.fluidRegion[f];
    const long long i0 = static_cast<long long>(std::floor((lo[f].x - o.x) / d));
    const long long i1 = static_cast<long long>(std::ceil((hi[f].x - o.x) / d));
    const long long j0 = static_cast<long long>(std::floor((lo[f].y - o.y) / d));
    const long long j1 = static_cast<long long>(std::ceil((hi[f].y - o.y) / d));
    const double count = double(i1 - i0 + 1) * double(j1 - j0 + 1);
    if (!(count <= kMaxLatticePoints)) {
      log.add(mark, field, "",
              fmt::format("its bounding box {} .. {} holds {:.3g} lattice points at d = {:.6g} m, "
                          "more than the {:.0e} allowed per fluid: check 'resolution'",
                          pt(lo[f]), pt(hi[f]), count, d, kMaxLatticePoints));
      continue;
    }
    long long inside = 0;
    std::optional<Point> outsideWalls, outsideDomain;
    std::vector<std::optional<Point>> overlap(nf);
    // Membership of fluid g at a point; an expression region that is not finite there is
    // reported (once) and its fluid left out of the remaining checks.
    auto contains = [&](std::size_t g, double x, double y) {
      if (broken[g]) return false;
      try {
        return scene.fluids[g].region.contains(x, y);
      } catch (const ExpressionValueError& e) {
        nonFinite.add(e,
                      "must be finite at every lattice point inside its bounds (guard it, e.g. "
                      "sqrt(abs(x)), or narrow the bounds)",
                      marks.fluidRegion[g]);
        broken[g] = true;
        return false;
      }
    };
    for (long long j = j0; j <= j1 && !broken[f]; ++j) {
      const double y = o.y + double(j) * d;
      for (long long i = i0; i <= i1 && !broken[f]; ++i) {
        const double x = o.x + double(i) * d;
        if (!contains(f, x, y)) continue;
        ++inside;
        if (!outsideWalls && marks.wallsOk && !scene.walls.empty() &&
            std::none_of(scene.walls.begin(), scene.walls.end(),
                         [&](const WallSpec& w) { return insideTank(w, x, y); }))
          outsideWalls = Point{x, y};
        if (!outsideDomain && domainOk && !insideBox(scene.domainMin, scene.domainMax, x, y))
          outsideDomain = Point{x, y};
        for (std::size_t g = f + 1; g < nf; ++g)
          if (!overlap[g] && marks.fluidOk[g] && insideBox(lo[g], hi[g], x, y) && contains(g, x, y))
            overlap[g] = Point{x, y};
        // The initial velocity is evaluated at exactly these points (one per fluid particle).
        if (velocity)
          for (const Expression* e : {&velocity->u, &velocity->v}) {
            if (e->empty()) continue;  // did not compile: reported already
            const double value = (*e)(x, y);
            if (!std::isfinite(value))
              nonFinite.add(e->name(), e->text(), value, {x, y},
                            "must be a finite velocity [m/s] at every fluid particle", marks.root);
          }
      }
    }
    if (broken[f]) continue;
    if (inside == 0)
      log.add(mark, field, "",
              fmt::format("fluid {} has no particles: its region (box {} .. {}) contains no "
                          "point of the {}; enlarge the region or refine 'resolution'",
                          fluidLabel(scene, f), pt(lo[f]), pt(hi[f]), latticeText));
    if (outsideWalls)
      log.add(mark, field, "",
              fmt::format("fluid {} has lattice point {} outside the inner faces of the walls "
                          "({}): fluid must start inside the tank",
                          fluidLabel(scene, f), pt(*outsideWalls),
                          describeTank(scene.walls.front())),
              {"walls", "lattice"});
    if (outsideDomain)
      log.add(mark, field, "",
              fmt::format("fluid {} has lattice point {} outside the {}", fluidLabel(scene, f),
                          pt(*outsideDomain), domainText),
              {"domain", "lattice"});
    for (std::size_t g = f + 1; g < nf; ++g)
      if (overlap[g])
        log.add(marks.fluidRegion[g], fmt::format("fluids[{}].region", g), "",
                fmt::format("fluid {} overlaps fluid {}: lattice point {} is inside both "
                            "regions; regions must not overlap (cut one out of the other with "
                            "difference: [...])",
                            fluidLabel(scene, g), fluidLabel(scene, f), pt(*overlap[g])),
                {fmt::format("fluids[{}].region", f), "lattice"});
  }
}

}  // namespace fipsph::scene_detail
