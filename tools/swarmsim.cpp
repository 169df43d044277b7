// swarmsim: the command-line program. Thin: parses arguments, calls the
// library, reports. Exit status 0 = success, 1 = a run failed, 2 = bad input
// (command line, scenario, model).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "behaviours/builtin_controllers.h"
#include "common/install_paths.h"
#include "plugins/catalogue.h"
#include "robots/device.h"
#include "robots/model_loader.h"
#include "scenario/scenario_loader.h"
#include "experiment/distributed.h"
#include "model/prediction.h"
#include "model/tiers.h"
#include "experiment/report.h"
#include "experiment/sweep_runner.h"
#include "simulation/capture.h"
#include "recording/recording.h"
#include "rendering/frame_outputs.h"
#include "rendering/media_request.h"
#include "simulation/decision_trace.h"
#include "simulation/outputs.h"
#include "simulation/prepared_scenario.h"
#include "simulation/run.h"
#include "simulation/watchdog.h"
#include "swarmsim/version.h"
#include "trace/host.h"

namespace {

using namespace swarmsim;

constexpr int kOk = 0, kRunFailed = 1, kBadInput = 2;

// The overview's end; its list of commands comes from the table below.
const char* kOverviewEnd = R"(
swarmsim COMMAND --help gives a command's options. Every command that reads
scenarios takes --plugin LIBRARY (repeatable) to load a plugin's controllers
and observers; SWARMSIM_PLUGIN_PATH (colon-separated libraries or folders)
loads more for every command (docs/sdk.md).
)";

const char* kPluginOption = R"(
  --plugin LIBRARY    load a plugin's controllers and observers (repeatable)
)";

const char* kVideoOptions = R"(
video options (`run`: the scenario's outputs.video block gives the defaults,
else, and for `render`, the ones shown):
  --camera NAME       top (default), perspective, orbit, follow:ID, or a camera
                      the scenario names under `cameras`
  --size WxH          pixels, even for videos (default 1280x720)
  --fps N             video frames per second (default 25)
  --speed S           simulated seconds per video second (default 10)
  --from T, --to T    the part of the run to show, in simulated seconds
)";

const std::string kRunUsage = std::string(R"(usage: swarmsim run SCENARIO [--param NAME=VALUE]... [--seed N] [--out DIR]
                    [--video FILE | --no-video] [--record FILE] [--snapshot TIME:FILE]...
                    [--time-limit S] [--memory-limit MB] [--trace IDS FILE] [--plugin LIBRARY]...
                    [VIDEO OPTIONS] [--quiet]

Runs SCENARIO to its end and writes into DIR (default results/NAME-seedN):
  metrics.json            P, P/N, T_int, T_part, C, seed, scenario hash, version
  timeseries.csv          robots per subtask, carrying, delivered, per step
  interference_map.csv    obstacle perceptions in cells (docs/outputs.md)
  robots.csv              per robot: time per subtask, switches, specialisation,
                          time assembled, grips made and broken, mean t_TSD
  switches.csv            every task-switching interval (t_TSD)
  scenario.resolved.yaml  the scenario with every parameter substituted
  video.mp4               when the scenario has an outputs.video block

  --param NAME=VALUE  override a parameter the scenario declares (repeatable)
  --seed N            override the scenario's seed
  --out DIR           output folder
  --video FILE        write an H.264 MP4 of the run to FILE
  --no-video          skip the scenario's outputs.video block
  --record FILE       keep a recording of every step, for swarmsim render
  --snapshot T:FILE   write a PNG still at simulated time T s (repeatable)
  --time-limit S      stop the run after S s of wall-clock time (exit status 1,
                      no results); a step that hangs is stopped 5 s later
  --memory-limit MB   stop the run once it holds more than MB megabytes
  --trace IDS FILE    write robots IDS' readings and commands of every control
                      step to FILE as JSON lines (IDS: 0,3,... or all), for
                      swarmsim host (docs/sdk.md)
  --quiet             no progress display
)") + kPluginOption + kVideoOptions;

