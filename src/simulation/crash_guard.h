#pragma once
// A controller or observer that crashes (a segmentation fault in a plugin,
// an abort) ends its run with a message naming it, the robot, its group and
// the simulated time, and exit status 1, instead of a bare signal; the
// run's media files are removed, as for any failed run. The simulation
// marks which such code runs (inUserCode); a crash outside it keeps the
// signal's usual handling (a core dump, a sanitizer's report).
#include <atomic>
#include <string>
#include <vector>

namespace swarmsim::simulation {

// The code a run is inside now: a controller's step, an observer. Set
// before and cleared after each call into such code; read by the signal
// handler and the hung-run watchdog's thread (lock-free atomics: safe in
// both). A label outlives the run (robots and observers keep theirs).
struct RunningCode {
  std::atomic<const char*> label{nullptr};  // e.g. "the controller 'x' of robot 3 (group 'g')"
  std::atomic<long> step{0};                // the control step it works on (0-based)
  std::atomic<double> control_step{0};      // s
};
inline RunningCode running_code;

// What a crash message says of the code it happened in.
struct UserCode {
  const char* label = nullptr;
  long step = 0;
  double control_step = 0;
};

class InUserCode {
 public:
  InUserCode(const char* label, long step, double control_step) {
    running_code.step.store(step, std::memory_order_relaxed);
    running_code.control_step.store(control_step, std::memory_order_relaxed);
    running_code.label.store(label, std::memory_order_release);
  }
  ~InUserCode() { running_code.label.store(nullptr, std::memory_order_release); }
  InUserCode(const InUserCode&) = delete;
  InUserCode& operator=(const InUserCode&) = delete;
};

// Handles SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT while it lives: in
// user code, prints why, removes `discard` and exits with status 1. Guards
// nest: an inner one adds its files to the outer one's.
class CrashGuard {
 public:
  explicit CrashGuard(std::vector<std::string> discard);
  ~CrashGuard();
  CrashGuard(const CrashGuard&) = delete;
  CrashGuard& operator=(const CrashGuard&) = delete;

 private:
  bool outermost_;
};

static_assert(std::atomic<const char*>::is_always_lock_free && std::atomic<long>::is_always_lock_free &&
              std::atomic<double>::is_always_lock_free);

// "the controller 'x' of robot 3 (group 'g') crashed (SIGSEGV, a segmentation
// fault) at 1.5 s simulated (control step 16); no results written" (for
// tests; what the handler writes, without allocating).
std::string crashMessage(const UserCode& code, int signal);

}  // namespace swarmsim::simulation
