// The choice of the rollout kernel (core/kernel.h): names, what this CPU
// supports, and the refusals. Whether the kernels agree is
// tests/domains/lockstep_test.cc's KernelTest.
#include "core/kernel.h"

#include <string>

#include <gtest/gtest.h>

#include "core/check.h"

namespace tadell {
namespace {

std::string KernelErrorOf(const std::string& name) {
  try {
    ParseKernel(name, "TADELL_KERNEL");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KernelChoiceTest, NamesRoundTrip) {
  for (const Kernel k : kKernels) {
    if (!CpuSupports(k)) continue;
    EXPECT_EQ(ParseKernel(KernelName(k), "--kernel"), k);
  }
  EXPECT_STREQ(KernelName(Kernel::kSse2), "sse2");
  EXPECT_STREQ(KernelName(Kernel::kAvx2), "avx2");
  EXPECT_STREQ(KernelName(Kernel::kAvx512), "avx512");
}

TEST(KernelChoiceTest, EveryX8664CpuRunsSse2AndTheWiderKernelsNeedTheNarrower) {
  EXPECT_TRUE(CpuSupports(Kernel::kSse2));
  if (CpuSupports(Kernel::kAvx512)) {
    EXPECT_TRUE(CpuSupports(Kernel::kAvx2));
  }
  EXPECT_TRUE(CpuSupports(BestKernel()));
  for (const Kernel k : kKernels) {
    if (CpuSupports(k)) {
      EXPECT_GE(static_cast<int>(BestKernel()), static_cast<int>(k));
    }
  }
}

TEST(KernelChoiceTest, AnUnknownNameListsTheKernels) {
  const std::string what = KernelErrorOf("avx3");
  EXPECT_NE(what.find("TADELL_KERNEL=avx3"), std::string::npos) << what;
  EXPECT_NE(what.find("sse2, avx2, avx512"), std::string::npos) << what;
  EXPECT_NE(KernelErrorOf("SSE2"), "");  // names are lower case
  EXPECT_NE(KernelErrorOf(""), "");
}

TEST(KernelChoiceTest, AKernelThisCpuLacksIsRefusedByName) {
  for (const Kernel k : kKernels) {
    if (CpuSupports(k)) continue;
    const std::string what = KernelErrorOf(KernelName(k));
    EXPECT_NE(what.find("cannot run the " + std::string(KernelName(k))), std::string::npos)
        << what;
    EXPECT_NE(what.find("lacks"), std::string::npos) << what;
    EXPECT_THROW(SetActiveKernel(k), InputError);
  }
}

TEST(KernelChoiceTest, SetActiveKernelForcesTheKernel) {
  const Kernel before = ActiveKernel();
  for (const Kernel k : kKernels) {
    if (!CpuSupports(k)) continue;
    SetActiveKernel(k);
    EXPECT_EQ(ActiveKernel(), k);
    EXPECT_NE(KernelReport().find(std::string("rollout kernel ") + KernelName(k) +
                                  " (forced by --kernel"),
              std::string::npos)
        << KernelReport();
  }
  SetActiveKernel(before);
}

}  // namespace
}  // namespace tadell