const std::string kRenderUsage = std::string(R"(usage: swarmsim render RECORDING [--video FILE] [--snapshot TIME:FILE]...
                       [VIDEO OPTIONS] [--quiet]

Renders a recording made with `swarmsim run --record` again, with any
camera, size, speed or time window, without simulating.
)") + kVideoOptions;
const std::string kSweepUsage = std::string(R"(usage: swarmsim sweep SWEEP [--jobs N] [--out DIR] [--extend] [--retry-failed] [--redo-changed] [--quiet]
       swarmsim sweep SWEEP [--out DIR] --emit-jobs FILE | --emit-slurm JOBDIR

Runs every run of SWEEP (scenarios x parameter grid x repetitions), N at a
time (default: one per core), each in its own process, into
DIR/runs/SCENARIO/PARAMETERS/rep-NNN/ (DIR defaults to the sweep's `out`).
Finished runs are kept: the same command again resumes where it stopped.
DIR/index.csv lists every run with its seed, status and key metrics.

  --jobs N        runs at a time
  --out DIR       the sweep folder
  --extend        take over a folder made by a different sweep file, keeping the runs both share
  --retry-failed  run failed runs again (by default they stay failed)
  --redo-changed  run again the finished runs made with a plugin that has
                  changed since (by default the sweep refuses to mix them)
  --quiet         no progress display
  --emit-jobs FILE     run nothing; write one `swarmsim run` command per
                       unfinished run to FILE, for `parallel < FILE` (GNU
                       parallel; add --sshloginfile HOSTS for many hosts)
  --emit-slurm JOBDIR  run nothing; write JOBDIR/jobs.txt and an array job
                       JOBDIR/sweep.slurm for `sbatch`

Exit status: 0 all runs done, 1 some failed, 2 bad input, 130 interrupted.
)") + kPluginOption;

const std::string kReportUsage = R"(usage: swarmsim report DIR [--map PARAMETER=VALUE] [--timeseries N] [--no-figures]

Summarises the finished runs of the sweep folder DIR into DIR/report/:
  summary.csv   per scenario and parameter combination: runs, and for every
                metric its mean, sd, 95 % confidence interval on the mean
                (half-width and bounds, Student's t)
  maps/         interference maps summed over the runs with PARAMETER=VALUE
                (default robots=18), one per scenario and other parameters
  timeseries/   for sequential tasks: r(t), storer share and share of prey
                gathered per combination, mean and 95 % band over the runs;
                only for sweeps of at most N combinations (default 32)
  figures/      PNG and SVG: P and P/N vs N with 95 % bands, strategy cost
                C = T_int + T_part as stacked bars, the interference maps,
                r(t) and the share gathered with r_t marked
                (needs Debian's python3-matplotlib; without it the CSVs are
                still written)
)";

const std::string kCollectUsage = R"(usage: swarmsim collect SWEEP --out DIR SOURCE...

Merges the run folders of SWEEP found in the sweep folders SOURCE... (e.g.
copied back from several machines) into the sweep folder DIR, checks every
run's results against its seed and parameters, writes DIR/index.csv and
reports the runs that are missing, duplicated or conflicting.
Exit status: 0 complete, 1 runs missing or conflicting, 2 bad input.
)";

const std::string kModelUsage = std::string(R"(usage: swarmsim model SCENARIO [--param NAME=VALUE]... [--json] [--timeseries FILE]

Prints tier 1 of the sequential-task experiments (docs/model.md): the flow
balance of harvesters and storers along the arena, with the best
storer/harvester ratio r_t and the delivery rate it allows without
interference or waiting; then the mean-field allocation dynamics under the
scenario's switching rule: the settled ratio, P and the convergence time.
Runs no simulation; answers in milliseconds.

  --json             print the numbers as one JSON object instead
  --timeseries FILE  write the dynamics, a row per sample, as CSV
)") + kPluginOption;

const std::string kValidateUsage = std::string(R"(usage: swarmsim validate SCENARIO [--param NAME=VALUE]... [--seed N]
       swarmsim validate MODEL.urdf

Loads SCENARIO, its robot models and controllers, and places its robots;
reports every error with file, line, column and key, and exits 2 if there is
any; runs nothing. Given a .urdf, loads that robot model alone and says what
body it makes (docs/models.md).
)") + kPluginOption;

const std::string kGraphUsage = std::string(R"(usage: swarmsim graph SCENARIO [--param NAME=VALUE]...

Prints the scenario's task dependency graph (its `tasks`, docs/tasks.md) as
Graphviz DOT, led by comments giving the mission in the spec's notation, each
composite task's definition, rank and constraints, and the graph's rank:
  swarmsim graph SCENARIO | dot -Tpng -o tasks.png
Exits 2 if the scenario has errors or declares no task graph.
)") + kPluginOption;

const std::string kListUsage = std::string(R"(usage: swarmsim list [--plugin LIBRARY]...

Lists robot models found in the model path, and every sensor, actuator,
controller and observer type with its parameters and a one-line
description; a plugin's types under the library they come from.
)") + kPluginOption;

struct Arguments {
  std::string scenario;
  std::map<std::string, std::string> parameters;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::optional<std::string> record;
  std::optional<std::pair<std::string, std::string>> trace;  // --trace IDS FILE
  rendering::MediaChoices media;
  int jobs = 0;
  bool extend = false, retry_failed = false, redo_changed = false;
  std::string map_parameter = "robots", map_value = "18";
  long timeseries_limit = experiment::ReportOptions{}.timeseries_limit;
  std::optional<std::string> emit_jobs, emit_slurm;
  std::vector<std::string> sources;  // collect
  std::vector<std::string> plugins;  // --plugin
  bool figures = true;
  bool json = false;                      // model
  std::optional<std::string> timeseries;  // model
  simulation::ResourceLimits limits;  // run
  bool quiet = false;
  bool help = false;
  std::vector<std::string> words;  // host: its arguments, as given
};

[[noreturn]] void badUsage(const std::string& message, const std::string& usage) {
  std::cerr << "swarmsim: " << message << "\n\n" << usage;
  std::exit(kBadInput);
}

// Loads, checks and builds the run (models, controllers, robot placement):
// everything that can fail because of the input.
std::unique_ptr<simulation::SwarmRun> build(const Arguments& a) {
  scenario::LoadOptions options;
  options.parameters = a.parameters;
  options.seed = a.seed;
  options.model_path = scenario::modelPathFromEnvironment();
  auto built = model::buildRun(a.scenario, options);
  if (!built) {
    std::cerr << formatAll(built.errors());
    return nullptr;
  }
  return std::move(built.value());
}

