// The time and the machine a run records (meta.json, lock files, the names
// of moved-aside directories).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace tadell {

// `t` in UTC by strftime's `format`, e.g. "%Y-%m-%dT%H:%M:%SZ".
std::string UtcTime(std::chrono::system_clock::time_point t, const char* format);
// "2024-01-31T12:00:00Z".
inline std::string IsoUtcTime(std::chrono::system_clock::time_point t) {
  return UtcTime(t, "%Y-%m-%dT%H:%M:%SZ");
}
// This machine's host name, or "unknown".
std::string HostName();
// This machine's physical memory in bytes, or 0 when it cannot be read.
std::uint64_t PhysicalMemoryBytes();

}  // namespace tadell
