#include "core/parallel/trilinos_exchange.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include <mpi.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Distributor.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>

#include "solvers/trilinos/tpetra_environment.hpp"

namespace fipsph::parallel {

namespace {

// the solvers' session: MPI and Kokkos started once, finished at exit
Teuchos::RCP<const tpetra::Comm> comm() { return tpetra::sessionComm(); }

}  // namespace

int commRank() { return comm()->getRank(); }
int commSize() { return comm()->getSize(); }

std::vector<int> bisectionParts(std::size_t n, const std::int64_t* ids, const double* x, const double* y, double imbalance,
                                std::vector<double>* boxes) {
  using Types = Zoltan2::BasicUserTypes<double, int, long long>;  // scalar, local, global ordinal
  using Adapter = Zoltan2::BasicVectorAdapter<Types>;
  std::vector<long long> gids(ids, ids + n);
  Adapter points(static_cast<int>(n), gids.data(), x, y, nullptr);
  Teuchos::ParameterList params;
  // Multi-Jagged: Zoltan2's own coordinate bisection (recursive cuts along the axes, so every
  // part is a box); "rcb" goes through Zoltan (1), which prints its parameters on every call
  params.set("algorithm", std::string("multijagged"));
  params.set("imbalance_tolerance", imbalance);
  params.set("num_global_parts", comm()->getSize());
  if (boxes) params.set("mj_keep_part_boxes", true);
  Zoltan2::PartitioningProblem<Adapter> problem(&points, &params, comm());
  problem.solve();
  const auto* parts = problem.getSolution().getPartListView();
  std::vector<int> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<int>(parts[i]);
  if (boxes) {
    boxes->assign(4 * static_cast<std::size_t>(comm()->getSize()), 0.0);
    for (const auto& b : problem.getSolution().getPartBoxesView()) {
      const auto p = static_cast<std::size_t>(b.getpId());
      (*boxes)[4 * p] = b.getlmins()[0];
      (*boxes)[4 * p + 1] = b.getlmins()[1];
      (*boxes)[4 * p + 2] = b.getlmaxs()[0];
      (*boxes)[4 * p + 3] = b.getlmaxs()[1];
    }
  }
  return out;
}

std::vector<double> exchange(const std::vector<int>& procs, const std::vector<double>& exports, std::size_t packet) {
  // the Distributor sends one contiguous run per rank: order the packets by destination
  std::vector<std::size_t> order(procs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return procs[a] < procs[b]; });
  std::vector<int> sortedProcs(procs.size());
  std::vector<double> sorted(exports.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sortedProcs[k] = procs[order[k]];
    std::copy_n(exports.begin() + static_cast<std::ptrdiff_t>(order[k] * packet), packet,
                sorted.begin() + static_cast<std::ptrdiff_t>(k * packet));
  }
  Tpetra::Distributor plan(comm());
  const std::size_t arriving = plan.createFromSends(Teuchos::ArrayView<const int>(sortedProcs));
  std::vector<double> imports(arriving * packet);
  plan.doPostsAndWaits(Teuchos::ArrayView<const double>(sorted), packet, Teuchos::ArrayView<double>(imports));
  return imports;
}

struct ExchangePlan::Impl {
  Tpetra::Distributor plan{comm()};
  std::size_t arriving = 0;
  std::size_t exports = 0;
};

ExchangePlan::ExchangePlan() : impl_(std::make_unique<Impl>()) {}
ExchangePlan::~ExchangePlan() = default;
ExchangePlan::ExchangePlan(ExchangePlan&&) noexcept = default;
ExchangePlan& ExchangePlan::operator=(ExchangePlan&&) noexcept = default;

std::size_t ExchangePlan::create(const std::vector<int>& sortedProcs) {
  impl_ = std::make_unique<Impl>();
  impl_->exports = sortedProcs.size();
  impl_->arriving = impl_->plan.createFromSends(Teuchos::ArrayView<const int>(sortedProcs));
  return impl_->arriving;
}

void ExchangePlan::exchange(const double* exports, std::size_t packet, double* imports) const {
  impl_->plan.doPostsAndWaits(Teuchos::ArrayView<const double>(exports, impl_->exports * packet), packet,
                              Teuchos::ArrayView<double>(imports, impl_->arriving * packet));
}

std::size_t ExchangePlan::arriving() const { return impl_->arriving; }
std::size_t ExchangePlan::sendRanks() const {
  return static_cast<std::size_t>(impl_->plan.getNumSends());
}

void gatherAll(const double* mine, std::size_t count, double* all) {
  Teuchos::gatherAll(*comm(), static_cast<int>(count), mine, static_cast<int>(count * static_cast<std::size_t>(comm()->getSize())), all);
}

void abortAll(int code) {
  int started = 0, finished = 0;
  MPI_Initialized(&started);
  MPI_Finalized(&finished);
  if (started && !finished) MPI_Abort(MPI_COMM_WORLD, code);
}

void gatherVariable(const double* mine, std::size_t count, std::vector<double>& all, bool everyRank) {
  const auto mpi = Teuchos::rcp_dynamic_cast<const Teuchos::MpiComm<int>>(comm());
  if (mpi.is_null()) {  // one process without MPI: the gather is a copy
    all.assign(mine, mine + count);
    return;
  }
  MPI_Comm raw = (*mpi->getRawMpiComm())();
  const int ranks = comm()->getSize();
  const int n = static_cast<int>(count);
  std::vector<int> counts(static_cast<std::size_t>(ranks)), displs(static_cast<std::size_t>(ranks), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, raw);
  for (int r = 1; r < ranks; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  const std::size_t total = static_cast<std::size_t>(displs.back() + counts.back());
  if (everyRank) {
    all.resize(total);
    MPI_Allgatherv(mine, n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, raw);
    return;
  }
  all.resize(comm()->getRank() == 0 ? total : 0);
  MPI_Gatherv(mine, n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, raw);
}

std::vector<double> gatherAll(const std::vector<double>& mine) {
  std::vector<double> all(mine.size() * static_cast<std::size_t>(comm()->getSize()));
  Teuchos::gatherAll(*comm(), static_cast<int>(mine.size()), mine.data(), static_cast<int>(all.size()), all.data());
  return all;
}

}  // namespace fipsph::parallel
