#include "solvers/trilinos/crs_builder.hpp"

#include <stdexcept>
#include <utility>

#include <Teuchos_CommHelpers.hpp>
#include <fmt/format.h>

namespace fipsph::tpetra {

CrsBuilder::CrsBuilder(Teuchos::RCP<const Comm> comm) : comm_(std::move(comm)) {}

void CrsBuilder::ensureDistributedMaps(const PressureSystem& s) {
  // the maps are built together (collective): kept only if they fit on every rank
  int same = distributedMaps_ && s.rowGlobal == rowGlobal_ && s.haloGlobal == haloGlobal_ ? 1 : 0;
  if (comm_->getSize() > 1) {
    int all = 0;
    Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MIN, same, Teuchos::outArg(all));
    same = all;
  }
  if (same == 1) return;
  if (s.rowGlobal.size() != static_cast<std::size_t>(s.numRows))
    throw std::invalid_argument(fmt::format("PressureSystem.rowGlobal: {} entries for numRows = {}",
                                            s.rowGlobal.size(), s.numRows));
  rowGlobal_ = s.rowGlobal;
  haloGlobal_ = s.haloGlobal;
  std::vector<GO> rows(rowGlobal_.begin(), rowGlobal_.end());
  std::vector<GO> cols = rows;
  cols.insert(cols.end(), haloGlobal_.begin(), haloGlobal_.end());
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  map_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GO>(rows), GO{0}, comm_));
  colMap_ = Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GO>(cols), GO{0}, comm_));
  import_ = Teuchos::rcp(new Import(map_, colMap_));
  distributedMaps_ = true;
  mapRows_ = -1;  // a later one-rank system rebuilds its map
}

void CrsBuilder::ensureMap(std::int32_t numRows) {
  if (numRows == mapRows_ && !distributedMaps_) return;
  distributedMaps_ = false;
  if (comm_->getSize() > 1)
    throw std::invalid_argument(fmt::format(
        "PressureSystem without rowGlobal on {} MPI ranks: a distributed system names the global id of "
        "each owned row (PressureSystem::rowGlobal)",
        comm_->getSize()));
  // One rank owns every row; a decomposition later changes only this map and the column map.
  map_ = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(numRows), GO{0}, comm_));
  mapRows_ = numRows;
}

Teuchos::RCP<CrsMatrix> CrsBuilder::build(const PressureSystem& s, int slotIndex) {
  const std::int32_t n = s.numRows;
  if (n < 0 || s.rowPtr.size() != static_cast<std::size_t>(n) + 1 || s.rowPtr.front() != 0)
    throw std::invalid_argument(fmt::format(
        "PressureSystem.rowPtr: size {} (first entry {}) for numRows = {}; expected numRows + 1 "
        "entries starting at 0",
        s.rowPtr.size(), s.rowPtr.empty() ? -1 : s.rowPtr.front(), n));
  const std::int64_t nnz = s.rowPtr.back();
  if (s.col.size() != static_cast<std::size_t>(nnz) ||
      s.val.size() != static_cast<std::size_t>(nnz))
    throw std::invalid_argument(fmt::format(
        "PressureSystem.col/val: sizes {}/{} but rowPtr.back() = {}; they must be equal",
        s.col.size(), s.val.size(), nnz));
  if (s.distributed())
    ensureDistributedMaps(s);
  else
    ensureMap(n);
  const std::int32_t columns = s.numColumns();

  Slot& slot = slots_.at(static_cast<std::size_t>(slotIndex));
  if (slot.rows != n) {
    slot.rowPtr = RowPtrView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fipsph rowptr"),
                             static_cast<std::size_t>(n) + 1);
    slot.rows = n;
  }
  if (static_cast<std::int64_t>(slot.col.extent(0)) < nnz) {
    // 25 % headroom: the neighbour count drifts from step to step, and touching fresh pages
    // costs more than the copy (docs/solvers.md, "Matrix construction").
    const auto capacity = static_cast<std::size_t>(nnz + nnz / 4 + 64);
    slot.col = ColIndView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fipsph colind"),
                          capacity);
    slot.val = ValuesView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "fipsph values"),
                          capacity);
  }

  // Copy and validate in one pass (Tpetra trusts sorted, in-range, unique local columns).
  auto* rp = slot.rowPtr.data();
  auto* ci = slot.col.data();
  auto* va = slot.val.data();
  rp[0] = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    const std::int64_t begin = s.rowPtr[i];
    const std::int64_t end = s.rowPtr[i + 1];
    if (end < begin || end > nnz)
      throw std::invalid_argument(fmt::format(
          "PressureSystem.rowPtr[{}..{}] = {}..{}: must be non-decreasing and <= nnz = {}", i,
          i + 1, begin, end, nnz));
    std::int32_t previous = -1;
    for (std::int64_t k = begin; k < end; ++k) {
      const std::int32_t j = s.col[k];
      if (j <= previous || j >= columns)
        throw std::invalid_argument(fmt::format(
            "PressureSystem.col in row {}: column {} after {}; columns must be sorted, unique "
            "and in [0, {})",
            i, j, previous, columns));
      previous = j;
      ci[k] = j;
      va[k] = s.val[k];
    }
    rp[i + 1] = static_cast<std::size_t>(end);
  }

  const auto used = std::make_pair(std::size_t{0}, static_cast<std::size_t>(nnz));
  ColIndView col = Kokkos::subview(slot.col, used);
  ValuesView val = Kokkos::subview(slot.val, used);
  if (distributedMaps_) {
    auto A = Teuchos::rcp(new CrsMatrix(map_, colMap_, slot.rowPtr, col, val));
    A->expertStaticFillComplete(map_, map_, import_);
    return A;
  }
  // Single rank: the column map is the row map (every column is local, no Import needed).
  auto A = Teuchos::rcp(new CrsMatrix(map_, map_, slot.rowPtr, col, val));
  A->expertStaticFillComplete(map_, map_);
  return A;
}

}  // namespace fipsph::tpetra
