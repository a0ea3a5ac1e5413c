// The columns of diagnostics.csv, declared once: each column's name, unit and how it is
// computed from the step's record. The run writes the header and every row from these tables
// (app/run/run.cpp), and a unit test checks that docs/output.md lists every name. To add a
// column, add one line here (and, if the value is new, a field to StepReport or
// StepDiagnostics); the reference's own columns and the probe follow these.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <variant>

#include "app/diagnostics.hpp"
#include "core/interface_model.hpp"
#include "core/isph_stepper.hpp"

namespace fipsph {

// What one step leaves for its row.
struct StepRecord {
  const StepReport& step;
  const StepDiagnostics& diag;
  const ModelReport& model;
  double densityMismatch = 0.0;  // max |<rho_i> / (rho_i n_i) - 1| over fluid [-]
  double d = 0.0;                // particle spacing [m]
};

// Integers are written as integers, everything else as the shortest exact double.
using ColumnValue = std::variant<std::int64_t, double>;

struct DiagnosticsColumn {
  std::string_view name;
  std::string_view unit;  // "-" for counts and ratios
  ColumnValue (*value)(const StepRecord&);
};

// Columns of every run, in file order.
[[nodiscard]] std::span<const DiagnosticsColumn> diagnosticsColumns();

// Columns written once per fluid (scenes with several fluids; the name is prefix + fluid name).
struct PerFluidColumn {
  std::string_view prefix;
  std::string_view unit;
  ColumnValue (*value)(const StepRecord&, int fluid);
};
[[nodiscard]] std::span<const PerFluidColumn> perFluidColumns();

}  // namespace fipsph
