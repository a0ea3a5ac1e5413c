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

}  // namespace fipsph::tpetra
