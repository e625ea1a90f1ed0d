// PG-ELLA (Bou Ammar et al. 2014; docs/method.md, section 4.3, Eqs. 2-5): the lifelong
// learner with one shared policy basis L and a sparse code per task, updated
// online on every presentation. The mechanism is LifelongDictionary
// (dictionary.h) without the descriptor basis; this file is the method:
// its options (config section `pg_ella:`) and its registry entry.
#pragma once

#include "learners/dictionary.h"
#include "learners/learner.h"

namespace tadell {

struct PgEllaOptions : DictionaryOptions {
  template <class V>
  void Visit(V& v) {
    DictionaryOptions::Visit(v, /*with_rho=*/false);
  }
};

void RegisterPgElla(MethodRegistry& registry);

}  // namespace tadell
