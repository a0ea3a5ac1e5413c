// diagnostics.csv as a run writes it, one row per step. Internal to app/run.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "app/diagnostics.hpp"
#include "app/diagnostics_columns.hpp"
#include "app/io/csv_writer.hpp"
#include "app/io/output_directory.hpp"
#include "app/pressure_probe.hpp"
#include "app/references/reference.hpp"
#include "core/isph_stepper.hpp"
#include "core/scene/scene.hpp"

namespace fipsph {

// max |<rho_i> / (rho_i n_i) - 1| over fluid particles (FIP eqs. 3 and 5): zero with FIP, not
// without; computed only when there are several fluids (rhoAvg: scratch, reused)
double densityMismatch(const Scene& scene, const IsphStepper& stepper, std::vector<double>& rhoAvg);

// diagnostics.csv: the columns of app/diagnostics_columns.hpp, the per-fluid ones (several
// fluids only), the probe's and the reference's; one row per step. Several ranks: every rank
// samples (the samples are reductions), the first writes (`out` null on the others).
class DiagnosticsTable {
 public:
  // `append`: continue the diagnostics.csv already in the folder (a resumed run)
  DiagnosticsTable(const io::OutputDirectory* out, const Scene& scene, const Reference& reference, bool append)
      : scene_(scene),
        phaseColumns_(scene.fluids.size() > 1
                          ? static_cast<int>(std::min<std::size_t>(scene.fluids.size(), StepDiagnostics::kPhaseSlots))
                          : 0) {
    if (out) csv_.emplace(out->path("diagnostics.csv"), columns(scene, reference, phaseColumns_), options(append));
    if (scene.reference.hasProbe) probe_.emplace(scene.reference.probe.x, scene.reference.probe.y);
  }

  void writeRow(const IsphStepper& stepper, Reference& reference, const StepReport& rep, const StepDiagnostics& diag) {
    refValues_.clear();
    reference.sample(stepper, refValues_);
    const ModelReport model = stepper.modelReport();
    const StepRecord record{rep, diag, model, densityMismatch(scene_, stepper, rhoAvg_), scene_.d};
    const double probe = probe_ ? probe_->sample(stepper) : 0.0;
    ++rows_;
    if (!csv_) return;
    io::CsvWriter& csv = *csv_;
    const auto write = [&](const ColumnValue& v) { std::visit([&](auto x) { csv.add(x); }, v); };
    for (const DiagnosticsColumn& c : diagnosticsColumns()) write(c.value(record));
    for (const PerFluidColumn& c : perFluidColumns())
      for (int f = 0; f < phaseColumns_; ++f) write(c.value(record, f));
    if (probe_) csv.add(probe);
    for (double v : refValues_) csv.add(v);
    csv.endRow();
  }
  void close() {
    if (csv_) csv_->close();
  }
  void flush() {
    if (csv_) csv_->flush();
  }
  // rows written (with those a resumed run kept); on the ranks that do not write, rows sampled
  [[nodiscard]] std::size_t rows() const { return csv_ ? csv_->rows() : rows_; }

 private:
  static io::CsvWriter::Options options(bool append) {
    io::CsvWriter::Options o;
    o.append = append;
    return o;
  }
  static std::vector<std::string> columns(const Scene& scene, const Reference& reference, int phaseColumns) {
    std::vector<std::string> names;
    for (const DiagnosticsColumn& c : diagnosticsColumns()) names.emplace_back(c.name);
    for (const PerFluidColumn& c : perFluidColumns())
      for (int f = 0; f < phaseColumns; ++f) names.push_back(std::string(c.prefix) + scene.fluids[f].name);
    if (scene.reference.hasProbe) names.push_back("probe_pressure");
    for (const auto& c : reference.columns()) names.push_back(c);
    return names;
  }

  const Scene& scene_;
  int phaseColumns_;
  std::optional<io::CsvWriter> csv_;
  std::size_t rows_ = 0;
  std::optional<PressureProbe> probe_;
  std::vector<double> refValues_, rhoAvg_;  // scratch, reused every row
};

}  // namespace fipsph
