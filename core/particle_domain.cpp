#include "core/particle_domain.hpp"

#include <algorithm>

namespace fipsph {

double ParticleDomain::max(double v) const {
  const std::span<const double> all = allGather(std::span<const double>(&v, 1));
  return *std::max_element(all.begin(), all.end());
}

double ParticleDomain::sum(double v) const {
  double s = 0.0;
  for (double x : allGather(std::span<const double>(&v, 1))) s += x;
  return s;
}

std::int64_t ParticleDomain::sum(std::int64_t v) const {
  const double d = static_cast<double>(v);  // exact below 2^53
  std::int64_t s = 0;
  for (double x : allGather(std::span<const double>(&d, 1))) s += static_cast<std::int64_t>(x);
  return s;
}

void ParticleDomain::sum(std::span<double> values) const {
  const std::span<const double> all = allGather(values);
  const std::size_t n = values.size();
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0;
    for (std::size_t r = 0; r * n < all.size(); ++r) s += all[r * n + k];
    values[k] = s;
  }
}

void ParticleDomain::max(std::span<double> values) const {
  const std::span<const double> all = allGather(values);
  const std::size_t n = values.size();
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t r = 0; r * n < all.size(); ++r) values[k] = std::max(values[k], all[r * n + k]);
}

bool ParticleDomain::any(bool v) const { return max(v ? 1.0 : 0.0) > 0.0; }

std::int64_t ParticleDomain::exclusiveSum(std::int64_t v) const {
  const double d = static_cast<double>(v);
  const std::span<const double> all = allGather(std::span<const double>(&d, 1));
  std::int64_t s = 0;
  for (int r = 0; r < rank(); ++r) s += static_cast<std::int64_t>(all[static_cast<std::size_t>(r)]);
  return s;
}

}  // namespace fipsph
