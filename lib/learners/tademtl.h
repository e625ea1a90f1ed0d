// TaDeMTL (the paper's Eq. 7; docs/method.md, section 4.5): the batch counterpart of
// TaDeLL, coupled bases [L; D] fitted to every training task at once, with
// TaDeLL's zero-shot policies. The mechanism is BatchDictionary
// (batch_dictionary.h) with descriptors; this file is the method: its
// options (config section `tademtl:`) and registry entry.
#pragma once

#include "learners/batch_dictionary.h"
#include "learners/learner.h"

namespace tadell {

struct TadeMtlOptions : BatchOptions {
  template <class V>
  void Visit(V& v) {
    BatchOptions::Visit(v, /*with_rho=*/true);
  }
};

void RegisterTadeMtl(MethodRegistry& registry);

}  // namespace tadell
