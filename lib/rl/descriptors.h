// Task descriptors phi(m) (docs/method.md, section 1): the task's physical parameters,
// optionally a subset of them, transformed feature by feature.
//   range:       (m - lo) / (hi - lo), by the parameter's sampling range (default)
//   raw:         m as is (the paper's choice)
//   standardize: (m - mean) / std over the trial's training tasks
// and, with descriptor.constant = c != 0, the constant feature c appended
// last (docs/method.md, section 8: the intercept of the linear model D s ~ phi, which
// the paper's "linear features" suggest; phi in [0, 1] alone has none):
//   phi(m) = [f(m_1), ..., f(m_n), c],  dm = n + 1.
// Every consumer of phi builds it here (the trial, the appendix studies, the
// runtime study, `tadell predict`), so all of them see the same phi.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/schema.h"
#include "core/enum_names.h"
#include "domains/domain.h"

namespace tadell {

// descriptor.transform: the feature transform (range, raw, standardize above).
enum class DescriptorTransform { kRange, kRaw, kStandardize };
template <>
struct EnumNames<DescriptorTransform> {
  static constexpr NameTable<DescriptorTransform, 3> kNames = {{
      {DescriptorTransform::kRange, "range"},
      {DescriptorTransform::kRaw, "raw"},
      {DescriptorTransform::kStandardize, "standardize"},
  }};
};

struct DescriptorOptions {
  DescriptorTransform transform = DescriptorTransform::kRange;
  std::vector<std::string> features;  // parameter names; [] = all
  double constant = 0.0;              // c of the appended constant feature; 0 = none

  template <class V>
  void Visit(V& v) {
    v("transform", transform, "feature transform of the task parameters", config::Choice{});
    v("features", features, "task parameters used as descriptor features; [] = all",
      config::AnyString{});
    v("constant", constant, "constant feature c appended to phi (an intercept for D); 0 = none",
      config::AnyNumber());
  }
};

class DescriptorMap {
 public:
  DescriptorMap(const DomainSpec& spec, const DescriptorOptions& options,
                const std::vector<Task>& train);
  // phi(m(t)): the transformed task parameters, then the constant (if any).
  Eigen::VectorXd Phi(const Task& task) const;
  // dm: the task-parameter features plus the constant feature.
  int dim() const { return static_cast<int>(index_.size()) + constant_features(); }
  // 1 when the constant feature is appended (the last entry of phi), else 0.
  int constant_features() const { return constant_ != 0.0 ? 1 : 0; }

 private:
  std::vector<int> index_;  // parameter index of each feature
  std::vector<double> offset_, scale_;
  double constant_ = 0.0;
};

}  // namespace tadell
