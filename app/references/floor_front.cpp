#include "app/references/floor_front.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fipsph {

FloorFront::FloorFront(double xWall, double yFloor, double xEnd, double d, const Kernel& kernel, double n0)
    : xWall_(xWall), ySample_(yFloor + 0.5 * d), step_(0.5 * d), n0_(n0), kernel_(kernel) {
  if (!(d > 0.0) || !(xEnd > xWall) || !std::isfinite(xEnd - xWall) || !(n0 > 0.0))
    throw std::invalid_argument(
        fmt::format("FloorFront: points every {} m from x = {} to {} m, n0 = {}", 0.5 * d, xWall, xEnd, n0));
  points_ = static_cast<std::size_t>(std::ceil((xEnd - xWall) / step_)) + 1;
  sums_.assign(2 * points_, 0.0);
}

std::span<double> FloorFront::kernelSums(const Particles& P, Index count, std::uint8_t phase) {
  std::fill(sums_.begin(), sums_.end(), 0.0);
  const double rs = kernel_.supportRadius();
  for (Index i = 0; i < count; ++i) {
    const bool liquid = P.kind[i] == Kind::Fluid && P.phase[i] == phase;
    if (!liquid && P.kind[i] == Kind::Fluid) continue;  // another fluid (air): neither
    const double dy = P.y[i] - ySample_;
    if (std::abs(dy) >= rs) continue;
    double* s = sums_.data() + (liquid ? 0 : points_);
    // the points within the support: |x_k - x_i| < rs
    const double first = std::ceil((P.x[i] - rs - xWall_) / step_), last = std::floor((P.x[i] + rs - xWall_) / step_);
    const auto k0 = static_cast<std::ptrdiff_t>(std::max(0.0, first));
    const auto k1 = static_cast<std::ptrdiff_t>(std::min(static_cast<double>(points_) - 1.0, last));
    for (std::ptrdiff_t k = k0; k <= k1; ++k) {
      const double dx = P.x[i] - (xWall_ + static_cast<double>(k) * step_);
      s[k] += P.V[i] * kernel_.w(std::sqrt(dx * dx + dy * dy));
    }
  }
  return sums_;
}

double FloorFront::front() const {
  double previous = 1.0;  // C behind the wall: the front cannot stand behind it
  for (std::size_t k = 0; k < points_; ++k) {
    const double open = n0_ - sums_[points_ + k];  // the kernel's support not taken by walls
    const double c = open > 0.0 ? sums_[k] / open : 0.0;
    if (c < 0.5) {
      const double x = xWall_ + static_cast<double>(k) * step_;
      return k == 0 ? xWall_ : x - step_ * (0.5 - c) / (previous - c);
    }
    previous = c;
  }
  return xWall_ + static_cast<double>(points_ - 1) * step_;
}

}  // namespace fipsph
