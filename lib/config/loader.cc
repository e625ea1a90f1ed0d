#include "config/loader.h"

#include <algorithm>
#include <fstream>

namespace tadell::config {

namespace {

std::string JoinLines(const std::vector<std::string>& errors) {
  std::string out;
  for (const auto& e : errors) out += (out.empty() ? "" : "\n") + e;
  return out;
}

std::string Location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& errors)
    : InputError(JoinLines(errors)), errors_(errors) {}

std::string Context::Where(const std::string& path) const {
  // The longest overridden prefix of `path` wins: `pg=...` covers `pg.sigma`.
  for (std::string p = path;;) {
    if (auto it = overrides_.find(p); it != overrides_.end())
      return "command-line override '" + it->second + "'";
    const auto dot = p.rfind('.');
    if (dot == std::string::npos) break;
    p.resize(dot);
  }
  if (auto it = marks_.find(path); it != marks_.end()) return Location(file_, it->second);
  return file_;
}

void Context::Error(const std::string& path, const std::string& message) {
  errors_.push_back(Where(path) + ": " + message);
}

void Context::ErrorAtMark(const YAML::Mark& mark, const std::string& message) {
  errors_.push_back(Location(file_, mark) + ": " + message);
}

void Context::ThrowIfErrors() const {
  if (!errors_.empty()) throw ConfigError(errors_);
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

namespace internal {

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

template <class T>
static bool ParseWhole(const std::string& s, T* out) {
  if (s.empty()) return false;
  const char* begin = s.data();
  if (*begin == '+') ++begin;
  auto [end, ec] = std::from_chars(begin, s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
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

}  // namespace internal

YAML::Node Reader::Child(const char* key) {
  visited_.emplace_back(key);
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& node = node_;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it->first.Scalar() == key) {
      ctx_.RecordMark(internal::Join(prefix_, key), it->first.Mark());
      return it->second;
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

void Reader::CheckUnknownKeys() {
  if (!node_ || !node_.IsMap()) return;
  const YAML::Node& node = node_;
  std::string allowed;
  for (const auto& k : visited_) allowed += (allowed.empty() ? "" : ", ") + k;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::find(visited_.begin(), visited_.end(), key) != visited_.end()) continue;
    const std::string path = internal::Join(prefix_, key);
    ctx_.RecordMark(path, it->first.Mark());
    std::string msg = "unknown key '" + path + "'";
    const std::string near = ClosestMatch(key, visited_);
    if (!near.empty()) msg += " (did you mean '" + internal::Join(prefix_, near) + "'?)";
    msg += "; allowed " +
           (prefix_.empty() ? std::string("top-level keys") : "keys in '" + prefix_ + "'") + ": " +
           allowed;
    ctx_.Error(path, msg);
  }
}

void Reader::operator()(const char* key, AutoNumber& value, const char*, const Range& range) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  double v = 0;
  if (child.IsScalar() && child.Scalar() == "auto") {
    value = {true, 0.0};
  } else if (!child.IsScalar() || !internal::ParseScalar(child, &v)) {
    ctx_.Error(path, "'" + path + "' must be auto or a number, got " + internal::Describe(child));
  } else if (!range.Contains(v)) {
    ctx_.Error(path, "'" + path + "' must be auto or a number " + range.Describe() + ", got " +
                         child.Scalar());
  } else {
    value = {false, v};
  }
}

void Reader::operator()(const char* key, std::vector<double>& value, const char*,
                        const Range& range) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  if (!child.IsSequence()) {
    ctx_.Error(path, "'" + path + "' must be a list of numbers, got " + internal::Describe(child));
    return;
  }
  std::vector<double> parsed;
  for (std::size_t i = 0; i < child.size(); ++i) {
    double v = 0;
    if (!child[i].IsScalar() || !internal::ParseScalar(child[i], &v)) {
      ctx_.Error(path, "'" + path + "' entry " + std::to_string(i) + " must be a number, got " +
                           internal::Describe(child[i]));
      return;
    }
    if (!range.Contains(v)) {
      ctx_.Error(path, "'" + path + "' entry " + std::to_string(i) + " must be " +
                           range.Describe() + ", got " + child[i].Scalar());
      return;
    }
    parsed.push_back(v);
  }
  value = parsed;
}

void Reader::operator()(const char* key, std::vector<std::vector<double>>& value, const char*,
                        const Range& range) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  const std::string expected = "'" + path + "' must be a list of [lo, hi] pairs";
  if (!child.IsSequence()) {
    ctx_.Error(path, expected + ", got " + internal::Describe(child));
    return;
  }
  std::vector<std::vector<double>> parsed;
  for (std::size_t i = 0; i < child.size(); ++i) {
    const YAML::Node row = child[i];
    double lo = 0, hi = 0;
    if (!row.IsSequence() || row.size() != 2 || !row[0].IsScalar() || !row[1].IsScalar() ||
        !internal::ParseScalar(row[0], &lo) || !internal::ParseScalar(row[1], &hi)) {
      ctx_.Error(path,
                 expected + "; entry " + std::to_string(i) + " is " + internal::Describe(row));
      return;
    }
    if (!(lo <= hi) || !range.Contains(lo) || !range.Contains(hi)) {
      ctx_.Error(path, expected + " with lo <= hi, each " + range.Describe() + "; entry " +
                           std::to_string(i) + " is [" + row[0].Scalar() + ", " + row[1].Scalar() +
                           "]");
      return;
    }
    parsed.push_back({lo, hi});
  }
  value = parsed;
}

