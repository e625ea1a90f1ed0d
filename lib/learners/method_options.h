// The options of every configurable method, one section each at the top
// level of a config (`pg_ella:`, `tadell:`, `go_mtl:`, `tademtl:`, `sinapov:`).
#pragma once

#include "learners/batch_dictionary.h"
#include "learners/dictionary.h"
#include "learners/sinapov.h"

namespace tadell {

struct MethodOptions {
  PgEllaOptions pg_ella;
  TadellOptions tadell;
  GoMtlOptions go_mtl;
  TadeMtlOptions tademtl;
  SinapovOptions sinapov;
};

}  // namespace tadell
