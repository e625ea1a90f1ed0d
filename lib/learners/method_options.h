// The options of every configurable method, one section each at the top
// level of a config (`pg_ella:`, `tadell:`).
#pragma once

#include "learners/dictionary.h"

namespace tadell {

struct MethodOptions {
  PgEllaOptions pg_ella;
  TadellOptions tadell;
};

}  // namespace tadell
