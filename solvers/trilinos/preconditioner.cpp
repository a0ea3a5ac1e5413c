#include "solvers/trilinos/preconditioner.hpp"

#include <cctype>
#include <stdexcept>
#include <utility>

#include <Ifpack2_Factory.hpp>
#include <Ifpack2_Parameters.hpp>
#include <MueLu_MasterList.hpp>
#include <fmt/format.h>

#include "solvers/trilinos/muelu_setup.hpp"
#include "solvers/trilinos/teuchos_params.hpp"

namespace fipsph::tpetra {

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// MueLu's per-level lists ("level 2") and user data are MueLu's to check.
bool mueluOwnList(const std::string& key) { return key.rfind("level ", 0) == 0 || key == "user data"; }

// The user's parameters against what Ifpack2 or MueLu accepts, before anything is built (so
// `fipsph validate` reports them): an unknown name or a wrong type is an error, not a
// silently ignored setting or a failure minutes into the run.
void checkAgainstPackage(const std::string& name, const ParamList& user) {
  if (user.empty()) return;
  Teuchos::ParameterList ifpack2;
  Ifpack2::getValidParameters(ifpack2);
  std::string problems;
  if (name != "muelu")
    problems = parameterProblems(user, ifpack2, "solver.preconditioner_params", "Ifpack2");
  else
    problems = parameterProblems(user, *MueLu::MasterList::List(), "solver.preconditioner_params", "MueLu", mueluOwnList);
  // the smoother's and the coarse solver's lists go to Ifpack2 when their type is an Ifpack2
  // one (the defaults are); another type (KLU2, ...) has its own package's list
  for (const auto& [typeKey, sublist] : {std::pair{"smoother: type", "smoother: params"},
                                         std::pair{"coarse: type", "coarse: params"}}) {
    const ParamEntry* type = user.find(typeKey);
    const auto* typeName = type ? std::get_if<std::string>(&type->value.value) : nullptr;
    const std::string t = typeName ? upper(*typeName) : "RELAXATION";
    if (t != "RELAXATION" && t != "CHEBYSHEV" && t != "ILUT" && t != "RILUK") continue;
    if (const ParamEntry* e = user.find(sublist))
      if (const auto* list = std::get_if<ParamList>(&e->value.value))
        if (name == "muelu")
          problems += parameterProblems(*list, ifpack2, std::string("solver.preconditioner_params.") + sublist, "Ifpack2");
  }
  if (!problems.empty())
    throw std::invalid_argument(fmt::format("solver.preconditioner_params: parameters {} does not accept:{}",
                                            name == "muelu" ? "MueLu (and Ifpack2 for its smoother lists)" : "Ifpack2",
                                            problems));
}


// MueLu smoothed aggregation, set for what Debian's Trilinos build does (docs/solvers.md,
// "MueLu settings and why"):
// - no KLU2 coarse solve (KLU2, the build's only direct solver, answers wrongly on >= 2
//   ranks): Chebyshev on a coarse level of <= 100 rows;
// - Chebyshev smoothers with 30 power iterations for the eigenvalue estimate (the default 10
//   underestimates the largest eigenvalue once particles move, and CG breaks down);
// - repartitioning off on one rank (it throws without coordinates, which build() supplies);
// - aggregation drop tolerance 0.02 (fewer iterations, see below).
Teuchos::ParameterList mueluDefaults() {
  Teuchos::ParameterList p;
  p.set("verbosity", std::string("none"));
  p.set("multigrid algorithm", std::string("sa"));
  p.set("aggregation: type", std::string("uncoupled"));
  // Drop weak couplings when aggregating: fewer CG iterations on the jittered SPH matrix
  // (docs/solvers.md, "MueLu settings and why").
  p.set("aggregation: drop tol", 0.02);
  p.set("smoother: type", std::string("CHEBYSHEV"));
  // degree 1: each V-cycle is cheaper by more than the extra iterations cost (docs/solvers.md,
  // "MueLu settings and why")
  p.sublist("smoother: params").set("chebyshev: degree", 1);
  p.sublist("smoother: params").set("chebyshev: eigenvalue max iterations", 30);
  p.set("coarse: type", std::string("CHEBYSHEV"));
  p.set("coarse: max size", 100);
  p.sublist("coarse: params").set("chebyshev: degree", 10);
  p.sublist("coarse: params").set("chebyshev: eigenvalue max iterations", 30);
  p.set("repartition: enable", false);
  return p;
}

}  // namespace

