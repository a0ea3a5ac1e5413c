// The preconditioners of the Belos solver: Ifpack2 (relaxation, Chebyshev, ILUT, RILUK) and
// MueLu smoothed aggregation, built from a name plus the scene's pass-through parameters.
#pragma once

#include <string>

#include <Teuchos_ParameterList.hpp>

#include "solvers/param_tree.hpp"
#include "solvers/pressure_system.hpp"
#include "solvers/trilinos/muelu_setup.hpp"
#include "solvers/trilinos/tpetra_types.hpp"

namespace fipsph::tpetra {

class Preconditioner {
 public:
  // `name` is canonical (lower case, one of preconditionerNames()); "none" gives a null op().
  // Throws std::invalid_argument (naming solver.preconditioner_params) if `userParams` cannot
  // be merged into the defaults.
  Preconditioner(const std::string& name, const ParamList& userParams);

  // Full setup on A. Coordinates come from system.coordX/coordY when both have numRows
  // entries (MueLu only; its repartitioning throws without them, docs/solvers.md, "MueLu
  // settings and why").
  // `oneSidedCouplings`: system.oneSidedCouplings on any rank (the MueLu set-up is collective:
  // every rank must choose the same aggregation).
  void build(const Teuchos::RCP<CrsMatrix>& A, const PressureSystem& system, bool oneSidedCouplings);

  // A step between rebuilds (same row map). By default the old preconditioner is kept as it is,
  // built from the old matrix (a fixed operator, which is what CG needs): returns false. With
  // MueLu and a user "reuse: type" other than "none", MueLu::ReuseTpetraPreconditioner
  // refreshes the hierarchy for A, reusing what that type names: returns true (the
  // preconditioner now refers to A). Throws if MueLu cannot reuse what it was told to (RP or
  // RAP keep the coarse sparsity pattern, which breaks when neighbour lists change); the
  // caller then builds afresh.
  bool refresh(const Teuchos::RCP<CrsMatrix>& A);

  void release() { op_ = Teuchos::null; }
  [[nodiscard]] bool built() const { return !op_.is_null() || name_ == "none"; }
  [[nodiscard]] Teuchos::RCP<Operator> op() const { return op_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const Teuchos::ParameterList& parameters() const { return params_; }

 private:
  std::string name_;
  std::string ifpack2Type_;   // "RELAXATION", "CHEBYSHEV", "ILUT", "RILUK"; empty for MueLu/none
  Teuchos::ParameterList params_;
  Teuchos::RCP<Operator> op_;
  Teuchos::RCP<CoordMultiVector> coords_;
  MueLuBuilder mueluBuilder_;         // keeps MueLu's parameter interpreter between builds
  bool mueluRefresh_ = false;
  bool userChoseMultigrid_ = false;  // the scene set the MueLu algorithm or smoother itself
};

}  // namespace fipsph::tpetra
