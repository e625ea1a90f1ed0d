#pragma once

#include <string>

namespace tadell {

std::string Version();      // e.g. "0.1.0"
std::string GitRevision();  // short hash, "-dirty" when built from a modified tree
std::string BuildType();    // CMAKE_BUILD_TYPE
std::string Compiler();     // compiler name and version

}  // namespace tadell
