// GO-MTL (Kumar & Daume 2012; docs/method.md, section 4.5, Eq. 1 solved in batch): one
// shared basis L and sparse codes fitted to every training task's latest
// alpha and Gamma at once. The mechanism is BatchDictionary
// (batch_dictionary.h) without descriptors; this file is the method: its
// options (config section `go_mtl:`) and registry entry.
#pragma once

#include "learners/batch_dictionary.h"
#include "learners/learner.h"

namespace tadell {

struct GoMtlOptions : BatchOptions {
  template <class V>
  void Visit(V& v) {
    BatchOptions::Visit(v, /*with_rho=*/false);
  }
};

void RegisterGoMtl(MethodRegistry& registry);

}  // namespace tadell
