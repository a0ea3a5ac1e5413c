// Region membership and bounds.
//
// Rectangles are half-open (min <= x < max) and circles open (|x - c| < r), so that regions
// sharing an edge (water below y = 0.5, air above it; an annulus cut from a disc) tile the
// lattice exactly: no lattice point is in both and none is lost between them. An expression
// region is cut to its bounds the same half-open way, so `{expression: "1", bounds: B}` is the
// rectangle B.
#include <algorithm>

#include "core/scene/scene.hpp"

namespace fipsph {

bool Region::contains(double x, double y) const {
  switch (shape) {
    case Shape::Rectangle:
      return x >= min.x && x < max.x && y >= min.y && y < max.y;
    case Shape::Circle: {
      const double dx = x - center.x;
      const double dy = y - center.y;
      return dx * dx + dy * dy < radius * radius;
    }
    case Shape::Union:
      return std::any_of(parts.begin(), parts.end(),
                         [&](const Region& r) { return r.contains(x, y); });
    case Shape::Difference:
      if (parts.empty() || !parts.front().contains(x, y)) return false;
      return std::none_of(parts.begin() + 1, parts.end(),
                          [&](const Region& r) { return r.contains(x, y); });
    case Shape::Expression:
      // Evaluated only inside the bounds; the scene checks evaluate it at every lattice point
      // there, so a NaN is a scene error before it can surprise particle generation.
      return x >= min.x && x < max.x && y >= min.y && y < max.y && expression.finite(x, y) != 0.0;
  }
  return false;
}

void Region::bounds(Point& lo, Point& hi) const {
  switch (shape) {
    case Shape::Rectangle:
    case Shape::Expression:
      lo = min;
      hi = max;
      return;
    case Shape::Circle:
      lo = {center.x - radius, center.y - radius};
      hi = {center.x + radius, center.y + radius};
      return;
    case Shape::Union: {
      bool first = true;
      for (const Region& r : parts) {
        Point l, h;
        r.bounds(l, h);
        if (first) {
          lo = l;
          hi = h;
          first = false;
        } else {
          lo = {std::min(lo.x, l.x), std::min(lo.y, l.y)};
          hi = {std::max(hi.x, h.x), std::max(hi.y, h.y)};
        }
      }
      if (first) lo = hi = Point{};
      return;
    }
    case Shape::Difference:
      // Cutting can only shrink the first part; its box is a (not always tight) bound.
      if (parts.empty()) lo = hi = Point{};
      else parts.front().bounds(lo, hi);
      return;
  }
}

}  // namespace fipsph