class Progress {
 public:
  explicit Progress(bool show) : show_(show), start_(std::chrono::steady_clock::now()) {}
  void operator()(long done, long total) {
    if (!show_) return;
    const double elapsed = seconds();
    if (done < total && elapsed - last_ < 0.2) return;
    last_ = elapsed;
    const double fraction = static_cast<double>(done) / total;
    const int filled = static_cast<int>(fraction * 30);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r[%-30s] %3.0f%%  step %ld/%ld  %.1f s elapsed, ETA %.1f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(), 100 * fraction, done,
                 total, elapsed, eta);
    if (done >= total) std::fputc('\n', stderr);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  bool show_;
  std::chrono::steady_clock::time_point start_;
  double last_ = -1;
};

// The video, stills and recording a run was asked for; all files are opened
// before the run starts, so that a bad path costs no simulation time.
struct RunMedia {
  std::unique_ptr<rendering::FrameOutputs> frames;
  std::unique_ptr<recording::RecordingWriter> recording;
  std::unique_ptr<simulation::CaptureObserver> capture;
  std::vector<std::string> files;  // what it writes
};

std::optional<RunMedia> runMedia(const Arguments& a, const simulation::Simulation& simulation,
                                 const std::string& out) {
  const auto& definition = simulation.scenario().definition;
  std::error_code ignored;
  const bool out_existed = std::filesystem::exists(out, ignored);
  const auto fail = [&](const Diagnostics& errors) -> std::optional<RunMedia> {
    std::cerr << formatAll(errors);
    if (!out_existed) std::filesystem::remove(out, ignored);  // only if still empty
    return std::nullopt;
  };
  RunMedia media;
  std::vector<recording::FrameSink*> sinks;
  const auto scene = simulation::captureScene(simulation);
  const double length = definition.control_steps * definition.world.physics.control_step;
  auto request = rendering::resolveMedia(scene, definition.outputs.video, out, a.media, 0, length);
  if (!request) return fail(request.errors());
  std::vector<std::pair<std::string, std::string>> files;
  if (request->video) files.emplace_back("--video", request->video->path);
  if (a.record) files.emplace_back("--record", *a.record);
  for (const auto& still : request->snapshots) files.emplace_back("--snapshot", still.path);
  if (const auto same = rendering::sameFiles(files); !same.empty()) return fail(same);
  if (a.record) {
    // Its folder is made, as --out's is: a recording may go into the run's.
    std::error_code ignored;
    if (const auto folder = std::filesystem::path(*a.record).parent_path(); !folder.empty())
      std::filesystem::create_directories(folder, ignored);
    if (auto problem = rendering::unwritable(*a.record))
      return fail({Diagnostic{{"command line", 0, 0, "--record"}, *problem}});
  }
  if (request->video)
    if (auto ready = simulation::prepareOutputDirectory(out); !ready) return fail(ready.errors());
  if (!request->empty()) {
    auto frames = rendering::FrameOutputs::create(scene, request->video, request->snapshots);
    if (!frames) return fail(frames.errors());
    media.frames = std::move(frames.value());
    sinks.push_back(media.frames.get());
  }
  if (a.record) {
    auto writer = recording::RecordingWriter::create(*a.record, scene);
    if (!writer) return fail(writer.errors());
    media.recording = std::move(writer.value());
    sinks.push_back(media.recording.get());
  }
  if (!sinks.empty()) media.capture = std::make_unique<simulation::CaptureObserver>(simulation, sinks);
  for (const auto& [option, path] : files) media.files.push_back(path);
  return media;
}

// Videos and recordings film bodies: the physics tier's.
std::optional<RunMedia> mediaOf(const Arguments& a, const simulation::SwarmRun& run,
                                const std::string& out) {
  const auto& definition = run.scenario().definition;
  if (definition.tier == scenario::Tier::physics)
    return runMedia(a, static_cast<const simulation::Simulation&>(run), out);
  const char* problem = "the abstract tier has no bodies to film";
  if (a.media.video || !a.media.snapshots.empty() || a.record) {
    std::cerr << formatAll({Diagnostic{{"command line", 0, 0, a.record ? "--record" : "--video"},
                                       problem}});
    return std::nullopt;
  }
  if (definition.outputs.video && !a.media.no_video && !a.quiet)
    std::cerr << "note: no video: " << problem << "\n";
  return RunMedia{};
}

int run(const Arguments& a) {
  const auto simulation = build(a);
  if (!simulation) return kBadInput;
  const auto& definition = simulation->scenario().definition;
  const std::string out = a.out.empty() ? "results/" + definition.name + "-seed" +
                                              std::to_string(definition.seed)
                                        : a.out;
  auto media = mediaOf(a, *simulation, out);
  if (!media) return kBadInput;
  std::unique_ptr<simulation::DecisionTrace> trace;
  if (a.trace) {
    if (definition.tier != scenario::Tier::physics) {
      std::cerr << formatAll({Diagnostic{{"command line", 0, 0, "--trace"},
                                         "the abstract tier has no controllers to trace"}});
      return kBadInput;
    }
    auto& physics = static_cast<simulation::Simulation&>(*simulation);
    auto ids = simulation::tracedRobots(a.trace->first, definition.robotCount());
    auto made = ids ? simulation::DecisionTrace::create(physics, a.trace->second, *ids)
                    : Result<std::unique_ptr<simulation::DecisionTrace>>(ids.errors());
    if (!made) {
      std::cerr << formatAll(made.errors());
      return kBadInput;
    }
    trace = std::move(made.value());
    media->files.push_back(a.trace->second);
  }
  Progress progress(!a.quiet && isatty(STDERR_FILENO));
  simulation::RunOptions options;
  options.output_directory = out;
  options.limits = a.limits;
  options.progress = std::ref(progress);
  if (media->capture) options.observers.push_back(media->capture.get());
  if (trace) options.observers.push_back(trace.get());
  options.discard_on_failure = media->files;
  const auto result = simulation::runToEnd(*simulation, options);
  if (!result) {
    std::cerr << formatAll(result.errors());
    return kRunFailed;
  }
  for (const auto& fault : simulation->metrics().physicsFaults())
    std::cerr << "warning: the physics broke down, the robot left the world: "
              << simulation::describe(fault) << "\n";
  if (!a.quiet) {
    std::fprintf(stderr, "%s: %ld robots, %ld steps in %.2f s, results in %s\n",
                 definition.name.c_str(), definition.robotCount(), definition.control_steps,
                 progress.seconds(), out.c_str());
    if (media->frames && media->frames->videoFramesWritten() > 0)
      std::fprintf(stderr, "video: %ld frames\n", media->frames->videoFramesWritten());
  }
  return kOk;
}

