#include "config/utf8_check.h"

#include <cstdio>

#include "core/text.h"

namespace tadell::config {

std::string Utf8Problem(const std::string& text) {
  const std::size_t at = InvalidUtf8At(text);
  if (at == std::string::npos) return "";
  char byte[8];
  std::snprintf(byte, sizeof(byte), "0x%02x", static_cast<unsigned char>(text[at]));
  // (Appended piece by piece: GCC 12 warns of a bogus memcpy overlap.)
  std::string out = "'";
  out += Printable(text);
  out += "' is not valid UTF-8 (byte ";
  out += byte;
  out += " at offset " + std::to_string(at) + ")";
  return out;
}

void CheckUtf8(const YAML::Node& node, const std::string& path,
               const std::function<void(const YAML::Mark&, const std::string&)>& error) {
  if (node.IsScalar()) {
    if (const std::string why = Utf8Problem(node.Scalar()); !why.empty())
      error(node.Mark(), "the value of '" + Printable(path) + "': " + why);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      CheckUtf8(node[i], path + "[" + std::to_string(i) + "]", error);
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (const std::string why = Utf8Problem(key); !why.empty())
        error(kv.first.Mark(), "the key " + why);
      CheckUtf8(kv.second, path.empty() ? key : path + "." + key, error);
    }
  }
}

}  // namespace tadell::config
