#pragma once
// `swarmsim report`: a sweep folder's finished runs summarised per
// parameter combination (summary.csv), interference maps summed over
// repetitions, and figures drawn by tools/plot_report.py (matplotlib).
#include <string>

#include "common/result.h"

namespace swarmsim::experiment {

struct ReportOptions {
  std::string folder;                // a sweep folder (with index.csv)
  std::string map_parameter = "robots";  // interference maps of runs with this value...
  std::string map_value = "18";          // ...of this parameter (E1: N = 18)
  bool figures = true;
};

struct ReportOutcome {
  std::string directory;      // FOLDER/report
  long combinations = 0, runs = 0, maps = 0;
  bool figures_drawn = false;
  std::string figures_note;   // why there are no figures, when there are none
};

Result<ReportOutcome> writeReport(const ReportOptions& options);

}  // namespace swarmsim::experiment
