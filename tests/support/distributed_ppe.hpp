// A global PressureSystem cut into the part one MPI rank owns (rows with global ids, halo
// columns), and the owned pieces of a solution gathered back: for the distributed-solver test
// (tests/mpi) and the distributed solver benchmark (experiments/benchmark).
#pragma once

#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "solvers/pressure_system.hpp"

namespace fipsph::test {

// Owner of each global row: strips in x, so that the owned rows are not a contiguous range of
// the global (row-major lattice) numbering and every rank has a halo.
inline std::vector<int> stripOwners(const PressureSystem& g, int parts) {
  std::vector<double> xs(g.coordX);
  std::sort(xs.begin(), xs.end());
  std::vector<int> owner(static_cast<std::size_t>(g.numRows));
  for (std::int32_t r = 0; r < g.numRows; ++r) {
    const auto below = std::lower_bound(xs.begin(), xs.end(), g.coordX[r]) - xs.begin();
    owner[r] = std::min(parts - 1, static_cast<int>(below * parts / g.numRows));
  }
  return owner;
}

// The part of global system g that rank `me` owns, with global row ids and halo columns.
inline PressureSystem localPart(const PressureSystem& g, const std::vector<int>& owner, int me) {
  PressureSystem s;
  s.clear();
  std::vector<std::int32_t> local(static_cast<std::size_t>(g.numRows), -1);
  for (std::int32_t r = 0; r < g.numRows; ++r)
    if (owner[r] == me) {
      local[r] = s.numRows++;
      s.rowGlobal.push_back(r);
    }
  std::map<std::int32_t, std::int32_t> halo;  // global column -> halo slot
  for (std::int32_t r = 0; r < g.numRows; ++r) {
    if (owner[r] != me) continue;
    for (std::int64_t k = g.rowPtr[r]; k < g.rowPtr[r + 1]; ++k)
      if (owner[g.col[k]] != me && !halo.count(g.col[k])) {
        const auto slot = static_cast<std::int32_t>(halo.size());
        halo[g.col[k]] = slot;
        s.haloGlobal.push_back(g.col[k]);
      }
  }
  std::vector<std::pair<std::int32_t, double>> row;
  for (std::int32_t r = 0; r < g.numRows; ++r) {
    if (owner[r] != me) continue;
    row.clear();
    for (std::int64_t k = g.rowPtr[r]; k < g.rowPtr[r + 1]; ++k) {
      const std::int32_t c = g.col[k];
      row.push_back({owner[c] == me ? local[c] : s.numRows + halo[c], g.val[k]});
    }
    std::sort(row.begin(), row.end());
    for (const auto& [c, v] : row) {
      s.col.push_back(c);
      s.val.push_back(v);
    }
    s.rowPtr.push_back(static_cast<std::int64_t>(s.col.size()));
    s.rhs.push_back(g.rhs[r]);
    s.guess.push_back(g.guess.empty() ? 0.0 : g.guess[r]);
    s.coordX.push_back(g.coordX[r]);
    s.coordY.push_back(g.coordY[r]);
  }
  s.symmetric = g.symmetric;
  return s;
}

// Every rank's owned values in one global vector (on every rank).
inline std::vector<double> gather(const PressureSystem& part, const std::vector<double>& x, std::int32_t globalRows) {
  std::vector<double> mine(static_cast<std::size_t>(globalRows), 0.0), all(mine.size(), 0.0);
  for (std::int32_t r = 0; r < part.numRows; ++r) mine[static_cast<std::size_t>(part.rowGlobal[r])] = x[r];
  MPI_Allreduce(mine.data(), all.data(), globalRows, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

}  // namespace fipsph::test
