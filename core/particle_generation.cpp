#include "core/particle_generation.hpp"

#include "core/scene/stream_function_map.hpp"

#include <unordered_map>
#include <vector>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace fipsph {

namespace {

// Index of the fluid whose region holds (x, y), or -1. An expression region that is not finite
// at the point throws ExpressionValueError (the scene checks report it before this runs).
int fluidAt(const Scene& scene, double x, double y) {
  for (std::size_t f = 0; f < scene.fluids.size(); ++f)
    if (scene.fluids[f].region.contains(x, y)) return static_cast<int>(f);
  return -1;
}

// Number of lattice spacings in a length, insisting that it is whole.
int wholeSpacings(double length, double d, const std::string& field) {
  const double q = length / d;
  const double r = std::round(q);
  if (std::abs(q - r) > 1e-6 * std::max(1.0, q) || r < 1.0)
    throw std::invalid_argument(fmt::format(
        "{} = {:.6g} m is {:.6g} d (d = {:.6g} m): must be a whole number of particle spacings, "
        "so that the wall lattice meets the fluid lattice without gaps",
        field, length, q, d));
  return static_cast<int>(r);
}

void addWalls(const Scene& scene, std::size_t w, double supportRadius, Particles& P,
              GlobalId& nextId) {
  const WallSpec& wall = scene.walls[w];
  const double d = scene.d;
  const std::string field = fmt::format("walls[{}].box", w);
  const int nx = wholeSpacings(wall.max.x - wall.min.x, d, field + " width");
  const int ny = wholeSpacings(wall.max.y - wall.min.y, d, field + " height");
  const int layers = wall.layers > 0 ? wall.layers : static_cast<int>(std::ceil(supportRadius / d - 1e-9));
  // Phase of a wall particle: the fluid at the nearest interior lattice point, else the densest.
  int densest = 0;
  for (std::size_t f = 1; f < scene.fluids.size(); ++f)
    if (scene.fluids[f].density > scene.fluids[densest].density) densest = static_cast<int>(f);
  // Lattice columns i (x = min.x + (i + 1/2) d) and rows j; the interior is 0..nx-1, 0..ny-1.
  const int i0 = wall.left ? -layers : 0, i1 = wall.right ? nx + layers - 1 : nx - 1;
  const int j0 = wall.bottom ? -layers : 0, j1 = wall.top ? ny + layers - 1 : ny - 1;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int outX = i < 0 ? -i : (i >= nx ? i - nx + 1 : 0);  // layers outside in x
      const int outY = j < 0 ? -j : (j >= ny ? j - ny + 1 : 0);
      const int layer = std::max(outX, outY);
      if (layer == 0) continue;  // inside the tank
      const double x = wall.min.x + (i + 0.5) * d, y = wall.min.y + (j + 0.5) * d;
      const double xi = wall.min.x + (std::clamp(i, 0, nx - 1) + 0.5) * d;
      const double yi = wall.min.y + (std::clamp(j, 0, ny - 1) + 0.5) * d;
      int phase = fluidAt(scene, xi, yi);
      if (phase < 0) phase = densest;
      const double rho = scene.fluids[phase].density;
      P.add(x, y, 0.0, 0.0, rho * d * d, rho, static_cast<std::uint8_t>(phase),
            layer == 1 ? Kind::Wall : Kind::Dummy, nextId++);
    }
}

// Two particles closer than this [d] come from entries that overlap (the lattice puts every
// pair at least d apart; a wall's first layer sits d/2 outside its box).
constexpr double kOverlapDistance = 0.5;

// "fluids[1] (air)" or "walls[3]": the scene entry particle source s stands for (s < 0: fluid
// -s-1, else wall s).
std::string entryName(const Scene& scene, int s) {
  if (s < 0) {
    const auto f = static_cast<std::size_t>(-s - 1);
    return fmt::format("fluids[{}] ({})", f, scene.fluids[f].name);
  }
  return fmt::format("walls[{}]", s);
}