int render(const Arguments& a) {
  auto opened = recording::Recording::open(a.scenario);
  if (!opened) {
    std::cerr << formatAll(opened.errors());
    return kBadInput;
  }
  const auto& recording = opened.value();
  const auto& scene = recording.scene();
  const double first = recording.firstStep() * scene.control_step;
  const double last = recording.lastStep() * scene.control_step;
  auto request = rendering::resolveMedia(scene, std::nullopt, "", a.media, first, last);
  if (!request) {
    std::cerr << formatAll(request.errors());
    return kBadInput;
  }
  std::vector<std::pair<std::string, std::string>> files{{"the recording", a.scenario}};
  if (request->video) files.emplace_back("--video", request->video->path);
  for (const auto& still : request->snapshots) files.emplace_back("--snapshot", still.path);
  if (const auto same = rendering::sameFiles(files); !same.empty()) {
    std::cerr << formatAll(same);
    return kBadInput;
  }
  auto frames = rendering::FrameOutputs::create(scene, request->video, request->snapshots);
  if (!frames) {
    std::cerr << formatAll(frames.errors());
    return kBadInput;
  }
  // Decode only the part of the recording that something shows.
  double from = last, to = first;
  if (const auto& video = request->video) {
    from = video->from;
    to = video->to >= 0 ? video->to : last;
  }
  for (const auto& still : request->snapshots) {
    from = std::min(from, still.time);
    to = std::max(to, still.time);
  }
  Progress progress(!a.quiet && isatty(STDERR_FILENO));
  const long total = std::max(1L, frames.value()->videoFramesUpTo(to));
  auto cursor = recording.cursor();
  cursor.seek(static_cast<long>(std::floor(from / scene.control_step + 1e-9)));
  do {
    if (auto added = frames.value()->add(cursor.frame()); !added) {
      std::cerr << formatAll(added.errors());
      return kRunFailed;
    }
    progress(std::min(total, frames.value()->videoFramesWritten()), total);
  } while (cursor.frame().step * scene.control_step < to - 1e-9 && cursor.next());
  if (auto finished = frames.value()->finish(); !finished) {
    std::cerr << formatAll(finished.errors());
    return kRunFailed;
  }
  progress(total, total);
  if (!a.quiet && request->video)
    std::fprintf(stderr, "%s: %ld frames in %.2f s\n", request->video->path.c_str(),
                 frames.value()->videoFramesWritten(), progress.seconds());
  return kOk;
}

