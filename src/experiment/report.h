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
  // Allocation over time (timeseries/, allocation figures) is averaged for
  // sweeps of at most this many combinations: reading every run's whole
  // timeseries.csv is the slow part of a report (E1's full sweep has 160).
  long timeseries_limit = 32;
};

struct ReportOutcome {
  std::string directory;      // FOLDER/report
  long combinations = 0, runs = 0, maps = 0;
  bool figures_drawn = false;
  std::string figures_note;   // why there are no figures, when there are none
  std::string timeseries_note;  // why allocation over time was skipped, when it was
};

Result<ReportOutcome> writeReport(const ReportOptions& options);

}  // namespace swarmsim::experiment
