// The Trilinos side of core/parallel/decomposition.cpp, on plain arrays: Zoltan2's
// multi-jagged coordinate bisection and Tpetra Distributor exchanges. Its one translation unit
// (trilinos_exchange.cpp) is compiled as C++17: Teuchos' parameter validators, which Zoltan2
// includes, do not compile as C++20 with GCC 12. This header is valid C++17 and C++20.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace fipsph::parallel {

// Starts Tpetra (MPI + Kokkos) if nothing has (finished at exit); rank and rank count of
// MPI_COMM_WORLD.
int commRank();
int commSize();

// The part (0 .. ranks-1) of each of this rank's n points, by Zoltan2 "multijagged" over every rank's
// points together, one unit of load each, within `imbalance`. Collective.
// With `boxes`, also each part's box from the cuts, [xlo, ylo, xhi, yhi] for part 0, 1, ...
// (the outer parts' boxes end at the points' extent).
std::vector<int> bisectionParts(std::size_t n, const std::int64_t* ids, const double* x, const double* y, double imbalance,
                                std::vector<double>* boxes = nullptr);

// Sends packet k (`packet` doubles at exports[k * packet]) to rank procs[k]; returns the
// packets that arrived, those from lower ranks first. Collective.
std::vector<double> exchange(const std::vector<int>& procs, const std::vector<double>& exports, std::size_t packet);

// A fixed pattern of sends, built once and reused by every exchange with that pattern (the
// halo refreshes between two redistributions of the particles): a Tpetra Distributor.
class ExchangePlan {
 public:
  ExchangePlan();
  ~ExchangePlan();
  ExchangePlan(ExchangePlan&&) noexcept;
  ExchangePlan& operator=(ExchangePlan&&) noexcept;
  // Packet k goes to rank sortedProcs[k] (non-decreasing). Returns how many packets will
  // arrive. Collective.
  std::size_t create(const std::vector<int>& sortedProcs);
  // Sends the packets (`packet` doubles each, in the order given to create) and receives
  // arriving() packets into imports, those from lower ranks first. Collective.
  void exchange(const double* exports, std::size_t packet, double* imports) const;
  [[nodiscard]] std::size_t arriving() const;
  [[nodiscard]] std::size_t sendRanks() const;  // ranks this rank sends to (messages per exchange)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Every rank's `count` values, rank after rank. Collective.
std::vector<double> gatherAll(const std::vector<double>& mine);
// The same into `all` (count * ranks values), without allocating.
void gatherAll(const double* mine, std::size_t count, double* all);
// Stops every rank of MPI_COMM_WORLD with exit code `code` (MPI_Abort), so that an error on one
// rank does not leave the others waiting in a collective; nothing when MPI is not running.
void abortAll(int code);
// Every rank's values (the counts may differ), rank after rank, into `all`: on rank 0 only
// (`everyRank` false: the others get `all` empty) or on every rank (MPI_Gatherv /
// MPI_Allgatherv; Teuchos has no gatherv for double). `all` keeps its capacity.
void gatherVariable(const double* mine, std::size_t count, std::vector<double>& all, bool everyRank);

}  // namespace fipsph::parallel