std::string duration(double seconds) {
  char text[32];
  const long s = std::lround(seconds);
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

int sweep(const Arguments& a) {
  auto definition = experiment::loadSweep(a.scenario);
  if (!definition) {
    std::cerr << formatAll(definition.errors());
    return kBadInput;
  }
  experiment::SweepOptions options;
  options.out = !a.out.empty() ? a.out : !definition->out.empty() ? definition->out
                                                                  : "results/" + definition->name;
  if (a.emit_jobs || a.emit_slurm) {
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    auto emitted = a.emit_jobs
                       ? experiment::emitJobs(*definition, options.out, *a.emit_jobs, self, a.plugins)
                       : experiment::emitSlurm(*definition, options.out, *a.emit_slurm, self, a.plugins);
    if (!emitted) {
      std::cerr << formatAll(emitted.errors());
      return kBadInput;
    }
    if (!a.quiet)
      std::fprintf(stderr, "%ld commands in %s; afterwards: swarmsim collect %s --out %s FOLDERS...\n",
                   emitted.value(),
                   a.emit_jobs ? a.emit_jobs->c_str() : (*a.emit_slurm + "/jobs.txt").c_str(),
                   a.scenario.c_str(), options.out.c_str());
    return kOk;
  }
  options.jobs = a.jobs;
  options.extend = a.extend;
  options.retry_failed = a.retry_failed;
  options.redo_changed_plugins = a.redo_changed;
  const bool show = !a.quiet && isatty(STDERR_FILENO);
  options.progress = [&](const experiment::SweepProgress& p) {
    if (!show) return;
    const long finished = p.done + p.failed;
    const long fresh = finished - p.skipped;
    const long remaining = p.total - finished;
    const double eta = fresh > 0 ? p.elapsed / fresh * remaining : 0;
    const int filled = static_cast<int>(30.0 * finished / std::max(1L, p.total));
    std::fprintf(stderr, "\r[%-30s] %ld/%ld done, %ld failed, %ld running, %ld left, %s elapsed, ETA %s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(), p.done, p.total,
                 p.failed, p.running, remaining, duration(p.elapsed).c_str(),
                 fresh > 0 ? duration(eta).c_str() : "?");
  };
  const auto summary = experiment::runSweep(*definition, options);
  if (show) std::fputc('\n', stderr);
  if (!summary) {
    std::cerr << formatAll(summary.errors());
    return kBadInput;
  }
  if (!a.quiet)
    std::fprintf(stderr, "%s: %ld runs, %ld done (%ld from before), %ld failed%s; index in %s/index.csv\n",
                 definition->name.c_str(), summary->total, summary->done, summary->skipped,
                 summary->failed, summary->interrupted ? ", interrupted" : "", options.out.c_str());
  if (!a.quiet && !summary->redone.empty()) {
    std::fprintf(stderr, "%zu runs had broken results and were run again:\n", summary->redone.size());
    for (const auto& line : summary->redone) std::fprintf(stderr, "  %s\n", line.c_str());
  }
  if (summary->interrupted) return 130;
  return summary->failed > 0 ? kRunFailed : kOk;
}

// The scenario with the command line's parameters; its errors are printed.
std::optional<scenario::ScenarioDefinition> loadDefinition(const Arguments& a) {
  scenario::LoadOptions options;
  options.parameters = a.parameters;
  options.model_path = scenario::modelPathFromEnvironment();
  auto definition = scenario::loadScenario(a.scenario, options);
  if (definition) return std::move(*definition);
  std::cerr << formatAll(definition.errors());
  return std::nullopt;
}

int predict(const Arguments& a) {
  const auto definition = loadDefinition(a);
  if (!definition) return kBadInput;
  const auto prediction = model::predict(*definition);
  if (!prediction) {
    std::cerr << formatAll(prediction.errors());
    return kBadInput;
  }
  if (a.timeseries)
    if (auto written = simulation::writeAtomically(*a.timeseries, model::dynamicsCsv(*prediction));
        !written) {
      std::cerr << formatAll(written.errors());
      return kBadInput;
    }
  std::cout << (a.json ? model::predictionJson(*prediction, *definition)
                       : model::describe(*prediction, *definition));
  return kOk;
}

int graph(const Arguments& a) {
  const auto definition = loadDefinition(a);
  if (!definition) return kBadInput;
  if (definition->tasks.empty()) {
    std::cerr << a.scenario << ": declares no task graph (a `tasks` mapping, docs/tasks.md)\n";
    return kBadInput;
  }
  std::cout << tasks::dot(definition->tasks, definition->name);
  return kOk;
}

int collect(const Arguments& a) {
  auto definition = experiment::loadSweep(a.scenario);
  if (!definition) {
    std::cerr << formatAll(definition.errors());
    return kBadInput;
  }
  const auto report = experiment::collect(*definition, a.out, a.sources);
  if (!report) {
    std::cerr << formatAll(report.errors());
    return kBadInput;
  }
  const auto list = [](const char* what, const std::vector<std::string>& ids) {
    if (ids.empty()) return;
    std::fprintf(stderr, "%zu %s:\n", ids.size(), what);
    for (std::size_t i = 0; i < ids.size() && i < 20; ++i) std::fprintf(stderr, "  %s\n", ids[i].c_str());
    if (ids.size() > 20) std::fprintf(stderr, "  ... and %zu more (see index.csv)\n", ids.size() - 20);
  };
  std::fprintf(stderr, "%s: %ld of %ld runs collected into %s\n", definition->name.c_str(),
               report->collected, report->total, a.out.c_str());
  list("missing (no source finished them)", report->missing);
  list("conflicting (different results in several sources; not collected)", report->conflicting);
  list("duplicated (same results in several sources)", report->duplicated);
  return report->missing.empty() && report->conflicting.empty() ? kOk : kRunFailed;
}

int report(const Arguments& a) {
  experiment::ReportOptions options;
  options.folder = a.scenario;
  options.map_parameter = a.map_parameter;
  options.map_value = a.map_value;
  options.figures = a.figures;
  options.timeseries_limit = a.timeseries_limit;
  const auto outcome = experiment::writeReport(options);
  if (!outcome) {
    std::cerr << formatAll(outcome.errors());
    return kBadInput;
  }
  std::fprintf(stderr, "%s: %ld runs in %ld combinations, %ld interference maps%s%s\n",
               outcome->directory.c_str(), outcome->runs, outcome->combinations, outcome->maps,
               outcome->figures_drawn ? ", figures in " : "",
               outcome->figures_drawn ? (outcome->directory + "/figures").c_str() : "");
  if (!outcome->figures_drawn) std::fprintf(stderr, "%s\n", outcome->figures_note.c_str());
  if (!outcome->timeseries_note.empty()) std::fprintf(stderr, "%s\n", outcome->timeseries_note.c_str());
  return kOk;
}

// What body a model makes, in a few words.
std::string bodyOf(const robots::RobotModel& model) {
  const world::BodySpec& b = model.body;
  if (b.flight.present) return "a flying body (the eye-bot's)";
  if (b.climbing.present) return "a climbing body (the hand-bot's)";
  if (!b.articulated) {
    const bool drives = std::any_of(model.actuators.begin(), model.actuators.end(), [](const auto& d) {
      return d.type == device_types::kDifferentialDrive;
    });
    return drives ? "the foot-bot's tuned wheeled body (treels)" : "one rigid body";
  }
  const auto& spec = *b.articulated;
  std::string text = "links and joints: " + std::to_string(spec.links.size()) + " rigid parts, " +
                     std::to_string(spec.joints.size()) + " movable joints";
  if (spec.fixed_base) text += ", fixed to the world";
  if (!spec.left_wheels.empty())
    text += ", driving on " + std::to_string(spec.left_wheels.size() + spec.right_wheels.size()) + " wheels";
  return text;
}

int validateModel(const std::string& path) {
  const auto model = robots::loadRobotModel(path, robots::builtinDevices());
  if (!model) {
    std::cerr << formatAll(model.errors());
    return kBadInput;
  }
  std::cout << path << ": ok (robot " << model->name << ", " << formatNumber(model->body.mass) << " kg, "
            << bodyOf(*model) << ")\n";
  return kOk;
}

int validate(const Arguments& a) {
  if (a.scenario.ends_with(".urdf")) return validateModel(a.scenario);
  const auto simulation = build(a);
  if (!simulation) return kBadInput;
  const auto& d = simulation->scenario().definition;
  std::cout << a.scenario << ": ok (" << d.name << ", " << d.robotCount() << " robots, "
            << d.control_steps << " control steps)\n";
  return kOk;
}

// Each type of `registry` from `origin` (empty: swarmsim's own), under
// `heading`, `indent` further in.
template <class R>
void listTypes(const std::string& heading, const R& registry, const std::string& origin = {},
               const std::string& indent = {}) {
  bool any = false;
  for (const auto& type : registry.types()) {
    if (type.origin != origin) continue;
    if (!any) std::cout << indent << heading << ":\n";
    any = true;
    std::cout << indent << "  " << type.name << ": " << type.description << "\n";
    for (const auto& p : type.params)
      std::cout << indent << "      " << p.name << " (" << p.type << ", " << p.range_text
                << ", default " << (p.default_text.empty() ? "none" : p.default_text)
                << "): " << p.description << "\n";
  }
}

int list(const Arguments&) {
  std::cout << "robot models:\n";
  auto dirs = scenario::modelPathFromEnvironment();
  dirs.push_back((dataDirectory() / "models" / "urdf").string());
  for (const auto& dir : dirs) {
    std::error_code error;
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir, error))
      if (entry.path().extension() == ".urdf") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const auto& name : names) std::cout << "  " << name << "  (" << dir << ")\n";
  }
  const auto devices = robots::builtinDevices();
  listTypes("sensors", devices.sensors);
  listTypes("actuators", devices.actuators);
  const plugins::Catalogue& catalogue = plugins::processCatalogue();
  listTypes("controllers", catalogue.controllers());
  listTypes("observers", catalogue.observers());
  for (const plugins::LoadedPlugin& plugin : catalogue.plugins()) {
    std::cout << "plugin " << plugins::describe(plugin) << ":\n";
    if (plugin.controllers.empty() && plugin.observers.empty()) std::cout << "  (registers nothing)\n";
    listTypes("controllers", catalogue.controllers(), plugin.path, "  ");
    listTypes("observers", catalogue.observers(), plugin.path, "  ");
  }
  return kOk;
}

