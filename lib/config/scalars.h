// YAML scalars as config values: the strict conversions behind
// config::Reader (loader.h), and the words its messages use for what a
// field wants ("must be an integer") and what it got ("got a list").
#pragma once

#include <cstdint>
#include <string>
#include <type_traits>

#include <yaml-cpp/yaml.h>

namespace tadell::config::internal {

// "nothing", "'<scalar>'", "a list", "a mapping": for "got ..." in messages.
std::string Describe(const YAML::Node& node);

// Whether the scalar `n` is a whole value of the type, then stored in *out:
// true/false (also True, TRUE, False, FALSE); an integer or a finite number
// in full (an optional leading '+', nothing left over; a std::uint64_t
// without a sign '-'); any scalar as a string.
bool ParseScalar(const YAML::Node& n, bool* out);
bool ParseScalar(const YAML::Node& n, int* out);
bool ParseScalar(const YAML::Node& n, std::uint64_t* out);
bool ParseScalar(const YAML::Node& n, double* out);
bool ParseScalar(const YAML::Node& n, std::string* out);

// What a field of type T must be, for "must be ..." in messages.
template <class T>
constexpr const char* TypeName() {
  if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_same_v<T, int>)
    return "an integer";
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return "a non-negative integer";
  else if constexpr (std::is_same_v<T, double>)
    return "a number";
  else if constexpr (std::is_same_v<T, std::string>)
    return "a string";
  else
    return "a value";
}

}  // namespace tadell::config::internal
