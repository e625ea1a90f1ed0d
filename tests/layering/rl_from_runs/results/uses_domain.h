// Not compiled: the `layering_catches_rl_include_from_runs` test expects the
// layering check to report this include too (results/ summarises score
// tables, never a domain's types).
#pragma once

#include "domains/domain.h"