// SWARMSIM_PLUGIN_PATH's plugins, the installed ones, then the command
// line's; false (errors printed) when one cannot be loaded.
bool loadPlugins(const Arguments& a) {
  const auto loaded = plugins::processCatalogue().loadForEveryScenario(a.plugins);
  if (!loaded) std::cerr << formatAll(loaded.errors());
  return loaded.ok();
}

// --- the command line --------------------------------------------------------

// The words an option was given; its checks refuse them with the command's
// usage, naming the option.
struct OptionValues {
  std::string_view option;
  std::vector<std::string> words;
  const std::string& usage;

  const std::string& text() const { return words.front(); }
  [[noreturn]] void refuse(const std::string& expected) const {
    badUsage(std::string(option) + " expects " + expected + ", got '" + text() + "'", usage);
  }
  double number(const std::string& expected = "a number") const {
    const auto number = parseNumber(text());
    if (!number) refuse(expected);
    return *number;
  }
  long integer(long min, long max, const std::string& expected) const {
    const auto integer = parseInteger(text());
    if (!integer || *integer < min || *integer > max) refuse(expected);
    return *integer;
  }
  std::pair<std::string, std::string> pair(const std::string& expected) const {
    const auto equals = text().find('=');
    if (equals == std::string::npos || equals == 0) refuse(expected);
    return {text().substr(0, equals), text().substr(equals + 1)};
  }
};

// An option: its name, how many words follow it, what it sets.
struct Option {
  std::string_view name;
  int values = 0;
  void (*read)(Arguments&, const OptionValues&);
};
using Options = std::vector<Option>;

constexpr long kUnbounded = std::numeric_limits<long>::max();

const Option kPlugin{"--plugin", 1, [](Arguments& a, const OptionValues& v) { a.plugins.push_back(v.text()); }};
const Option kOut{"--out", 1, [](Arguments& a, const OptionValues& v) { a.out = v.text(); }};
const Option kQuiet{"--quiet", 0, [](Arguments& a, const OptionValues&) { a.quiet = true; }};

// The commands that read a scenario.
const Options kScenarioOptions{
    {"--param", 1, [](Arguments& a, const OptionValues& v) {
       const auto [name, value] = v.pair("NAME=VALUE");
       a.parameters[name] = value;
     }},
    kPlugin,
    {"--seed", 1, [](Arguments& a, const OptionValues& v) {
       a.seed = static_cast<std::uint64_t>(v.integer(0, kUnbounded, "a non-negative integer"));
     }},
};

