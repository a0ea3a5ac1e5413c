// What a run measures its error against (every run reports an error against a reference,
// docs/output.md). A reference samples the state every step (its own CSV columns) and reduces the
// samples to named error measures at the end.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/scene/scene.hpp"
#include "core/state_view.hpp"

namespace fipsph {

class Reference {
 public:
  virtual ~Reference() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // Column names this reference adds to diagnostics.csv.
  [[nodiscard]] virtual std::vector<std::string> columns() const = 0;
  // Samples the current state; appends one value per column to `values`.
  virtual void sample(const StateView& state, std::vector<double>& values) = 0;
  // Error measures over the run so far, e.g. {"front_error_max", 0.08}.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> errors() const = 0;
};

// The reference the scene names (scene.reference.type), built on the initial state.
// Throws std::invalid_argument naming `reference.type` if the scene cannot support it.
std::unique_ptr<Reference> makeReference(const Scene& scene, const StateView& state);

}  // namespace fipsph
