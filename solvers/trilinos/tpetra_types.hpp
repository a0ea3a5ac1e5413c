// Tpetra/Belos type aliases for the Trilinos translation units of solvers/trilinos. Include it
// only from Trilinos translation units (solvers/trilinos/*.cpp and
// core/parallel/trilinos_exchange.cpp): no header outside them may show Trilinos types.
#pragma once

#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Operator.hpp>

namespace fipsph::tpetra {

// The instantiation Debian's Trilinos 13.2 provides: double, int, long long, Kokkos Serial.
using Map = Tpetra::Map<>;
using LO = Map::local_ordinal_type;
using GO = Map::global_ordinal_type;
using Node = Map::node_type;
using CrsMatrix = Tpetra::CrsMatrix<double, LO, GO, Node>;
using RowMatrix = Tpetra::RowMatrix<double, LO, GO, Node>;
using MultiVector = Tpetra::MultiVector<double, LO, GO, Node>;
using Operator = Tpetra::Operator<double, LO, GO, Node>;
using CoordMultiVector = Tpetra::MultiVector<double, LO, GO, Node>;
using Comm = Teuchos::Comm<int>;
using Import = Tpetra::Import<LO, GO, Node>;

// Local CSR arrays in the exact view types the local-index CrsMatrix constructor takes.
using RowPtrView = CrsMatrix::local_graph_device_type::row_map_type::non_const_type;
using ColIndView = CrsMatrix::local_graph_device_type::entries_type::non_const_type;
using ValuesView = CrsMatrix::local_matrix_device_type::values_type;

}  // namespace fipsph::tpetra
