// Not compiled: the `layering_catches_upward_include` test runs the layering
// check on this directory and expects it to report this include (core may
// include only core).
#pragma once

#include "runs/runner.h"
