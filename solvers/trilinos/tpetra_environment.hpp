// Lazy MPI/Kokkos start-up for the Trilinos solvers, so that callers never see Trilinos.
#pragma once

#include "solvers/trilinos/tpetra_types.hpp"

namespace fipsph::tpetra {

// Initialises Tpetra (MPI + Kokkos) on first use unless the program already did, and finalises
// it at exit if it was initialised here. Returns the default communicator.
// On several ranks the solvers expect distributed systems (PressureSystem::rowGlobal).
Teuchos::RCP<const Comm> sessionComm();
// This rank alone (the session started): for a system that is not distributed.
Teuchos::RCP<const Comm> rankOnlyComm();

}  // namespace fipsph::tpetra
