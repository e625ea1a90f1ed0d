// The options of every configurable method, one section each at the top
// level of a config (`pg_ella:`, `tadell:`, `go_mtl:`, `tademtl:`,
// `sinapov:`, `descriptor_ridge:`; a method's registry entry names its section).
#pragma once

#include "learners/descriptor_ridge.h"
#include "learners/go_mtl.h"
#include "learners/pg_ella.h"
#include "learners/sinapov.h"
#include "learners/tadell.h"
#include "learners/tademtl.h"

namespace tadell {

struct MethodOptions {
  PgEllaOptions pg_ella;
  TadellOptions tadell;
  GoMtlOptions go_mtl;
  TadeMtlOptions tademtl;
  SinapovOptions sinapov;
  DescriptorRidgeOptions descriptor_ridge;

  // The sections, visited at the top level of ExperimentConfig.
  template <class V>
  void Visit(V& v) {
    v("pg_ella", pg_ella, "PG-ELLA options");
    v("tadell", tadell, "TaDeLL options");
    v("go_mtl", go_mtl, "GO-MTL options");
    v("tademtl", tademtl, "TaDeMTL options");
    v("sinapov", sinapov, "Sinapov et al. options");
    v("descriptor_ridge", descriptor_ridge, "the direct descriptor-to-policy ridge regression");
  }
};

}  // namespace tadell
