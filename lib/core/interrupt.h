// Clean stops on SIGINT/SIGTERM: the handler only records the signal; long
// loops call ThrowIfInterrupted() at safe points (between PG iterations and
// between units), so a stopped run never leaves a half-written file and
// every unit finished before the signal stays usable by --resume.
#pragma once

#include <stdexcept>
#include <string>

namespace tadell {

// Thrown at the first safe point after SIGINT or SIGTERM.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signal_number() const { return signal_; }

 private:
  int signal_;
};

// Installs the SIGINT and SIGTERM handlers (the CLI does, once).
void InstallInterruptHandlers();
// The signal received, or 0.
int InterruptSignal();
// Throws Interrupted if a signal was received.
void ThrowIfInterrupted();
// For tests: pretend `signal_number` arrived (0 clears).
void SetInterruptForTesting(int signal_number);

}  // namespace tadell
