#include "core/interrupt.h"

#include <signal.h>
#include <string.h>

#include <atomic>

namespace tadell {

namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free atomic");

extern "C" void OnSignal(int signal_number) { g_signal.store(signal_number); }

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error(std::string("interrupted by ") +
                         (::strsignal(signal_number) ? ::strsignal(signal_number) : "a signal")),
      signal_(signal_number) {}

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int InterruptSignal() { return g_signal.load(std::memory_order_relaxed); }

void ThrowIfInterrupted() {
  if (const int s = InterruptSignal(); s != 0) throw Interrupted(s);
}

void SetInterruptForTesting(int signal_number) { g_signal.store(signal_number); }

}  // namespace tadell
