#include "experiment/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "common/fnv1a.h"
#include "common/files.h"
#include "common/json.h"
#include "model/tiers.h"
#include "scenario/scenario_loader.h"
#include "simulation/outputs.h"
#include "simulation/run.h"
#include "swarmsim/version.h"

namespace swarmsim::experiment {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

volatile sig_atomic_t stop_requested = 0;
extern "C" void requestStop(int) { stop_requested = 1; }



// The folder's manifest says which sweep it holds; another sweep's folder
// is refused unless the user extends it on purpose.
}  // namespace

Result<bool> claimSweepFolder(const SweepDefinition& sweep, const std::string& out, bool extend) {
  const fs::path manifest = fs::path(out) / "sweep.json";
  std::error_code error;
  if (fs::exists(manifest, error)) {
    const auto parsed = parseJson(readFile(manifest.string()).value_or(""));
    const Json* hash = parsed.value ? parsed.value->find("hash") : nullptr;
    if (!hash) return fileError(manifest.string(), "not a sweep manifest: " + parsed.error);
    if (hash->text != hexHash(sweep.hash) && !extend)
      return fileError(out, "holds the results of a different sweep (" +
                                        (parsed.value->find("file") ? parsed.value->find("file")->text : "?") +
                                        "); use another --out, or --extend to make it this sweep's folder, keeping the runs both share");
  } else if (fs::exists(out, error) && !fs::is_empty(out, error)) {
    return fileError(out, "is not empty and holds no sweep (no sweep.json); choose another --out");
  }
  fs::create_directories(fs::path(out) / "runs", error);
  if (error) return fileError(out, "cannot create the sweep folder: " + error.message());
  if (auto copied = simulation::writeAtomically((fs::path(out) / "sweep.yaml").string(), sweep.text); !copied)
    return copied;
  std::ostringstream json;
  json << "{\n  \"name\": " << jsonQuoted(sweep.name) << ",\n  \"file\": " << jsonQuoted(sweep.file)
       << ",\n  \"hash\": \"" << hexHash(sweep.hash) << "\",\n  \"runs\": " << sweep.runs().size()
       << ",\n  \"swarmsim_version\": \"" << kVersion << "\"\n}\n";
  return simulation::writeAtomically(manifest.string(), json.str());
}

namespace {

// s after its time limit that a run which has not stopped itself is killed.
constexpr double kKillGrace = 10;

std::string describeExit(int status, double limit, bool timed_out) {
  if (timed_out) {
    std::ostringstream out;
    out << "time limit of " << limit << " s exceeded, and the run did not stop within " << kKillGrace
        << " s: killed";
    return out.str();
  }
  if (WIFSIGNALED(status))
    return std::string("crashed: signal ") + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "exit status " + std::to_string(WEXITSTATUS(status));
}

// The last lines a run printed: what it said went wrong.
std::string logTail(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  std::vector<std::string> lines;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i)
    last += (last.empty() ? "" : " / ") + lines[i];
  return last;
}

struct Child {
  pid_t pid;
  std::size_t run;
  Clock::time_point started;
  bool timed_out = false;
};

// How the plugins a finished run used differ from those loaded now, or
// nothing when they are the same files.
std::optional<std::string> pluginChange(const RunRecord& record, const plugins::Catalogue& catalogue) {
  for (const auto& [path, hash] : record.plugins) {
    const plugins::LoadedPlugin* now = catalogue.plugin(path);
    if (!now) return "it used plugin " + path + ", which this sweep does not load";
    if (hexHash(now->hash) != hash)
      return "it used plugin " + path + " with hash " + hash + ", which is now " + hexHash(now->hash);
  }
  return std::nullopt;
}

// In the child: never returns.
[[noreturn]] void childMain(const RunSpec& run, const std::string& folder,
                            plugins::Catalogue* catalogue,
                            const simulation::ResourceLimits& limits, pid_t sweep) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // an orphan must not race a resumed sweep
  if (getppid() != sweep) std::_Exit(4);  // the sweep died before prctl took effect
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  fs::create_directories(folder, ignored);
  const int log = open((fs::path(folder) / "log.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log >= 0) {
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
  }
  int code = 0;
  try {
    const auto done = runOne(run, folder, catalogue, limits);
    if (!done) {
      std::cerr << formatAll(done.errors());
      code = 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "exception: " << e.what() << "\n";
    code = 3;
  }
  std::cerr.flush();
  std::_Exit(code);
}

}  // namespace

Result<bool> runOne(const RunSpec& run, const std::string& folder,
                    plugins::Catalogue* catalogue, const simulation::ResourceLimits& limits) {
  scenario::LoadOptions options;
  options.catalogue = catalogue;
  options.parameters = run.parameters;
  options.seed = run.seed;
  options.model_path = scenario::modelPathFromEnvironment();
  auto built = model::buildRun(run.scenario->file, options);
  if (!built) return built.errors();
  simulation::RunOptions run_options;
  run_options.output_directory = folder;
  run_options.limits = limits;
  return simulation::runToEnd(*built.value(), run_options);
}

