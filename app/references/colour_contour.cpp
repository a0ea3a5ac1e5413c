#include "app/references/colour_contour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fipsph {

namespace {

// The crossing of the level 1/2 on the edge from node value a (at t = 0) to b (at t = 1).
double crossing(double a, double b) { return (0.5 - a) / (b - a); }

}  // namespace

ContourMeasure ColourContour::measure(const Particles& P, Index count, std::uint8_t phase,
                                      const Kernel& kernel, double d) {
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (Index i = 0; i < count; ++i) {
    if (P.kind[i] != Kind::Fluid || P.phase[i] != phase) continue;
    if (!std::isfinite(P.x[i]) || !std::isfinite(P.y[i])) continue;  // a broken state: not traced
    lo[0] = std::min(lo[0], P.x[i]);
    lo[1] = std::min(lo[1], P.y[i]);
    hi[0] = std::max(hi[0], P.x[i]);
    hi[1] = std::max(hi[1], P.y[i]);
  }
  if (lo[0] > hi[0]) return {};  // no particle of the phase
  // one support radius around the phase: the colour falls to 0 within it
  const double rs = kernel.supportRadius();
  // a grid of spacing d: the colour, smoothed over more than 2 d, is linear to round-off
  // across a cell (d / 2 reads the test shapes the same to 1e-4)
  g_ = d;
  const double w = hi[0] - lo[0] + 2.0 * rs, h = hi[1] - lo[1] + 2.0 * rs;
  while ((std::ceil(w / g_) + 1.0) * (std::ceil(h / g_) + 1.0) > static_cast<double>(kMaxNodes)) g_ *= 2.0;
  x0_ = lo[0] - rs;
  y0_ = lo[1] - rs;
  nx_ = static_cast<std::int64_t>(std::ceil(w / g_)) + 1;
  ny_ = static_cast<std::int64_t>(std::ceil(h / g_)) + 1;
  smoothColour(P, count, phase, kernel);

  // marching squares; each segment oriented with the inside (c > 1/2) on its left, so that the
  // sum of x dy - y dx over the segments is twice the area inside
  ContourMeasure m;
  double twiceArea = 0.0;
  const auto addSegment = [&](double ax, double ay, double bx, double by, double gx, double gy) {
    // inside on the left: the left normal (-(by - ay), bx - ax) points up the colour gradient
    if (-(by - ay) * gx + (bx - ax) * gy < 0.0) {
      std::swap(ax, bx);
      std::swap(ay, by);
    }
    m.perimeter += std::hypot(bx - ax, by - ay);
    twiceArea += (ax - x0_) * (by - y0_) - (bx - x0_) * (ay - y0_);
  };
  for (std::int64_t j = 0; j + 1 < ny_; ++j)
    for (std::int64_t i = 0; i + 1 < nx_; ++i) {
      // corners counter-clockwise from the lower left
      const double c0 = colour_[j * nx_ + i], c1 = colour_[j * nx_ + i + 1];
      const double c2 = colour_[(j + 1) * nx_ + i + 1], c3 = colour_[(j + 1) * nx_ + i];
      const int code = (c0 > 0.5) | (c1 > 0.5) << 1 | (c2 > 0.5) << 2 | (c3 > 0.5) << 3;
      if (code == 0 || code == 15) continue;
      const double x = x0_ + static_cast<double>(i) * g_, y = y0_ + static_cast<double>(j) * g_;
      // the crossings on the four edges: bottom (c0-c1), right (c1-c2), top (c3-c2), left (c0-c3)
      const double ex[4] = {x + g_ * crossing(c0, c1), x + g_, x + g_ * crossing(c3, c2), x};
      const double ey[4] = {y, y + g_ * crossing(c1, c2), y + g_, y + g_ * crossing(c0, c3)};
      const bool cut[4] = {(c0 > 0.5) != (c1 > 0.5), (c1 > 0.5) != (c2 > 0.5), (c3 > 0.5) != (c2 > 0.5),
                           (c0 > 0.5) != (c3 > 0.5)};
      const double gx = 0.5 * (c1 - c0 + c2 - c3) / g_, gy = 0.5 * (c3 - c0 + c2 - c1) / g_;
      if (code == 5 || code == 10) {
        // a saddle: the cell's mean decides whether the inside corners connect through the middle
        const bool joined = 0.25 * (c0 + c1 + c2 + c3) > 0.5;
        const bool pairBottomLeft = (code == 5) != joined;  // c0 alone: bottom with left
        // per segment, a gradient towards the corner it cuts off if that corner is inside, away
        // from it if not
        const double s0 = c0 > 0.5 ? 1.0 : -1.0;
        if (pairBottomLeft) {
          addSegment(ex[0], ey[0], ex[3], ey[3], -s0, -s0);  // cuts off corner 0
          addSegment(ex[1], ey[1], ex[2], ey[2], s0, s0);    // cuts off corner 2
        } else {
          addSegment(ex[0], ey[0], ex[1], ey[1], -s0, s0);   // cuts off corner 1
          addSegment(ex[2], ey[2], ex[3], ey[3], s0, -s0);   // cuts off corner 3
        }
        continue;
      }
      int e[2], n = 0;
      for (int k = 0; k < 4; ++k)
        if (cut[k]) e[n++] = k;
      addSegment(ex[e[0]], ey[e[0]], ex[e[1]], ey[e[1]], gx, gy);
    }
  m.area = 0.5 * twiceArea;
  return m;
}

