// The method registry: one registration per method, each in its own file
// pair (learners/<method>.{h,cc}).
#include "learners/descriptor_ridge.h"
#include "learners/go_mtl.h"
#include "learners/learner.h"
#include "learners/pg_ella.h"
#include "learners/sinapov.h"
#include "learners/single_task_pg.h"
#include "learners/tadell.h"
#include "learners/tademtl.h"

namespace tadell {

const MethodRegistry& Methods() {
  static const MethodRegistry registry = [] {
    MethodRegistry r("method");
    RegisterSingleTaskPg(r);
    RegisterPgElla(r);
    RegisterTadell(r);
    RegisterGoMtl(r);
    RegisterTadeMtl(r);
    RegisterSinapov(r);
    RegisterDescriptorRidge(r);
    return r;
  }();
  return registry;
}

std::vector<std::string> MethodNames(bool (*has)(const MethodInfo&)) {
  std::vector<std::string> names;
  for (const auto& e : Methods().entries())
    if (has(e.value)) names.push_back(e.name);
  return names;
}

}  // namespace tadell
