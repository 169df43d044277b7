#include "experiment/distributed.h"

#include <filesystem>
#include <sstream>

#include "common/files.h"
#include "experiment/run_index.h"
#include "experiment/sweep_runner.h"
#include "simulation/outputs.h"

namespace swarmsim::experiment {

namespace fs = std::filesystem;

namespace {

// Single quotes keep every character but the quote itself.
std::string shellQuoted(const std::string& word) {
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string absolute(const std::string& path) {
  std::error_code ignored;
  return fs::absolute(path, ignored).lexically_normal().string();
}


Result<std::string> jobLines(const SweepDefinition& sweep, const std::string& sweep_folder,
                             const std::string& swarmsim, const std::vector<std::string>& plugins,
                             long& count) {
  if (auto claimed = claimSweepFolder(sweep, sweep_folder, false); !claimed) return claimed.errors();
  std::string lines;
  count = 0;
  for (const auto& run : sweep.runs()) {
    if (readRun(run, runFolder(sweep_folder, run)).status == RunRecord::Status::done) continue;
    lines += runCommand(swarmsim, sweep, run, sweep_folder, plugins) + "\n";
    ++count;
  }
  return lines;
}

}  // namespace

std::string runCommand(const std::string& swarmsim, const SweepDefinition& sweep, const RunSpec& run,
                       const std::string& sweep_folder, const std::vector<std::string>& plugins) {
  std::string command = shellQuoted(absolute(swarmsim)) + " run " + shellQuoted(run.scenario->file);
  for (const auto& plugin : plugins) command += " --plugin " + shellQuoted(absolute(plugin));
  for (const auto& [name, value] : run.parameters) command += " --param " + shellQuoted(name + "=" + value);
  command += " --seed " + std::to_string(run.seed) + " --out " +
             shellQuoted(absolute(runFolder(sweep_folder, run))) + " --no-video --quiet";
  if (sweep.time_limit > 0) command += " --time-limit " + formatNumber(sweep.time_limit);
  if (sweep.memory_limit > 0) command += " --memory-limit " + std::to_string(sweep.memory_limit);
  return command;
}

Result<long> emitJobs(const SweepDefinition& sweep, const std::string& sweep_folder,
                      const std::string& file, const std::string& swarmsim,
                      const std::vector<std::string>& plugins) {
  long count = 0;
  auto lines = jobLines(sweep, sweep_folder, swarmsim, plugins, count);
  if (!lines) return lines.errors();
  if (auto written = simulation::writeAtomically(file, lines.value()); !written) return written.errors();
  return count;
}

Result<long> emitSlurm(const SweepDefinition& sweep, const std::string& sweep_folder,
                       const std::string& dir, const std::string& swarmsim,
                       const std::vector<std::string>& plugins) {
  long count = 0;
  auto lines = jobLines(sweep, sweep_folder, swarmsim, plugins, count);
  if (!lines) return lines.errors();
  std::error_code error;
  fs::create_directories(fs::path(dir) / "logs", error);
  if (error) return fileError(dir, "cannot create the folder: " + error.message());
  const std::string jobs = absolute((fs::path(dir) / "jobs.txt").string());
  if (auto written = simulation::writeAtomically(jobs, lines.value()); !written) return written.errors();
  std::ostringstream script;
  script << "#!/bin/bash\n"
         << "# " << count << " runs of sweep '" << sweep.name << "' into " << absolute(sweep_folder) << ".\n"
         << "# Submit: sbatch " << absolute((fs::path(dir) / "sweep.slurm").string()) << "\n"
         << "# (Clusters cap array sizes: add %K to --array to run K tasks at a time.)\n"
         << "#SBATCH --job-name=" << sweep.name << "\n"
         << "#SBATCH --array=1-" << std::max(1L, count) << "\n"
         << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
         << "#SBATCH --output=" << absolute((fs::path(dir) / "logs").string()) << "/%A_%a.log\n";
  if (sweep.time_limit > 0) script << "#SBATCH --time=" << static_cast<long>(sweep.time_limit / 60 + 1) << "\n";
  script << "set -euo pipefail\n"
         << "line=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" " << shellQuoted(jobs) << ")\n"
         << "eval \"$line\"\n";
  if (auto written = simulation::writeAtomically((fs::path(dir) / "sweep.slurm").string(), script.str()); !written)
    return written.errors();
  return count;
}

Result<CollectReport> collect(const SweepDefinition& sweep, const std::string& sweep_folder,
                              const std::vector<std::string>& sources) {
  for (const auto& source : sources)
    if (!fs::is_directory(fs::path(source) / "runs"))
      return fileError(source, "not a sweep folder: it has no runs/ folder");
  if (auto claimed = claimSweepFolder(sweep, sweep_folder, false); !claimed) return claimed.errors();
  CollectReport report;
  const auto runs = sweep.runs();
  std::vector<RunRecord> records;
  report.total = static_cast<long>(runs.size());
  for (const auto& run : runs) {
    std::vector<fs::path> finished;
    for (const auto& source : sources) {
      const fs::path folder = runFolder(source, run);
      if (readRun(run, folder.string()).status == RunRecord::Status::done) finished.push_back(folder);
    }
    const fs::path destination = runFolder(sweep_folder, run);
    if (finished.empty()) {
      report.missing.push_back(run.id);
    } else {
      bool same = true;
      for (const auto& other : finished)
        same = same && readFile((other / "metrics.json").string()) == readFile((finished.front() / "metrics.json").string());
      if (finished.size() > 1) (same ? report.duplicated : report.conflicting).push_back(run.id);
      if (same && fs::weakly_canonical(finished.front()) != fs::weakly_canonical(destination)) {
        std::error_code error;
        fs::remove_all(destination, error);
        fs::create_directories(destination.parent_path(), error);
        fs::copy(finished.front(), destination, fs::copy_options::recursive, error);
        if (error) return fileError(destination.string(), "cannot copy the run: " + error.message());
      }
      if (same) ++report.collected;
    }
    records.push_back(readRun(run, destination.string()));
  }
  if (auto written = writeIndex(sweep, runs, records, sweep_folder); !written) return written.errors();
  return report;
}

}  // namespace swarmsim::experiment