// `run` and `render`.
const Options kMediaOptions{
    {"--video", 1, [](Arguments& a, const OptionValues& v) { a.media.video = v.text(); }},
    {"--camera", 1, [](Arguments& a, const OptionValues& v) { a.media.camera = v.text(); }},
    {"--size", 1, [](Arguments& a, const OptionValues& v) {
       const std::string& text = v.text();
       const auto x = text.find('x');
       const auto w = x == std::string::npos ? std::nullopt : parseInteger(text.substr(0, x));
       const auto h = x == std::string::npos ? std::nullopt : parseInteger(text.substr(x + 1));
       if (!w || !h || *w <= 0 || *h <= 0 || *w > 100000 || *h > 100000)
         v.refuse("WIDTHxHEIGHT in pixels, e.g. 1280x720");
       a.media.width = static_cast<int>(*w);
       a.media.height = static_cast<int>(*h);
     }},
    {"--fps", 1, [](Arguments& a, const OptionValues& v) { a.media.fps = v.number(); }},
    {"--speed", 1, [](Arguments& a, const OptionValues& v) { a.media.speed = v.number(); }},
    {"--from", 1, [](Arguments& a, const OptionValues& v) { a.media.from = v.number(); }},
    {"--to", 1, [](Arguments& a, const OptionValues& v) { a.media.to = v.number(); }},
    {"--snapshot", 1, [](Arguments& a, const OptionValues& v) {
       const std::string& text = v.text();
       const auto colon = text.find(':');
       const auto time = colon == std::string::npos ? std::nullopt : parseNumber(text.substr(0, colon));
       if (!time || colon + 1 >= text.size()) v.refuse("TIME:FILE, e.g. 600:still.png");
       a.media.snapshots.push_back({*time, text.substr(colon + 1)});
     }},
};

const Options kRunOptions{
    kOut,
    {"--record", 1, [](Arguments& a, const OptionValues& v) { a.record = v.text(); }},
    {"--trace", 2, [](Arguments& a, const OptionValues& v) { a.trace = {v.words[0], v.words[1]}; }},
    {"--no-video", 0, [](Arguments& a, const OptionValues&) { a.media.no_video = true; }},
    {"--time-limit", 1, [](Arguments& a, const OptionValues& v) {
       const double seconds = v.number("seconds > 0");
       if (!(seconds > 0)) v.refuse("seconds > 0");
       a.limits.wall_seconds = seconds;
     }},
    {"--memory-limit", 1, [](Arguments& a, const OptionValues& v) {
       a.limits.memory_mb = v.integer(1, kUnbounded, "megabytes >= 1");
     }},
    kQuiet,
};

const Options kSweepOptions{
    kPlugin,
    {"--jobs", 1, [](Arguments& a, const OptionValues& v) { a.jobs = static_cast<int>(v.integer(1, 4096, "1 to 4096")); }},
    {"--emit-jobs", 1, [](Arguments& a, const OptionValues& v) { a.emit_jobs = v.text(); }},
    {"--emit-slurm", 1, [](Arguments& a, const OptionValues& v) { a.emit_slurm = v.text(); }},
    {"--extend", 0, [](Arguments& a, const OptionValues&) { a.extend = true; }},
    {"--retry-failed", 0, [](Arguments& a, const OptionValues&) { a.retry_failed = true; }},
    {"--redo-changed", 0, [](Arguments& a, const OptionValues&) { a.redo_changed = true; }},
    kOut,
    kQuiet,
};

const Options kReportOptions{
    {"--map", 1, [](Arguments& a, const OptionValues& v) {
       std::tie(a.map_parameter, a.map_value) = v.pair("PARAMETER=VALUE");
     }},
    {"--timeseries", 1, [](Arguments& a, const OptionValues& v) {
       a.timeseries_limit = v.integer(0, kUnbounded, "a count >= 0");
     }},
    {"--no-figures", 0, [](Arguments& a, const OptionValues&) { a.figures = false; }},
};

const Options kModelOptions{
    {"--json", 0, [](Arguments& a, const OptionValues&) { a.json = true; }},
    {"--timeseries", 1, [](Arguments& a, const OptionValues& v) { a.timeseries = v.text(); }},
};

Options join(std::initializer_list<Options> lists) {
  Options all;
  for (const Options& list : lists) all.insert(all.end(), list.begin(), list.end());
  return all;
}

// What a command's words that are not options are: its file or folder,
// then (collect) source folders.
enum class Operands { none, one, one_then_more };

using Check = std::function<void(const Arguments&, const std::string& usage)>;

// A command's file or folder, without which it refuses to start.
Check needs(std::string missing) {
  return [missing](const Arguments& a, const std::string& usage) {
    if (a.scenario.empty()) badUsage(missing, usage);
  };
}

struct Command {
  std::string_view name;
  std::string_view synopsis;  // its line in the overview
  std::string_view summary;   // what it does, there
  std::string usage;          // its --help
  Options options;
  Operands operands = Operands::one;
  Check check;  // what it needs besides its options' own checks; not with --help
  int (*run)(const Arguments&);
  bool loads_plugins = true;  // SWARMSIM_PLUGIN_PATH's, the installed ones and --plugin
  bool parses = true;         // false: the command reads its words itself
};

int hostCommand(const Arguments& a) { return trace::hostMain(a.words, std::cin, std::cout, std::cerr); }

