// The rollout kernels: the lock-step episode loop (domains/domain_impl.h) is compiled for three
// x86-64 vector instruction sets in the one portable binary, and one of them is chosen at run
// time (docs/performance.md, "Kernels").
//
//   sse2    the portable baseline (every x86-64 CPU): 2 doubles per register
//   avx2    AVX2 (Haswell and later, Zen): 4 doubles per register
//   avx512  AVX-512 F, DQ, BW and VL (Skylake-SP and later, Zen 4): 8 doubles per register
//
// Every kernel gives the same bits (domain_impl.h says why; tests/domains/kernel_test.cc
// checks it), so the choice changes speed only. By default the rollouts use the widest kernel
// the CPU supports; TADELL_KERNEL=sse2|avx2|avx512 (or `tadell --kernel`) forces one, and one
// the CPU lacks is refused with an InputError. On a CPU with SSE2 only the sse2 kernel is the
// only one supported, so it is chosen; nothing outside the rollouts uses AVX instructions.
#pragma once

#include <array>
#include <string>

namespace tadell {

enum class Kernel { kSse2, kAvx2, kAvx512 };
inline constexpr std::array<Kernel, 3> kKernels = {Kernel::kSse2, Kernel::kAvx2, Kernel::kAvx512};

// "sse2", "avx2", "avx512".
const char* KernelName(Kernel kernel);
// Whether this CPU (and the OS, which must save the wider registers) can run `kernel`.
bool CpuSupports(Kernel kernel);
// The widest kernel this CPU supports.
Kernel BestKernel();
// The kernel named `name`; `source` says where the name came from (e.g. "TADELL_KERNEL") for
// the message. Throws InputError for an unknown name (listing the known ones) and for a kernel
// this CPU lacks (naming the instruction sets it lacks).
Kernel ParseKernel(const std::string& name, const std::string& source);

// The kernel the rollouts use, chosen once on first use: TADELL_KERNEL when set (see
// ParseKernel), else BestKernel(). Throws InputError for a bad TADELL_KERNEL.
Kernel ActiveKernel();
// Forces the kernel (`--kernel`), overriding TADELL_KERNEL. Throws InputError when the CPU lacks
// it. Meant for the start of a program, before rollouts run.
void SetActiveKernel(Kernel kernel);

// One line for `tadell --version`: the active kernel and which kernels this CPU supports.
std::string KernelReport();

}  // namespace tadell