// Throws naming the two entries if two particles are closer than kOverlapDistance d: identical
// or overlapping walls, or a fluid region reaching into a wall's layers. Without this a scene
// with a wall listed twice runs on with doubled wall particles (a wrong volume, and neighbour
// lists that grow with the square of the copies). A hash of cells d/2 wide: linear in the
// particle count.
void refuseOverlaps(const Scene& scene, const Particles& P, const std::vector<int>& source) {
  const double cell = kOverlapDistance * scene.d, limit2 = cell * cell;
  const auto keyOf = [](long long cx, long long cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint64_t>(cy & 0xffffffffLL);
  };
  std::unordered_multimap<std::uint64_t, Index> cells;
  cells.reserve(static_cast<std::size_t>(P.size()));
  for (Index i = 0; i < P.size(); ++i) {
    const auto cx = static_cast<long long>(std::floor(P.x[i] / cell));
    const auto cy = static_cast<long long>(std::floor(P.y[i] / cell));
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto range = cells.equal_range(keyOf(cx + dx, cy + dy));
        for (auto it = range.first; it != range.second; ++it) {
          const Index j = it->second;
          const double rx = P.x[i] - P.x[j], ry = P.y[i] - P.y[j];
          if (rx * rx + ry * ry >= limit2) continue;
          const std::string a = entryName(scene, source[static_cast<std::size_t>(j)]);
          const std::string b = entryName(scene, source[static_cast<std::size_t>(i)]);
          throw std::invalid_argument(fmt::format(
              "{} and {} overlap: they put particles {:.3g} d apart at ({:.6g}, {:.6g}) m (the lattice keeps them d "
              "apart){}",
              a, b, std::sqrt(rx * rx + ry * ry) / scene.d, P.x[i], P.y[i],
              a == b ? "" : ": a wall listed twice, walls that cross, or a fluid region that reaches into a wall"));
        }
      }
    cells.emplace(keyOf(cx, cy), i);
  }
}

}  // namespace

void fluidBounds(const Scene& scene, Point& lo, Point& hi) {
  lo = {1e300, 1e300};
  hi = {-1e300, -1e300};
  for (const FluidSpec& f : scene.fluids) {
    Point a, b;
    f.region.bounds(a, b);
    lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
    hi = {std::max(hi.x, b.x), std::max(hi.y, b.y)};
  }
}

Particles generateParticles(const Scene& scene, double supportRadius) {
  const double d = scene.d;
  Particles P;
  GlobalId nextId = 0;
  // Fluid: lattice points origin + (i d, j d) inside the union of the fluids' bounding boxes
  // (an expression region's box is the `bounds` its scene gives).
  Point lo, hi;
  fluidBounds(scene, lo, hi);
  const Point o = scene.latticeOrigin;
  const auto iMin = static_cast<long long>(std::floor((lo.x - o.x) / d)) - 1;
  const auto iMax = static_cast<long long>(std::ceil((hi.x - o.x) / d)) + 1;
  const auto jMin = static_cast<long long>(std::floor((lo.y - o.y) / d)) - 1;
  const auto jMax = static_cast<long long>(std::ceil((hi.y - o.y) / d)) + 1;
  if ((iMax - iMin) * (jMax - jMin) > 400'000'000LL)
    throw std::invalid_argument(fmt::format(
        "resolution = {} m: the fluid regions span {} x {} lattice points, beyond 4e8", d,
        iMax - iMin, jMax - jMin));
  P.reserve(static_cast<std::size_t>(0.8 * static_cast<double>((iMax - iMin) * (jMax - jMin))));
  const InitialVelocitySpec& iv = scene.initialVelocity;
  for (long long j = jMin; j <= jMax; ++j)
    for (long long i = iMin; i <= iMax; ++i) {
      // The particle starts at its lattice point, carried by the stream function if the scene
      // gives one; its fluid and its velocity are those at the start.
      const Point start = carryAlongStreamFunction(scene.latticeStreamFunction, o.x + static_cast<double>(i) * d,
                                                   o.y + static_cast<double>(j) * d, d);
      const double x = start.x, y = start.y;
      const int f = fluidAt(scene, x, y);
      if (f < 0) continue;
      double u = 0.0, v = 0.0;
      if (iv.type == InitialVelocitySpec::Type::Uniform) {
        u = iv.value.x;
        v = iv.value.y;
      } else if (iv.type == InitialVelocitySpec::Type::Strain) {
        u = iv.rate * (x - iv.center.x);
        v = -iv.rate * (y - iv.center.y);
      } else if (iv.type == InitialVelocitySpec::Type::Expression) {
        u = iv.u.finite(x, y);  // [m/s]; throws ExpressionValueError (an invalid_argument)
        v = iv.v.finite(x, y);
      }
      const double rho = scene.fluids[f].density;
      P.add(x, y, u, v, rho * d * d, rho, static_cast<std::uint8_t>(f), Kind::Fluid, nextId++);
    }
  if (P.size() == 0)
    throw std::invalid_argument("fluids: no fluid region contains a lattice point: no particles");
  std::vector<int> source(static_cast<std::size_t>(P.size()));
  for (Index i = 0; i < P.size(); ++i) source[static_cast<std::size_t>(i)] = -1 - static_cast<int>(P.phase[i]);
  for (std::size_t w = 0; w < scene.walls.size(); ++w) {
    addWalls(scene, w, supportRadius, P, nextId);
    source.resize(static_cast<std::size_t>(P.size()), static_cast<int>(w));
  }
  refuseOverlaps(scene, P, source);
  return P;
}

double maxFluidDistance(const Particles& P, double cx, double cy) {
  double r = 0.0;
  for (Index i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::Fluid) r = std::max(r, std::hypot(P.x[i] - cx, P.y[i] - cy));
  return r;
}

}  // namespace fipsph
