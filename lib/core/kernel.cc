#include "core/kernel.h"

#include <atomic>
#include <cstdlib>
#include <vector>

#include "core/check.h"

namespace tadell {
namespace {

// The instruction sets a kernel needs (the target attributes of domain_impl.h's kernels), as
// __builtin_cpu_supports names them. libgcc's check also asks the OS (XGETBV) whether it saves
// the YMM and ZMM registers, so a CPU with AVX disabled by its OS counts as lacking it.
std::vector<const char*> Requirements(Kernel kernel) {
  switch (kernel) {
    case Kernel::kSse2:
      return {};  // x86-64's baseline
    case Kernel::kAvx2:
      return {"avx", "avx2"};
    case Kernel::kAvx512:
      return {"avx", "avx2", "avx512f", "avx512dq", "avx512bw", "avx512vl"};
  }
  return {};
}

bool Supports(const char* feature) {
  // __builtin_cpu_supports takes a string literal only.
  const std::string f = feature;
  if (f == "avx") return __builtin_cpu_supports("avx");
  if (f == "avx2") return __builtin_cpu_supports("avx2");
  if (f == "avx512f") return __builtin_cpu_supports("avx512f");
  if (f == "avx512dq") return __builtin_cpu_supports("avx512dq");
  if (f == "avx512bw") return __builtin_cpu_supports("avx512bw");
  if (f == "avx512vl") return __builtin_cpu_supports("avx512vl");
  TADELL_CHECK_MSG(false, "unknown CPU feature " << f);
  return false;
}

std::string Missing(Kernel kernel) {
  __builtin_cpu_init();  // safe before static constructors ran
  std::string missing;
  for (const char* feature : Requirements(kernel))
    if (!Supports(feature)) missing += (missing.empty() ? "" : ", ") + std::string(feature);
  return missing;
}

std::string KnownNames() {
  std::string names;
  for (Kernel k : kKernels) names += (names.empty() ? "" : ", ") + std::string(KernelName(k));
  return names;
}

// -1 until chosen; then a Kernel, and how it was chosen.
std::atomic<int> active_kernel{-1};
enum class Source { kCpu, kEnvironment, kFlag };
std::atomic<Source> active_source{Source::kCpu};

Kernel FromEnvironment() {
  const char* forced = std::getenv("TADELL_KERNEL");
  if (forced == nullptr || *forced == '\0') return BestKernel();
  const Kernel kernel = ParseKernel(forced, "TADELL_KERNEL");
  active_source.store(Source::kEnvironment, std::memory_order_relaxed);
  return kernel;
}

}  // namespace

const char* KernelName(Kernel kernel) {
  switch (kernel) {
    case Kernel::kSse2:
      return "sse2";
    case Kernel::kAvx2:
      return "avx2";
    case Kernel::kAvx512:
      return "avx512";
  }
  return "unknown";
}

bool CpuSupports(Kernel kernel) { return Missing(kernel).empty(); }

Kernel BestKernel() {
  Kernel best = Kernel::kSse2;
  for (Kernel k : kKernels)
    if (CpuSupports(k)) best = k;
  return best;
}

Kernel ParseKernel(const std::string& name, const std::string& source) {
  for (Kernel k : kKernels) {
    if (name != KernelName(k)) continue;
    const std::string missing = Missing(k);
    if (!missing.empty())
      throw InputError(source + "=" + name + ": this CPU cannot run the " + name +
                       " kernel (it lacks " + missing + "); the best it supports is " +
                       KernelName(BestKernel()));
    return k;
  }
  throw InputError(source + "=" + name + ": unknown rollout kernel; the kernels are " +
                   KnownNames());
}

Kernel ActiveKernel() {
  int k = active_kernel.load(std::memory_order_relaxed);
  if (k < 0) {
    // Threads racing here compute the same value.
    k = static_cast<int>(FromEnvironment());
    active_kernel.store(k, std::memory_order_relaxed);
  }
  return static_cast<Kernel>(k);
}

void SetActiveKernel(Kernel kernel) {
  if (!CpuSupports(kernel))
    throw InputError(std::string("--kernel ") + KernelName(kernel) +
                     ": this CPU cannot run it (it lacks " + Missing(kernel) +
                     "); the best it supports is " + KernelName(BestKernel()));
  active_source.store(Source::kFlag, std::memory_order_relaxed);
  active_kernel.store(static_cast<int>(kernel), std::memory_order_relaxed);
}

std::string KernelReport() {
  std::string supported;
  for (Kernel k : kKernels)
    if (CpuSupports(k)) supported += (supported.empty() ? "" : ", ") + std::string(KernelName(k));
  const Kernel active = ActiveKernel();
  const char* how = "the widest this CPU supports";
  if (active_source.load(std::memory_order_relaxed) == Source::kEnvironment)
    how = "forced by TADELL_KERNEL";
  else if (active_source.load(std::memory_order_relaxed) == Source::kFlag)
    how = "forced by --kernel";
  return std::string("rollout kernel ") + KernelName(active) + " (" + how +
         "; this CPU supports " + supported + ")";
}

}  // namespace tadell
