// Every string of a config is UTF-8: result files (JSON, CSV) and messages
// carry them, and a byte that is not UTF-8 would fail a run half-way.
#pragma once

#include <functional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace tadell::config {

// Calls `error(mark, message)` for every key or scalar below `node` that is
// not valid UTF-8, naming its key path and the offending byte.
void CheckUtf8(const YAML::Node& node, const std::string& path,
               const std::function<void(const YAML::Mark&, const std::string&)>& error);

// "" when `text` is valid UTF-8, else what is wrong with it.
std::string Utf8Problem(const std::string& text);

}  // namespace tadell::config
