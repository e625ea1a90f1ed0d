// The descriptor map phi(m) (rl/descriptors.h): each transform of
// docs/method.md, section 1, and descriptor.constant (docs/method.md, section 8), which appends the
// constant c as the last feature and leaves the others bit for bit.
#include "rl/descriptors.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {
namespace {

std::vector<Task> SmDescriptorTasks(int n) {
  const DomainSpec& spec = GetDomain("sm").spec();
  Rng rng(21);
  std::vector<Task> tasks;
  for (int i = 0; i < n; ++i) tasks.push_back(SampleTask(spec, spec.start_box, rng));
  return tasks;
}

TEST(DescriptorMap, RangeScalesEachParameterByItsSamplingRange) {
  const DomainSpec& spec = GetDomain("sm").spec();
  const std::vector<Task> tasks = SmDescriptorTasks(3);
  const DescriptorMap map(spec, DescriptorOptions{}, tasks);
  ASSERT_EQ(map.dim(), 3);
  EXPECT_EQ(map.constant_features(), 0);
  for (const Task& t : tasks) {
    const Eigen::VectorXd phi = map.Phi(t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_DOUBLE_EQ(phi[i],
                       (t.params[i] - spec.params[i].lo) / (spec.params[i].hi - spec.params[i].lo));
      EXPECT_GE(phi[i], 0.0);
      EXPECT_LE(phi[i], 1.0);
    }
  }
}

TEST(DescriptorMap, ConstantIsAppendedLastAndLeavesTheOtherFeatures) {
  const DomainSpec& spec = GetDomain("sm").spec();
  const std::vector<Task> tasks = SmDescriptorTasks(5);
  for (const DescriptorTransform transform :
       {DescriptorTransform::kRange, DescriptorTransform::kRaw,
        DescriptorTransform::kStandardize}) {
    for (const std::vector<std::string>& features :
         {std::vector<std::string>{}, std::vector<std::string>{"k", "m"}}) {
      SCOPED_TRACE(ToString(transform) + " with " + std::to_string(features.size()) + " features");
      DescriptorOptions plain;
      plain.transform = transform;
      plain.features = features;
      DescriptorOptions with = plain;
      with.constant = 30.0;
      const DescriptorMap a(spec, plain, tasks), b(spec, with, tasks);
      EXPECT_EQ(b.dim(), a.dim() + 1);
      EXPECT_EQ(b.constant_features(), 1);
      for (const Task& t : tasks) {
        const Eigen::VectorXd pa = a.Phi(t), pb = b.Phi(t);
        ASSERT_EQ(pb.size(), pa.size() + 1);
        EXPECT_EQ(pb.head(pa.size()), pa);
        EXPECT_EQ(pb[pa.size()], 30.0);
      }
    }
  }
  // Any non-zero number, negative included; 0 means none.
  DescriptorOptions negative;
  negative.constant = -0.5;
  EXPECT_EQ(DescriptorMap(spec, negative, tasks).Phi(tasks[0])[3], -0.5);
  DescriptorOptions none;
  none.constant = 0.0;
  EXPECT_EQ(DescriptorMap(spec, none, tasks).dim(), 3);
}

}  // namespace
}  // namespace tadell
