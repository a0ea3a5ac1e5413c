#include "solvers/trilinos/teuchos_params.hpp"

#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "solvers/closest_name.hpp"

namespace fipsph::tpetra {

void applyParamList(const ParamList& list, Teuchos::ParameterList& target,
                    const std::string& field) {
  for (const auto& entry : list.entries) {
    const std::string& key = entry.key;
    const std::string where = fmt::format("{}.{}", field, key);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, ParamList>) {
            if (target.isParameter(key) && !target.isSublist(key))
              throw std::invalid_argument(fmt::format(
                  "{}: is a list in the scene, but the solver's default is a single value",
                  where));
            applyParamList(v, target.sublist(key), where);
          } else if constexpr (std::is_same_v<T, long long>) {
            if (target.isType<double>(key)) {
              target.set(key, static_cast<double>(v));
            } else if (v >= std::numeric_limits<int>::min() &&
                       v <= std::numeric_limits<int>::max()) {
              target.set(key, static_cast<int>(v));
            } else {
              throw std::invalid_argument(fmt::format(
                  "{} = {}: integer parameters must fit in a 32-bit int", where, v));
            }
          } else {
            target.set(key, v);  // bool, double, std::string
          }
        },
        entry.value.value);
  }
}

std::string parameterProblems(const ParamList& list, const Teuchos::ParameterList& valid, const std::string& field,
                              const std::string& package, bool (*skip)(const std::string& key)) {
  std::vector<std::string> names;
  for (auto it = valid.begin(); it != valid.end(); ++it) names.push_back(valid.name(it));
  std::string problems;
  for (const ParamEntry& e : list.entries) {
    if (skip != nullptr && skip(e.key)) continue;
    const std::string where = (e.location.empty() ? "" : e.location + ": ") + field + "." + e.key;
    if (!valid.isParameter(e.key)) {
      const std::string near = closestName(e.key, names);
      problems += fmt::format("\n  {}: not a parameter of {}{}", where, package,
                              near.empty() ? "" : " (did you mean '" + near + "'?)");
      continue;
    }
    const auto& v = e.value.value;
    const bool isList = std::holds_alternative<ParamList>(v);
    std::string expected;
    if (valid.isSublist(e.key)) {
      if (!isList) expected = "a list";
    } else if (valid.isType<double>(e.key)) {
      if (!std::holds_alternative<double>(v) && !std::holds_alternative<long long>(v)) expected = "a number";
    } else if (valid.isType<int>(e.key)) {
      if (!std::holds_alternative<long long>(v)) expected = "an integer";
    } else if (valid.isType<bool>(e.key)) {
      if (!std::holds_alternative<bool>(v)) expected = "true or false";
    } else if (valid.isType<std::string>(e.key)) {
      if (!std::holds_alternative<std::string>(v)) expected = "a string";
    }
    if (!expected.empty()) problems += fmt::format("\n  {}: {} takes {} here", where, package, expected);
  }
  return problems;
}

}  // namespace fipsph::tpetra
