// MueLu set-up behind one class and one function. MueLu's headers do not compile as C++20 with
// GCC 12 (Teuchos_StandardParameterEntryValidators.hpp declares a constructor with a
// template-id, which C++20 forbids), so muelu_setup.cpp alone is compiled as C++17
// (solvers/CMakeLists.txt) and this header must stay C++17: Trilinos types only, no fipsph
// headers.
#pragma once

#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "solvers/trilinos/tpetra_types.hpp"

namespace fipsph::tpetra {

// Builds MueLu hierarchies, one per call, for matrices that come one after another with the
// same parameters: what MueLu::CreateTpetraPreconditioner(A, params) does, except that MueLu's
// parameter interpreter (the factory managers it makes from the list) is kept from one build to
// the next while the list is unchanged. Interpreting the list took a quarter of each set-up at
// 5,000 unknowns (docs/performance.md); the hierarchy it builds is the same.
class MueLuBuilder {
 public:
  MueLuBuilder();
  ~MueLuBuilder();
  MueLuBuilder(MueLuBuilder&&) noexcept;
  MueLuBuilder& operator=(MueLuBuilder&&) noexcept;

  // `params` is MueLu's list without "user data"; `coordinates` may be null.
  Teuchos::RCP<Operator> build(const Teuchos::RCP<CrsMatrix>& A, const Teuchos::ParameterList& params,
                               const Teuchos::RCP<CoordMultiVector>& coordinates);

 private:
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

// MueLu::ReuseTpetraPreconditioner(A, *prec): `prec` must come from MueLuBuilder::build.
void reuseMueLu(const Teuchos::RCP<CrsMatrix>& A, const Teuchos::RCP<Operator>& prec);

}  // namespace fipsph::tpetra
