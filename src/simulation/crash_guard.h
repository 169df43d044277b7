#pragma once
// A controller or observer that crashes (a segmentation fault in a plugin,
// an abort) ends its run with a message naming it, the robot, its group and
// the simulated time, and exit status 1, instead of a bare signal; the
// run's media files are removed, as for any failed run. The simulation
// marks which such code runs (inUserCode); a crash outside it keeps the
// signal's usual handling (a core dump, a sanitizer's report).
#include <string>
#include <vector>

namespace swarmsim::simulation {

// The code a run is inside now: a controller's step, an observer.
struct UserCode {
  const char* label = nullptr;  // e.g. "the controller 'x' of robot 3 (group 'g')"; nullptr: none
  long step = 0;                // the control step it works on (0-based)
  double control_step = 0;      // s
};

// Written before and after each call into a controller or observer; read by
// the signal handler (a run is one thread).
inline volatile UserCode* running_code = nullptr;

class InUserCode {
 public:
  InUserCode(const char* label, long step, double control_step) : code_{label, step, control_step} {
    running_code = &code_;
  }
  ~InUserCode() { running_code = nullptr; }
  InUserCode(const InUserCode&) = delete;
  InUserCode& operator=(const InUserCode&) = delete;

 private:
  volatile UserCode code_;
};

// Handles SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT while it lives: in
// user code, prints why, removes `discard` and exits with status 1.
class CrashGuard {
 public:
  explicit CrashGuard(std::vector<std::string> discard);
  ~CrashGuard();
  CrashGuard(const CrashGuard&) = delete;
  CrashGuard& operator=(const CrashGuard&) = delete;
};

// "the controller 'x' of robot 3 (group 'g') crashed (SIGSEGV, a segmentation
// fault) at 1.5 s simulated (control step 16); no results written" (for
// tests; what the handler writes, without allocating).
std::string crashMessage(const UserCode& code, int signal);

}  // namespace swarmsim::simulation
