#include "simulation/crash_guard.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace swarmsim::simulation {
namespace {

constexpr std::array kSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// What the handler needs, set up before any crash (it must not allocate).
struct Guarded {
  std::vector<std::string> discard;
  std::array<struct sigaction, kSignals.size()> previous{};
  stack_t previous_stack{};
  bool active = false;
};
Guarded guarded;
// A stack of its own: a controller that overflows its stack crashes on it.
alignas(16) char alternate_stack[64 * 1024];

const char* signalName(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV, a segmentation fault";
    case SIGBUS: return "SIGBUS, a bus error";
    case SIGFPE: return "SIGFPE, an arithmetic error";
    case SIGILL: return "SIGILL, an illegal instruction";
    case SIGABRT: return "SIGABRT, it aborted";
  }
  return "a signal";
}

// Appends to a fixed buffer without allocating.
class Text {
 public:
  void add(const char* text) {
    while (*text && size_ + 1 < sizeof buffer_) buffer_[size_++] = *text++;
    buffer_[size_] = 0;
  }
  void add(long value) {
    char digits[24];
    int n = 0;
    unsigned long v = value < 0 ? 0UL - static_cast<unsigned long>(value) : static_cast<unsigned long>(value);
    do digits[n++] = static_cast<char>('0' + v % 10);
    while ((v /= 10) && n < 23);
    if (value < 0) add("-");
    while (n > 0) {
      const char c[2] = {digits[--n], 0};
      add(c);
    }
  }
  // With one decimal, as the other run messages give simulated time.
  void addSeconds(double seconds) {
    const long tenths = std::lround(seconds * 10);
    add(tenths / 10);
    add(".");
    add(std::labs(tenths % 10));
  }
  const char* c_str() const { return buffer_; }
  std::size_t size() const { return size_; }

 private:
  char buffer_[512] = {};
  std::size_t size_ = 0;
};

Text describe(const UserCode& code, int signal) {
  Text text;
  text.add("run failed: ");
  text.add(code.label);
  text.add(" crashed (");
  text.add(signalName(signal));
  text.add(") at ");
  text.addSeconds(static_cast<double>(code.step) * code.control_step);
  text.add(" s simulated (control step ");
  text.add(code.step + 1);
  text.add("); no results written");
  return text;
}

extern "C" void onCrash(int signal) {
  const char* label = running_code.label.load(std::memory_order_acquire);
  if (!label || !guarded.active) {
    // Swarmsim's own code: the signal's usual handling (the one before us).
    for (std::size_t k = 0; k < kSignals.size(); ++k)
      if (kSignals[k] == signal) sigaction(signal, &guarded.previous[k], nullptr);
    return;  // the faulting instruction runs again and raises it there
  }
  const UserCode code{label, running_code.step.load(std::memory_order_relaxed),
                      running_code.control_step.load(std::memory_order_relaxed)};
  Text text = describe(code, signal);
  text.add("\n");
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, text.c_str(), text.size());
  for (const auto& path : guarded.discard) unlink(path.c_str());
  _exit(1);
}

}  // namespace

CrashGuard::CrashGuard(std::vector<std::string> discard) : outermost_(!guarded.active) {
  if (!outermost_) {  // inside another guard (a run built while one runs): its handlers stay
    guarded.discard.insert(guarded.discard.end(), discard.begin(), discard.end());
    return;
  }
  guarded.discard = std::move(discard);
  stack_t stack{};
  stack.ss_sp = alternate_stack;
  stack.ss_size = sizeof alternate_stack;
  sigaltstack(&stack, &guarded.previous_stack);
  struct sigaction action {};
  action.sa_handler = onCrash;
  action.sa_flags = SA_ONSTACK;
  sigemptyset(&action.sa_mask);
  for (std::size_t k = 0; k < kSignals.size(); ++k) sigaction(kSignals[k], &action, &guarded.previous[k]);
  guarded.active = true;
}

CrashGuard::~CrashGuard() {
  if (!outermost_) return;
  guarded.active = false;
  for (std::size_t k = 0; k < kSignals.size(); ++k) sigaction(kSignals[k], &guarded.previous[k], nullptr);
  sigaltstack(&guarded.previous_stack, nullptr);
  guarded.discard.clear();
}

std::string crashMessage(const UserCode& code, int signal) { return describe(code, signal).c_str(); }

}  // namespace swarmsim::simulation