Result<SweepSummary> runSweep(const SweepDefinition& sweep, const SweepOptions& options) {
  if (auto claimed = claimSweepFolder(sweep, options.out, options.extend); !claimed)
    return claimed.errors();
  const auto runs = sweep.runs();
  std::vector<RunRecord> records(runs.size());
  std::vector<std::size_t> pending;
  SweepSummary summary;
  summary.total = static_cast<long>(runs.size());
  const plugins::Catalogue& catalogue = options.catalogue ? *options.catalogue : plugins::processCatalogue();
  std::vector<std::string> changed;  // runs made with plugins that changed since
  for (std::size_t i = 0; i < runs.size(); ++i) {
    records[i] = readRun(runs[i], runFolder(options.out, runs[i]));
    if (records[i].status == RunRecord::Status::done)
      if (auto change = pluginChange(records[i], catalogue)) {
        changed.push_back(runs[i].id + ": " + *change);
        if (options.redo_changed_plugins) {
          records[i].status = RunRecord::Status::corrupt;
          records[i].message = *change;
        }
      }
    const auto status = records[i].status;
    if (status == RunRecord::Status::done || (status == RunRecord::Status::failed && !options.retry_failed)) {
      ++summary.skipped;
      (status == RunRecord::Status::done ? summary.done : summary.failed) += 1;
    } else {
      if (status == RunRecord::Status::corrupt) summary.redone.push_back(runs[i].id + ": " + records[i].message);
      pending.push_back(i);
    }
  }
  if (!changed.empty() && !options.redo_changed_plugins) {
    std::string list;
    for (std::size_t k = 0; k < changed.size() && k < 5; ++k) list += "\n  " + changed[k];
    if (changed.size() > 5) list += "\n  ... and " + std::to_string(changed.size() - 5) + " more";
    return fileError(options.out, std::to_string(changed.size()) +
                                      " finished runs were made with a plugin that has changed since, and "
                                      "would be mixed with runs of the plugin as it is now:" + list +
                                      "\nrun them again with --redo-changed, or give another --out");
  }
  const int jobs = options.jobs > 0 ? options.jobs
                                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  stop_requested = 0;
  struct sigaction action {}, old_int {}, old_term {};
  action.sa_handler = requestStop;
  sigaction(SIGINT, &action, &old_int);
  sigaction(SIGTERM, &action, &old_term);

  const auto start = Clock::now();
  std::vector<Child> children;
  std::size_t next = 0;
  const auto report = [&]() {
    if (!options.progress) return;
    SweepProgress p;
    p.total = summary.total;
    p.done = summary.done;
    p.failed = summary.failed;
    p.skipped = summary.skipped;
    p.running = static_cast<long>(children.size());
    p.elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    options.progress(p);
  };
  auto last_report = Clock::now() - std::chrono::seconds(1);
  while ((next < pending.size() || !children.empty()) && !stop_requested) {
    while (next < pending.size() && static_cast<int>(children.size()) < jobs) {
      const std::size_t i = pending[next++];
      const std::string folder = runFolder(options.out, runs[i]);
      std::cout.flush();
      std::cerr.flush();
      const pid_t sweep_pid = getpid();
      const pid_t pid = fork();
      if (pid == 0)
        childMain(runs[i], folder, options.catalogue, {sweep.time_limit, sweep.memory_limit}, sweep_pid);
      if (pid < 0) return fileError(options.out, std::string("cannot start a run: ") + std::strerror(errno));
      children.push_back({pid, i, Clock::now()});
    }
    int status = 0;
    const pid_t ended = waitpid(-1, &status, WNOHANG);
    if (ended > 0) {
      const auto child = std::find_if(children.begin(), children.end(),
                                      [&](const Child& c) { return c.pid == ended; });
      if (child == children.end()) continue;
      const std::size_t i = child->run;
      const std::string folder = runFolder(options.out, runs[i]);
      records[i] = readRun(runs[i], folder);
      if (records[i].status == RunRecord::Status::done) {
        ++summary.done;
      } else if (WIFSIGNALED(status) && !child->timed_out &&
                 (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) {
        // Ctrl-C reaches every process of the group, and a run may die of it
        // before this one's handler runs: an interruption, not a failure.
        stop_requested = 1;
      } else if (!stop_requested) {
        const std::string reason = describeExit(status, sweep.time_limit, child->timed_out);
        const std::string tail = logTail(fs::path(folder) / "log.txt");
        records[i].status = RunRecord::Status::failed;
        records[i].message = reason + (tail.empty() ? "" : ": " + tail);
        std::ostringstream json;
        json << "{\n  \"run\": " << jsonQuoted(runs[i].id) << ",\n  \"seed\": " << runs[i].seed
             << ",\n  \"reason\": " << jsonQuoted(records[i].message) << "\n}\n";
        // Unwritten, the run reads as missing when the sweep resumes, and runs again.
        if (auto written = simulation::writeAtomically((fs::path(folder) / "failure.json").string(), json.str());
            !written)
          records[i].message += " (and failure.json could not be written: " + written.errors().front().message + ")";
        ++summary.failed;
      }
      children.erase(child);
      continue;
    }
    const auto now = Clock::now();
    // A run stops itself at its time limit; one stuck inside a step is killed.
    for (auto& c : children)
      if (sweep.time_limit > 0 && !c.timed_out &&
          std::chrono::duration<double>(now - c.started).count() > sweep.time_limit + kKillGrace) {
        kill(c.pid, SIGKILL);
        c.timed_out = true;
      }
    if (now - last_report > std::chrono::milliseconds(200)) {
      report();
      last_report = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (stop_requested) {
    summary.interrupted = true;
    for (const auto& c : children) kill(c.pid, SIGKILL);
    for (const auto& c : children) {
      waitpid(c.pid, nullptr, 0);
      // It may have written its metrics.json before it was stopped.
      records[c.run] = readRun(runs[c.run], runFolder(options.out, runs[c.run]));
      if (records[c.run].status == RunRecord::Status::done) ++summary.done;
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  report();
  if (auto written = writeIndex(sweep, runs, records, options.out); !written) return written.errors();
  return summary;
}

}  // namespace swarmsim::experiment
