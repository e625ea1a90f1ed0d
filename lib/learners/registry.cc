// The method registry: one entry per method.
#include "learners/batch_dictionary.h"
#include "learners/dictionary.h"
#include "learners/learner.h"
#include "learners/method_options.h"
#include "learners/single_task_pg.h"
#include "learners/sinapov.h"

namespace tadell {

const MethodRegistry& Methods() {
  static const MethodRegistry registry = [] {
    MethodRegistry r("method");
    r.Add("pg", "single-task policy gradient from theta_init (no transfer)",
          {[](const LearnerContext& c, const MethodOptions&) {
             return std::make_unique<SingleTaskPg>(c);
           },
           false});
    r.Add("pg_ella", "PG-ELLA: online shared basis L, sparse codes (Bou Ammar et al. 2014)",
          {[](const LearnerContext& c, const MethodOptions& o) {
             return std::make_unique<LifelongDictionary>(c, o.pg_ella, /*use_descriptors=*/false);
           },
           false});
    r.Add("tadell", "TaDeLL: coupled dictionaries [L; D] over policies and task descriptors (Alg. 1)",
          {[](const LearnerContext& c, const MethodOptions& o) {
             return std::make_unique<LifelongDictionary>(c, o.tadell, /*use_descriptors=*/true);
           },
           true});
    r.Add("go_mtl", "GO-MTL: batch shared basis over all tasks' alpha, Gamma (Kumar & Daume 2012)",
          {[](const LearnerContext& c, const MethodOptions& o) {
             return std::make_unique<BatchDictionary>(c, o.go_mtl, /*use_descriptors=*/false);
           },
           false});
    r.Add("tademtl", "TaDeMTL: batch coupled dictionaries [L; D] (paper Eq. 7)",
          {[](const LearnerContext& c, const MethodOptions& o) {
             return std::make_unique<BatchDictionary>(c, o.tademtl, /*use_descriptors=*/true);
           },
           true});
    r.Add("sinapov", "Sinapov et al. 2015: learned transferability, warm start from the best source",
          {[](const LearnerContext& c, const MethodOptions& o) {
             return std::make_unique<Sinapov>(c, o.sinapov);
           },
           /*zero_shot=*/true, /*learning_curve=*/false, /*probes_tasks=*/true});
    return r;
  }();
  return registry;
}

}  // namespace tadell
