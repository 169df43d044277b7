#include "simulation/run.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include "simulation/crash_guard.h"
#include "simulation/outputs.h"

namespace swarmsim::simulation {
namespace {

// MB the process holds in memory now (Linux), or 0 when it cannot tell.
long residentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(statm >> pages >> resident)) return 0;
  return resident * (sysconf(_SC_PAGESIZE) / 1024) / 1024;
}

// Why the run must stop now, or nullopt while it is within its limits.
std::optional<std::string> overLimit(const ResourceLimits& limits, double elapsed, long step) {
  constexpr long kMemoryEvery = 25;  // control steps between two looks at memory
  if (limits.wall_seconds > 0 && elapsed > limits.wall_seconds) {
    char text[96];
    std::snprintf(text, sizeof text, "the wall-time limit of %g s is reached", limits.wall_seconds);
    return text;
  }
  if (limits.memory_mb > 0 && step % kMemoryEvery == 0)
    if (const long mb = residentMegabytes(); mb > limits.memory_mb)
      return "the memory limit of " + std::to_string(limits.memory_mb) + " MB is exceeded (" +
             std::to_string(mb) + " MB resident)";
  return std::nullopt;
}

// Removes what a failed run wrote that could pass for a finished run's; no
// allocation, so that the watchdog's thread may call it too.
void discard(const std::vector<std::string>& paths) {
  for (const auto& path : paths) std::remove(path.c_str());
}

// Ends the process once `seconds` have passed, unless destroyed first.
class HungRunWatchdog {
 public:
  HungRunWatchdog(double seconds, std::string message, std::vector<std::string> files)
      : message_(std::move(message)), discard_(std::move(files)) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    thread_ = std::thread([this, deadline] {
      std::unique_lock lock(mutex_);
      if (woken_.wait_until(lock, deadline, [this] { return done_; })) return;
      // write(2), not stdio: the stuck thread may hold stderr's lock.
      [[maybe_unused]] auto written = ::write(STDERR_FILENO, message_.data(), message_.size());
      if (const char* label = running_code.label.load(std::memory_order_acquire)) {
        const std::string_view inside = "it is inside ";
        written = ::write(STDERR_FILENO, inside.data(), inside.size());
        written = ::write(STDERR_FILENO, label, std::strlen(label));
        written = ::write(STDERR_FILENO, "\n", 1);
      }
      discard(discard_);
      std::_Exit(1);
    });
  }
  ~HungRunWatchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    woken_.notify_one();
    thread_.join();
  }

 private:
  std::string message_;
  std::vector<std::string> discard_;
  std::mutex mutex_;
  std::condition_variable woken_;
  bool done_ = false;
  std::thread thread_;
};

Result<bool> stepToEnd(SwarmRun& run, const RunOptions& options) {
  if (auto ready = prepareOutputDirectory(options.output_directory); !ready) return ready;
  const long total = run.scenario().definition.control_steps;
  const auto observe = [&]() -> Result<bool> {
    for (auto* observer : options.observers)
      if (auto seen = observer->observe(); !seen) return seen;
    return true;
  };
  if (auto seen = observe(); !seen) return seen;
  const auto start = std::chrono::steady_clock::now();
  while (!run.finished()) {
    run.step();
    if (run.failure()) return *run.failure();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (auto limit = overLimit(options.limits, elapsed, run.stepsDone())) {
      char when[64];
      std::snprintf(when, sizeof when, " at %.1f s simulated (control step %ld of %ld)", run.time(),
                    run.stepsDone(), total);
      return fileError(run.scenario().definition.file,
                       "run stopped: " + *limit + when + "; no results written");
    }
    if (auto seen = observe(); !seen) return seen;
    if (options.progress && run.stepsDone() % options.progress_every == 0)
      options.progress(run.stepsDone(), total);
  }
  for (auto* observer : options.observers)
    if (auto finished = observer->finish(); !finished) return finished;
  return writeRunOutputs(run, options.output_directory);
}

}  // namespace

Result<bool> runToEnd(SwarmRun& run, const RunOptions& options) {
  std::optional<HungRunWatchdog> watchdog;
  if (const double limit = options.limits.wall_seconds; limit > 0) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "run stopped: the wall-time limit of %g s passed %g s ago inside one control step "
                  "or observer that has not returned; no results written",
                  limit, options.hung_grace);
    watchdog.emplace(limit + options.hung_grace,
                     formatAll({fileError(run.scenario().definition.file, text)}),
                     options.discard_on_failure);
  }
  const CrashGuard crash_guard(options.discard_on_failure);
  auto result = stepToEnd(run, options);
  if (!result) discard(options.discard_on_failure);
  return result;
}

}  // namespace swarmsim::simulation