Preconditioner::Preconditioner(const std::string& name, const ParamList& userParams)
    : name_(name) {
  if (name == "none") {
    if (!userParams.empty())
      throw std::invalid_argument(
          "solver.preconditioner_params: given, but solver.preconditioner is none");
    return;
  }
  if (name == "jacobi") {
    ifpack2Type_ = "RELAXATION";
    params_.set("relaxation: type", std::string("Jacobi"));
    params_.set("relaxation: sweeps", 1);
    params_.set("relaxation: damping factor", 1.0);
  } else if (name == "sgs") {
    ifpack2Type_ = "RELAXATION";
    params_.set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
    params_.set("relaxation: sweeps", 1);
    params_.set("relaxation: damping factor", 1.0);
  } else if (name == "chebyshev") {
    ifpack2Type_ = "CHEBYSHEV";
    params_.set("chebyshev: degree", 3);
    // the default 10 power iterations underestimate lambda_max, and CG breaks down
    // (docs/solvers.md, "MueLu settings and why")
    params_.set("chebyshev: eigenvalue max iterations", 30);
  } else if (name == "ilut") {
    ifpack2Type_ = "ILUT";
    params_.set("fact: ilut level-of-fill", 1.0);
    params_.set("fact: drop tolerance", 0.0);
  } else if (name == "riluk") {
    ifpack2Type_ = "RILUK";
    params_.set("fact: iluk level-of-fill", 0);
  } else if (name == "muelu") {
    params_ = mueluDefaults();
    for (const char* key : {"multigrid algorithm", "sa: damping factor", "smoother: type"})
      userChoseMultigrid_ = userChoseMultigrid_ || userParams.find(key) != nullptr;
    // The default Chebyshev parameters make no sense for another smoother or coarse solver
    // (Ifpack2 would reject them): a user who changes the type starts from an empty sublist.
    for (const auto& [type, sublist] : {std::pair{"smoother: type", "smoother: params"},
                                        std::pair{"coarse: type", "coarse: params"}}) {
      const ParamEntry* user = userParams.find(type);
      if (user == nullptr) continue;
      const auto* value = std::get_if<std::string>(&user->value.value);
      if (value == nullptr || upper(*value) != params_.get<std::string>(type))
        params_.remove(sublist);
    }
  } else {
    throw std::logic_error(fmt::format("tpetra::Preconditioner: unexpected name '{}'", name));
  }
  checkAgainstPackage(name, userParams);
  applyParamList(userParams, params_, "solver.preconditioner_params");
  if (name == "muelu" && params_.isParameter("reuse: type")) {
    const auto* type = Teuchos::getParameterPtr<std::string>(params_, "reuse: type");
    if (type == nullptr)
      throw std::invalid_argument(
          "solver.preconditioner_params.reuse: type: must be a string (none, S, tP, RP, RAP, "
          "full)");
    mueluRefresh_ = *type != "none";
  }
}

void Preconditioner::build(const Teuchos::RCP<CrsMatrix>& A, const PressureSystem& system, bool oneSidedCouplings) {
  if (name_ == "none") return;
  op_ = Teuchos::null;  // release the old one (and its matrix) before building anew
  try {
    if (!ifpack2Type_.empty()) {
      auto prec = Ifpack2::Factory::create<RowMatrix>(ifpack2Type_,
                                                      Teuchos::RCP<const RowMatrix>(A));
      prec->setParameters(params_);
      prec->initialize();
      prec->compute();
      op_ = prec;
    } else {
      Teuchos::ParameterList p = params_;  // MueLu writes into its list (user data, defaults)
      if (oneSidedCouplings && !userChoseMultigrid_) {
        // Structurally non-symmetric (FIP flux-balance rows): smoothing the prolongator with
        // D^-1 A assumes a nearly symmetric operator and does not converge there; the
        // tentative prolongator with a symmetric Gauss-Seidel smoother does (docs/solvers.md,
        // "MueLu settings and why", one-sided couplings).
        p.set("sa: damping factor", 0.0);
        p.set("smoother: type", std::string("RELAXATION"));
        p.remove("smoother: params");
        p.sublist("smoother: params").set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
      }
      const auto n = static_cast<std::size_t>(system.numRows);
      Teuchos::RCP<CoordMultiVector> coords;
      if (system.coordX.size() == n && system.coordY.size() == n) {
        if (coords_.is_null() || !coords_->getMap()->isSameAs(*A->getRowMap()))
          coords_ = Teuchos::rcp(new CoordMultiVector(A->getRowMap(), 2, false));
        auto x = coords_->getDataNonConst(0);
        auto y = coords_->getDataNonConst(1);
        for (std::size_t i = 0; i < n; ++i) {
          x[i] = system.coordX[i];
          y[i] = system.coordY[i];
        }
        coords = coords_;
      }
      op_ = mueluBuilder_.build(A, p, coords);
    }
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    throw std::invalid_argument(fmt::format(
        "solver.preconditioner_params (preconditioner {}): rejected by {}: {}", name_,
        ifpack2Type_.empty() ? "MueLu" : "Ifpack2", e.what()));
  }
}

bool Preconditioner::refresh(const Teuchos::RCP<CrsMatrix>& A) {
  if (!mueluRefresh_ || op_.is_null()) return false;
  reuseMueLu(A, op_);
  return true;
}

}  // namespace fipsph::tpetra
