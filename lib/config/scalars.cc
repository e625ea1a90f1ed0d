#include "config/scalars.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace tadell::config::internal {

namespace {

// The whole of `s` as a T (std::from_chars, after an optional '+').
template <class T>
bool ParseWhole(const std::string& s, T* out) {
  if (s.empty()) return false;
  const char* begin = s.data();
  if (*begin == '+') ++begin;
  auto [end, ec] = std::from_chars(begin, s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::string Describe(const YAML::Node& node) {
  if (!node || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "an unknown node";
}

bool ParseScalar(const YAML::Node& n, bool* out) {
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") {
    *out = true;
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE") {
    *out = false;
    return true;
  }
  return false;
}

bool ParseScalar(const YAML::Node& n, int* out) { return ParseWhole(n.Scalar(), out); }

bool ParseScalar(const YAML::Node& n, std::uint64_t* out) {
  return !n.Scalar().starts_with('-') && ParseWhole(n.Scalar(), out);
}

bool ParseScalar(const YAML::Node& n, double* out) {
  return ParseWhole(n.Scalar(), out) && std::isfinite(*out);
}

bool ParseScalar(const YAML::Node& n, std::string* out) {
  *out = n.Scalar();
  return true;
}

}  // namespace tadell::config::internal
