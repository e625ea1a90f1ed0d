#include "learners/pg_ella.h"

#include "learners/method_options.h"

namespace tadell {

void RegisterPgElla(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<LifelongDictionary>(c, o.pg_ella, /*use_descriptors=*/false);
  };
  info.options_section = "pg_ella";
  info.tuned_options = [](MethodOptions& o) -> DictionaryOptions* { return &o.pg_ella; };
  registry.Add("pg_ella", "PG-ELLA: online shared basis L, sparse codes (Bou Ammar et al. 2014)",
               info);
}

}  // namespace tadell
