// PressureSystem (CSR) -> fill-complete Tpetra::CrsMatrix, without per-entry insertion.
//
// The local CSR arrays are copied into Kokkos views that live across solves, and the
// local-index CrsMatrix constructor + expertStaticFillComplete wrap them: inserting entry by
// entry (insertGlobalValues + fillComplete) costs more than the AMG solve itself
// (docs/solvers.md, "Matrix construction").
// A distributed system (PressureSystem::rowGlobal, one part per MPI rank) gets a row map of
// its owned unknowns and a column map of the owned then the halo unknowns, with the Import
// between them built once per layout: still no global insertion.
// Two buffer slots exist so that a preconditioner reused across steps keeps the matrix it was
// built from intact while the next step's matrix is written into the other slot.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "solvers/pressure_system.hpp"
#include "solvers/trilinos/tpetra_types.hpp"

namespace fipsph::tpetra {

class CrsBuilder {
 public:
  explicit CrsBuilder(Teuchos::RCP<const Comm> comm);

  // Copies `system` into buffer slot `slot` (0 or 1) and returns a fill-complete matrix that
  // views that slot (valid until the slot is written again). Rebuilds the row map only when
  // numRows changes. Throws std::invalid_argument on a malformed CSR (sizes, column range,
  // unsorted or repeated columns).
  Teuchos::RCP<CrsMatrix> build(const PressureSystem& system, int slot);

  [[nodiscard]] const Teuchos::RCP<const Map>& rowMap() const { return map_; }

 private:
  // the maps of a distributed system (rowGlobal / haloGlobal), rebuilt only when they change
  void ensureDistributedMaps(const PressureSystem& system);
  std::vector<std::int64_t> rowGlobal_, haloGlobal_;  // what map_ / colMap_ were built from
  Teuchos::RCP<const Map> colMap_;
  Teuchos::RCP<const Import> import_;
  bool distributedMaps_ = false;

  struct Slot {
    RowPtrView rowPtr;   // numRows + 1
    ColIndView col;      // capacity >= nnz; the matrix views the first nnz entries
    ValuesView val;
    std::int64_t rows = -1;
  };
  void ensureMap(std::int32_t numRows);

  Teuchos::RCP<const Comm> comm_;
  Teuchos::RCP<const Map> map_;
  std::int32_t mapRows_ = -1;
  std::array<Slot, 2> slots_;
};

}  // namespace fipsph::tpetra
