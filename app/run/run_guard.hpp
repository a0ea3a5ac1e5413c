// The run-time guard: turns a blow-up into "broke at t = ..., step ..., because ..." instead of
// a crash or silently wrong numbers. Checked after every step.
#pragma once

#include <string>

#include "app/diagnostics.hpp"
#include "core/isph_stepper.hpp"

namespace fipsph {

class RunGuard {
 public:
  explicit RunGuard(const Scene& scene) : scene_(scene) {}
  // Empty if the step is healthy, else the reason the run must stop.
  [[nodiscard]] std::string check(const StateView& state, const StepReport& rep,
                                  const StepDiagnostics& diag) const;

 private:
  const Scene& scene_;
};

}  // namespace fipsph
