// The ablation: one scene run with several interface treatments from identical initial
// particles (the same scene, the same lattice; single phase drops the lighter fluids), and a
// side-by-side table of what each treatment did.
#pragma once

#include <string>
#include <vector>

#include "app/run/run.hpp"
#include "strategies/registry.hpp"

namespace fipsph {

struct AblationOptions {
  std::vector<std::string> models = interfaceModelNames();  // every registered treatment
  std::string outDir;                    // DIR/<model>/ per run, DIR/ablation.{csv,md}
  bool progress = true;
  std::vector<std::string> commandLine;
  bool force = false;  // write into a non-empty DIR that is not an ablation folder
};

struct AblationRow {
  std::string model;
  bool ran = false;          // false: the treatment could not be set up (see error)
  std::string error;
  RunSummary summary;
};

// Runs every model; a model that cannot run this scene (e.g. FIP on equal densities) gets a
// row with the reason instead of stopping the others.
std::vector<AblationRow> runAblation(const Scene& scene, const AblationOptions& options);

// The table as Markdown, and as CSV (one row per model, every error and statistic a column).
std::string ablationMarkdown(const Scene& scene, const std::vector<AblationRow>& rows);
std::string ablationCsv(const std::vector<AblationRow>& rows);

}  // namespace fipsph
