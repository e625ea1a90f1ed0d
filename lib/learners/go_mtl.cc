#include "learners/go_mtl.h"

#include "learners/method_options.h"

namespace tadell {

void RegisterGoMtl(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<BatchDictionary>(c, o.go_mtl, /*use_descriptors=*/false);
  };
  info.options_section = "go_mtl";
  info.tuned_options = [](MethodOptions& o) -> DictionaryOptions* { return &o.go_mtl; };
  registry.Add("go_mtl",
               "GO-MTL: batch shared basis over all tasks' alpha, Gamma (Kumar & Daume 2012)",
               info);
}

}  // namespace tadell
