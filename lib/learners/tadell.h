// TaDeLL (the paper's Alg. 1 and Alg. 2; docs/method.md, sections 4.4 and 5): PG-ELLA with a
// descriptor basis D coupled to the policy basis L through the shared codes,
// s(t) from the LASSO over [alpha; phi] with weights blockdiag(Gamma, rho I);
// zero-shot policies theta~ = L s~ from a new task's descriptor alone. The
// mechanism is LifelongDictionary (dictionary.h) with descriptors; this file
// is the method: its options (config section `tadell:`) and registry entry.
#pragma once

#include "learners/dictionary.h"
#include "learners/learner.h"

namespace tadell {

struct TadellOptions : DictionaryOptions {
  template <class V>
  void Visit(V& v) {
    DictionaryOptions::Visit(v, /*with_rho=*/true);
  }
};

void RegisterTadell(MethodRegistry& registry);

}  // namespace tadell
