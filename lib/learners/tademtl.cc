#include "learners/tademtl.h"

#include "learners/method_options.h"

namespace tadell {

void RegisterTadeMtl(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<BatchDictionary>(c, o.tademtl, /*use_descriptors=*/true);
  };
  info.zero_shot = true;
  info.uses_descriptors = true;
  info.studied = true;
  info.options_section = "tademtl";
  info.tuned_options = [](MethodOptions& o) -> DictionaryOptions* { return &o.tademtl; };
  registry.Add("tademtl", "TaDeMTL: batch coupled dictionaries [L; D] (paper Eq. 7)", info);
}

}  // namespace tadell