void Reader::operator()(const char* key, std::vector<std::string>& value, const char*,
                        const AnyString&) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  if (!child.IsSequence()) {
    ctx_.Error(path, "'" + path + "' must be a list of strings, got " + internal::Describe(child));
    return;
  }
  std::vector<std::string> parsed;
  for (std::size_t i = 0; i < child.size(); ++i) {
    if (!child[i].IsScalar()) {
      ctx_.Error(path, "'" + path + "' entry " + std::to_string(i) + " must be a string, got " +
                           internal::Describe(child[i]));
      return;
    }
    parsed.push_back(child[i].Scalar());
  }
  value = parsed;
}

void Reader::operator()(const char* key, std::vector<std::string>& value, const char*,
                        const EachOneOf& allowed) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  const OneOf one_of{allowed.values};
  if (!child.IsSequence()) {
    ctx_.Error(path, "'" + path + "' must be a list of names (allowed: " + one_of.Describe() +
                         "), got " + internal::Describe(child));
    return;
  }
  std::vector<std::string> parsed;
  for (std::size_t i = 0; i < child.size(); ++i) {
    if (!child[i].IsScalar()) {
      ctx_.Error(path, "'" + path + "' entry " + std::to_string(i) + " must be a name, got " +
                           internal::Describe(child[i]));
      return;
    }
    const std::string name = child[i].Scalar();
    if (!one_of.Contains(name)) {
      std::string msg =
          "'" + path + "' entry '" + name + "' is unknown; allowed: " + one_of.Describe();
      const std::string near = ClosestMatch(name, allowed.values);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      ctx_.Error(path, msg);
      return;
    }
    if (std::find(parsed.begin(), parsed.end(), name) != parsed.end()) {
      ctx_.Error(path, "'" + path + "' lists '" + name + "' twice");
      return;
    }
    parsed.push_back(name);
  }
  value = parsed;
}

YAML::Node LoadYaml(const std::string& file, const std::vector<std::string>& overrides,
                    Context& ctx) {
  YAML::Node root;
  {
    std::ifstream in(file);
    if (!in) {
      ctx.ErrorAtMark(YAML::Mark::null_mark(), "cannot open config file");
      return root;
    }
    try {
      root = YAML::Load(in);
    } catch (const YAML::ParserException& e) {
      ctx.ErrorAtMark(e.mark, "YAML syntax error: " + e.msg);
      return root;
    }
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) {
    ctx.ErrorAtMark(root.Mark(),
                    "a config must be a mapping of keys, got " + internal::Describe(root));
    return root;
  }
  for (const std::string& text : overrides) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      ctx.ErrorAtMark(YAML::Mark::null_mark(),
                      "override '" + text + "' must look like key.path=value");
      continue;
    }
    const std::string path = text.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      ctx.ErrorAtMark(YAML::Mark::null_mark(), "override '" + text + "': bad YAML value: " + e.msg);
      continue;
    }
    ctx.RecordOverride(path, text);
    // Walk (and create) the maps along the path; Node::reset rebinds, where
    // assignment would overwrite the node's contents.
    YAML::Node cur;
    cur.reset(root);
    std::size_t start = 0;
    bool ok = true;
    while (true) {
      const auto dot = path.find('.', start);
      const std::string part =
          path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty()) {
        ctx.Error(path, "override '" + text + "' has an empty key");
        ok = false;
        break;
      }
      if (dot == std::string::npos) {
        cur[part] = value;
        break;
      }
      YAML::Node next = cur[part];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
        ctx.Error(path, "override '" + text + "': '" + path.substr(0, dot) + "' is not a mapping");
        ok = false;
        break;
      }
      if (!next.IsDefined() || next.IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      YAML::Node child = cur[part];
      cur.reset(child);
      start = dot + 1;
    }
    (void)ok;
  }
  return root;
}

}  // namespace tadell::config
