// Task descriptors phi(m) (SPEC section 1): the task's physical parameters,
// optionally a subset of them, transformed feature by feature.
//   range:       (m - lo) / (hi - lo), by the parameter's sampling range (default)
//   raw:         m as is (the paper's choice)
//   standardize: (m - mean) / std over the trial's training tasks
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/schema.h"
#include "domains/domain.h"

namespace tadell {

struct DescriptorOptions {
  std::string transform = "range";
  std::vector<std::string> features;  // parameter names; [] = all

  template <class V>
  void Visit(V& v) {
    v("transform", transform, "feature transform of the task parameters",
      config::OneOf{{"range", "raw", "standardize"}});
    v("features", features, "task parameters used as descriptor features; [] = all",
      config::AnyString{});
  }
};

class DescriptorMap {
 public:
  DescriptorMap(const DomainSpec& spec, const DescriptorOptions& options,
                const std::vector<Task>& train);
  Eigen::VectorXd Phi(const Task& task) const;
  int dim() const { return static_cast<int>(index_.size()); }

 private:
  std::vector<int> index_;  // parameter index of each feature
  std::vector<double> offset_, scale_;
};

}  // namespace tadell
