#include "learners/tadell.h"

#include "learners/method_options.h"

namespace tadell {

void RegisterTadell(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<LifelongDictionary>(c, o.tadell, /*use_descriptors=*/true);
  };
  info.zero_shot = true;
  info.uses_descriptors = true;
  info.studied = true;
  info.options_section = "tadell";
  info.tuned_options = [](MethodOptions& o) -> DictionaryOptions* { return &o.tadell; };
  registry.Add("tadell",
               "TaDeLL: coupled dictionaries [L; D] over policies and task descriptors (Alg. 1)",
               info);
}

}  // namespace tadell