void ColourContour::smoothColour(const Particles& P, Index count, std::uint8_t phase, const Kernel& kernel) {
  const double rs = kernel.supportRadius();
  // cells of one support radius over the grid, grown by one support radius: every particle
  // within reach of a node
  const double cx0 = x0_ - rs, cy0 = y0_ - rs;
  const auto ncx = static_cast<std::int64_t>(std::ceil((static_cast<double>(nx_ - 1) * g_ + 2.0 * rs) / rs)) + 1;
  const auto ncy = static_cast<std::int64_t>(std::ceil((static_cast<double>(ny_ - 1) * g_ + 2.0 * rs) / rs)) + 1;
  const auto cellOf = [&](Index i) -> std::int64_t {
    if (P.kind[i] != Kind::Fluid || !std::isfinite(P.x[i]) || !std::isfinite(P.y[i])) return -1;
    const auto a = static_cast<std::int64_t>(std::floor((P.x[i] - cx0) / rs));
    const auto b = static_cast<std::int64_t>(std::floor((P.y[i] - cy0) / rs));
    return a < 0 || b < 0 || a >= ncx || b >= ncy ? -1 : b * ncx + a;
  };
  cellStart_.assign(static_cast<std::size_t>(ncx * ncy + 1), 0);
  for (Index i = 0; i < count; ++i)
    if (const std::int64_t c = cellOf(i); c >= 0) ++cellStart_[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  cellParticles_.resize(static_cast<std::size_t>(cellStart_.back()));
  fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (Index i = 0; i < count; ++i)
    if (const std::int64_t c = cellOf(i); c >= 0) cellParticles_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(c)]++)] = i;
  colour_.assign(static_cast<std::size_t>(nx_ * ny_), 0.0);
  const double rs2 = rs * rs;
  for (std::int64_t j = 0; j < ny_; ++j)
    for (std::int64_t i = 0; i < nx_; ++i) {
      const double x = x0_ + static_cast<double>(i) * g_, y = y0_ + static_cast<double>(j) * g_;
      const auto a = static_cast<std::int64_t>(std::floor((x - cx0) / rs));
      const auto b = static_cast<std::int64_t>(std::floor((y - cy0) / rs));
      double num = 0.0, den = 0.0;
      for (std::int64_t cb = std::max<std::int64_t>(b - 1, 0); cb <= std::min(b + 1, ncy - 1); ++cb)
        for (std::int64_t ca = std::max<std::int64_t>(a - 1, 0); ca <= std::min(a + 1, ncx - 1); ++ca) {
          const std::size_t c = static_cast<std::size_t>(cb * ncx + ca);
          for (Index k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
            const Index p = cellParticles_[static_cast<std::size_t>(k)];
            const double dx = P.x[p] - x, dy = P.y[p] - y, r2 = dx * dx + dy * dy;
            if (r2 >= rs2) continue;
            const double wv = P.V[p] * kernel.w(std::sqrt(r2));
            den += wv;
            if (P.phase[p] == phase) num += wv;
          }
        }
      colour_[static_cast<std::size_t>(j * nx_ + i)] = den > 0.0 ? num / den : 0.0;
    }
}

}  // namespace fipsph
