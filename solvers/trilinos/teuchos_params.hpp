// fipsph::ParamList (the scene's pass-through lists) -> Teuchos::ParameterList.
#pragma once

#include <string>

#include <Teuchos_ParameterList.hpp>

#include "solvers/param_tree.hpp"

namespace fipsph::tpetra {

// Sets every entry of `list` on `target`, on top of what is there; nested lists merge into
// sublists. Integers become `int` (Teuchos' usual integer type) unless `target` already holds a
// double under that key, in which case they become double (YAML `damping: 1` for a double
// parameter). `field` (e.g. "solver.belos") names the scene field in error messages.
void applyParamList(const ParamList& list, Teuchos::ParameterList& target,
                    const std::string& field);

// Checks the scene's pass-through `list` against what the package accepts (`valid`, its
// valid-parameter list): every key it does not know, and every value of another type than the
// package's (an integer is fine for a double), is reported at once, one line each with where
// the scene wrote it and the closest valid name. Keys for which `skip` is true (MueLu's
// "level N" lists) are left to the package. Returns the problems, one "\n  ..." line each ("" if
// none), so that a caller checking several lists reports them all at once.
std::string parameterProblems(const ParamList& list, const Teuchos::ParameterList& valid, const std::string& field,
                              const std::string& package, bool (*skip)(const std::string& key) = nullptr);

}  // namespace fipsph::tpetra
