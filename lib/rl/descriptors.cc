#include "rl/descriptors.h"

#include <cmath>

#include "core/check.h"

namespace tadell {

DescriptorMap::DescriptorMap(const DomainSpec& spec, const DescriptorOptions& options,
                             const std::vector<Task>& train)
    : constant_(options.constant) {
  if (options.features.empty()) {
    for (std::size_t i = 0; i < spec.params.size(); ++i) index_.push_back(static_cast<int>(i));
  } else {
    for (const auto& name : options.features) {
      std::size_t i = 0;
      while (i < spec.params.size() && spec.params[i].name != name) ++i;
      if (i == spec.params.size())
        throw InputError("descriptor feature '" + name + "' is not a parameter of " + spec.name);
      index_.push_back(static_cast<int>(i));
    }
  }
  for (int i : index_) {
    const ParamRange& p = spec.params[i];
    if (options.transform == DescriptorTransform::kRange) {
      offset_.push_back(p.lo);
      scale_.push_back(p.hi - p.lo);
    } else if (options.transform == DescriptorTransform::kRaw) {
      offset_.push_back(0.0);
      scale_.push_back(1.0);
    } else {
      TADELL_CHECK(options.transform == DescriptorTransform::kStandardize);
      TADELL_CHECK(!train.empty());
      double mean = 0;
      for (const Task& t : train) mean += t.params[i];
      mean /= static_cast<double>(train.size());
      double var = 0;
      for (const Task& t : train) var += (t.params[i] - mean) * (t.params[i] - mean);
      var /= static_cast<double>(train.size());
      offset_.push_back(mean);
      scale_.push_back(var > 0 ? std::sqrt(var) : 1.0);
    }
  }
}

Eigen::VectorXd DescriptorMap::Phi(const Task& task) const {
  Eigen::VectorXd phi(dim());
  const int n = static_cast<int>(index_.size());
  for (int f = 0; f < n; ++f) phi[f] = (task.params[index_[f]] - offset_[f]) / scale_[f];
  if (constant_features() > 0) phi[n] = constant_;
  return phi;
}

}  // namespace tadell
