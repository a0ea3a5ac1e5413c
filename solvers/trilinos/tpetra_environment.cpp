#include "solvers/trilinos/tpetra_environment.hpp"

#include <stdexcept>

#include <mpi.h>

#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>
#include <fmt/format.h>

namespace fipsph::tpetra {

namespace {

// A function-local static: constructed by the first solver, destroyed after every solver with
// static storage made after it (reverse order of construction), so Kokkos views are released
// before Kokkos::finalize.
class Session {
 public:
  Session() {
    if (!Tpetra::isInitialized()) {
      int argc = 0;
      char** argv = nullptr;
      Tpetra::initialize(&argc, &argv);
      owned_ = true;
    }
  }
  ~Session() {
    if (owned_) Tpetra::finalize();
  }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

 private:
  bool owned_ = false;
};

}  // namespace

Teuchos::RCP<const Comm> sessionComm() {
  static Session session;
  // Several ranks: the solver takes distributed systems (PressureSystem::rowGlobal); the run
  // itself refuses several ranks until its particles are decomposed (app/cli/main.cpp).
  return Tpetra::getDefaultComm();
}

Teuchos::RCP<const Comm> rankOnlyComm() {
  (void)sessionComm();
  // an MPI communicator of one rank, not Teuchos' SerialComm: MueLu's set-up reads the MPI
  // communicator of the matrix (with SerialComm it crashes in Hierarchy::describe)
  return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
}

}  // namespace fipsph::tpetra
