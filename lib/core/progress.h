// Progress of a long run: a one-line display with elapsed time and ETA when
// stderr is a terminal, an spdlog line every few seconds otherwise.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace tadell {

// Told of every piece of work done (e.g. PG iterations); it may throw
// Interrupted (core/interrupt.h).
using Tick = std::function<void(std::uint64_t)>;

class Progress {
 public:
  // `total` work units (e.g. policy-gradient iterations); `label` prefixes
  // every line. `enabled = false` makes it silent (tests).
  Progress(std::string label, std::uint64_t total, bool enabled = true);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Add(std::uint64_t units) { done_.fetch_add(units, std::memory_order_relaxed); }
  void SetStage(const std::string& stage);
  // Stops the reporter and prints a final line.
  void Finish();

 private:
  void Loop();
  void Report(bool final_line);

  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  bool tty_;
  std::atomic<std::uint64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool finished_ = false;
  std::string stage_;
  std::thread thread_;
};

std::string FormatDuration(double seconds);

}  // namespace tadell