const std::vector<Command>& commands() {
  static const std::vector<Command> table{
      {"run", "run SCENARIO", "run a scenario headless and write its results (and videos)", kRunUsage,
       join({kScenarioOptions, kRunOptions, kMediaOptions}), Operands::one,
       needs("no scenario file given"), run},
      {"render", "render RECORDING", "render a recorded run again: video or stills", kRenderUsage,
       join({kMediaOptions, {kQuiet}}), Operands::one,
       [](const Arguments& a, const std::string& usage) {
         needs("no recording file given")(a, usage);
         if (!a.media.video && a.media.snapshots.empty())
           badUsage("nothing to render: give --video FILE or --snapshot TIME:FILE", usage);
       },
       render, false},
      {"sweep", "sweep SWEEP",
       "run a sweep file's runs in parallel (resumable), or emit\nthem as jobs for GNU parallel or Slurm",
       kSweepUsage, kSweepOptions, Operands::one,
       [](const Arguments& a, const std::string& usage) {
         needs("no sweep file given")(a, usage);
         if (a.emit_jobs && a.emit_slurm) badUsage("--emit-jobs and --emit-slurm exclude each other", usage);
       },
       sweep},
      {"collect", "collect SWEEP DIR...", "merge sweep folders from several machines", kCollectUsage,
       {kOut}, Operands::one_then_more,
       [](const Arguments& a, const std::string& usage) {
         if (a.scenario.empty() || a.out.empty() || a.sources.empty())
           badUsage("collect needs the sweep file, --out DIR and at least one source folder", usage);
       },
       collect},
      {"report", "report DIR", "statistics and figures of a sweep folder", kReportUsage, kReportOptions,
       Operands::one, needs("no sweep folder given"), report, false},
      {"model", "model SCENARIO", "the flow-balance prediction of a sequential-task scenario", kModelUsage,
       join({kScenarioOptions, kModelOptions}), Operands::one, needs("no scenario file given"), predict},
      {"validate", "validate SCENARIO", "check a scenario (and its models) without running it",
       kValidateUsage, kScenarioOptions, Operands::one, needs("no scenario file given"), validate},
      {"graph", "graph SCENARIO", "a scenario's task graph: its rank, and Graphviz DOT", kGraphUsage,
       kScenarioOptions, Operands::one, needs("no scenario file given"), graph},
      {"list", "list", "robot models, sensors, actuators, controllers and observers", kListUsage,
       {kPlugin}, Operands::none, {}, list},
      {"host", "host",
       "run one controller with no world, readings in and commands\nout as JSON lines (a robot's driver, a "
       "trace replayed)",
       trace::kHostUsage, {}, Operands::none, {}, hostCommand, false, false},
  };
  return table;
}

const Command* findCommand(std::string_view name) {
  for (const Command& command : commands())
    if (command.name == name) return &command;
  return nullptr;
}

// The commands and what each does, in the table's order.
std::string overview() {
  std::string text = "usage: swarmsim COMMAND [ARGS]\n\ncommands:\n";
  const auto line = [&](std::string_view synopsis, std::string_view summary) {
    constexpr std::size_t kColumn = 21;
    std::string start = "  " + std::string(synopsis);
    start.resize(std::max(start.size() + 2, kColumn), ' ');
    text += start;
    for (const char c : summary) text += c == '\n' ? "\n" + std::string(kColumn, ' ') : std::string(1, c);
    text += '\n';
  };
  for (const Command& command : commands()) line(command.synopsis, command.summary);
  line("help [COMMAND]", "this text, or a command's");
  return text + kOverviewEnd;
}

Arguments parseArguments(const Command& command, const std::vector<std::string>& words) {
  Arguments a;
  if (!command.parses) {
    a.words.assign(words.begin() + 1, words.end());
    return a;
  }
  const std::string& usage = command.usage;
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string& word = words[i];
    const auto option = std::find_if(command.options.begin(), command.options.end(),
                                     [&](const Option& o) { return o.name == word; });
    if (word == "--help" || word == "-h") {
      a.help = true;
    } else if (option != command.options.end()) {
      OptionValues values{option->name, {}, usage};
      for (int k = 0; k < option->values; ++k) {
        if (++i >= words.size()) badUsage(word + " needs a value", usage);
        values.words.push_back(words[i]);
      }
      option->read(a, values);
    } else if (command.operands != Operands::none && !word.starts_with("-") && a.scenario.empty()) {
      a.scenario = word;
    } else if (command.operands == Operands::one_then_more && !word.starts_with("-")) {
      a.sources.push_back(word);
    } else {
      badUsage("unexpected argument '" + word + "'", usage);
    }
  }
  if (!a.help && command.check) command.check(a, usage);
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  plugins::setProcessBuiltins(behaviours::builtinControllers());
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty()) badUsage("no command given", overview());
  const std::string& name = words[0];
  if (name == "--version") {
    std::cout << "swarmsim " << kVersion << "\n";
    return kOk;
  }
  if (name == "--help" || name == "-h" || name == "help") {
    const Command* command = words.size() > 1 ? findCommand(words[1]) : nullptr;
    std::cout << (command ? command->usage : overview());
    return kOk;
  }
  const Command* command = findCommand(name);
  if (!command) badUsage("unknown command '" + name + "'", overview());
  const Arguments a = parseArguments(*command, words);
  if (a.help) {
    std::cout << command->usage;
    return kOk;
  }
  if (command->loads_plugins && !loadPlugins(a)) return kBadInput;
  return command->run(a);
}
