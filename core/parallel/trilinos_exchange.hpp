// The Trilinos side of core/parallel/decomposition.cpp, on plain arrays: Zoltan2's
// multi-jagged coordinate bisection and Tpetra Distributor exchanges. Its one translation unit
// (trilinos_exchange.cpp) is compiled as C++17: Teuchos' parameter validators, which Zoltan2
// includes, do not compile as C++20 with GCC 12. This header is valid C++17 and C++20.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fipsph::parallel {

// Starts Tpetra (MPI + Kokkos) if nothing has (finished at exit); rank and rank count of
// MPI_COMM_WORLD.
int commRank();
int commSize();

// The part (0 .. ranks-1) of each of this rank's n points, by Zoltan2 "multijagged" over every rank's
// points together, one unit of load each, within `imbalance`. Collective.
std::vector<int> bisectionParts(std::size_t n, const std::int64_t* ids, const double* x, const double* y, double imbalance);

// Sends packet k (`packet` doubles at exports[k * packet]) to rank procs[k]; returns the
// packets that arrived, those from lower ranks first. Collective.
std::vector<double> exchange(const std::vector<int>& procs, const std::vector<double>& exports, std::size_t packet);

// Every rank's `count` values, rank after rank. Collective.
std::vector<double> gatherAll(const std::vector<double>& mine);

}  // namespace fipsph::parallel
