#include "solvers/pressure_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fipsph {

namespace {

void checkShape(const PressureSystem& s) {
  if (s.numRows < 0 || s.rowPtr.size() != static_cast<std::size_t>(s.numRows) + 1)
    throw std::invalid_argument(fmt::format(
        "PressureSystem.rowPtr: size {} for numRows = {}; expected numRows + 1", s.rowPtr.size(),
        s.numRows));
  const auto nnz = static_cast<std::size_t>(s.rowPtr.back());
  if (s.col.size() != nnz || s.val.size() != nnz)
    throw std::invalid_argument(fmt::format(
        "PressureSystem.col/val: sizes {}/{} but rowPtr.back() = {}; they must be equal",
        s.col.size(), s.val.size(), nnz));
}

}  // namespace

double asymmetry(const PressureSystem& s) {
  checkShape(s);
  double maxEntry = 0.0;
  double maxDiff = 0.0;
  for (std::int32_t i = 0; i < s.numRows; ++i) {
    for (std::int64_t k = s.rowPtr[i]; k < s.rowPtr[i + 1]; ++k) {
      const std::int32_t j = s.col[k];
      maxEntry = std::max(maxEntry, std::abs(s.val[k]));
      // A_ji by binary search in row j (columns are sorted); absent means 0.
      const auto first = s.col.begin() + s.rowPtr[j];
      const auto last = s.col.begin() + s.rowPtr[j + 1];
      const auto it = std::lower_bound(first, last, i);
      const double aji = (it != last && *it == i) ? s.val[it - s.col.begin()] : 0.0;
      maxDiff = std::max(maxDiff, std::abs(s.val[k] - aji));
    }
  }
  return maxEntry > 0.0 ? maxDiff / maxEntry : 0.0;
}

double relativeResidual(const PressureSystem& s, std::span<const double> x) {
  if (s.distributed())
    throw std::invalid_argument(
        "relativeResidual: a distributed system (rowGlobal / haloGlobal) needs its halo values and a global "
        "sum: the solver computes its residual itself");
  checkShape(s);
  if (x.size() != static_cast<std::size_t>(s.numRows) ||
      s.rhs.size() != static_cast<std::size_t>(s.numRows))
    throw std::invalid_argument(fmt::format(
        "relativeResidual: x has {} and rhs {} entries for numRows = {}; both must equal numRows",
        x.size(), s.rhs.size(), s.numRows));
  double rr = 0.0;
  double bb = 0.0;
  for (std::int32_t i = 0; i < s.numRows; ++i) {
    double ax = 0.0;
    for (std::int64_t k = s.rowPtr[i]; k < s.rowPtr[i + 1]; ++k) ax += s.val[k] * x[s.col[k]];
    const double r = s.rhs[i] - ax;
    rr += r * r;
    bb += s.rhs[i] * s.rhs[i];
  }
  // b = 0: the relative residual is undefined; report ||A x|| (0 for the exact answer x = 0).
  return bb > 0.0 ? std::sqrt(rr / bb) : std::sqrt(rr);
}

double relativeResidual(const PressureSystem& s, const std::vector<double>& x) {
  return relativeResidual(s, std::span<const double>(x));
}

}  // namespace fipsph
