#include "config/loader.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>

#include "config/utf8_check.h"
#include "core/text.h"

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

}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& errors)
    : InputError(JoinLines(errors)), errors_(errors) {}

const Context::Override* Context::Covering(const std::string& path) const {
  // The longest overridden prefix of `path` wins: `pg=...` covers `pg.sigma`.
  for (std::string p = path;;) {
    if (auto it = overrides_.find(p); it != overrides_.end()) return &it->second;
    const auto dot = p.rfind('.');
    if (dot == std::string::npos) return nullptr;
    p.resize(dot);
  }
}

std::string Context::OverrideKey(const std::string& path) const {
  const auto it = overrides_.find(path);
  return it == overrides_.end() ? std::string() : it->second.key;
}

std::string Context::Where(const std::string& path) const {
  if (const Override* o = Covering(path)) return "command-line override '" + o->text + "'";
  if (auto it = marks_.find(path); it != marks_.end()) return Location(file_, it->second);
  return file_;
}

void Context::Error(const std::string& path, const std::string& message) {
  errors_.push_back(Where(path) + ": " + message);
}

void Context::ErrorAt(const std::string& path, const YAML::Mark& mark, const std::string& message) {
  // An override's value has marks too, but of the override's text.
  if (Covering(path) || mark.is_null()) return Error(path, message);
  ErrorAtMark(mark, message);
}

void Context::ErrorAtMark(const YAML::Mark& mark, const std::string& message) {
  errors_.push_back(Location(file_, mark) + ": " + message);
}

void Context::OverrideError(const std::string& text, const std::string& message) {
  errors_.push_back("command-line override '" + text + "': " + message);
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
    // An override that created this key names it as typed: `foo.bar=1` has
    // the unknown key 'foo.bar' (and `pgg.sigma=1` means 'pg.sigma').
    const std::string typed = ctx_.OverrideKey(path);
    const std::string rest = typed.size() > path.size() ? typed.substr(path.size()) : "";
    std::string msg = "unknown key '" + path + rest + "'";
    const std::string near = ClosestMatch(key, visited_);
    if (!near.empty()) msg += " (did you mean '" + internal::Join(prefix_, near) + rest + "'?)";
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

// The list readers report every bad entry (each at its own position), not
// only the first, and leave `value` unchanged if any entry is bad.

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
  bool ok = true;
  for (std::size_t i = 0; i < child.size(); ++i) {
    const YAML::Node entry = child[i];
    double v = 0;
    if (!entry.IsScalar() || !internal::ParseScalar(entry, &v)) {
      ctx_.ErrorAt(path, entry.Mark(),
                   "'" + path + "' entry " + std::to_string(i) + " must be a number, got " +
                       internal::Describe(entry));
      ok = false;
    } else if (!range.Contains(v)) {
      ctx_.ErrorAt(path, entry.Mark(),
                   "'" + path + "' entry " + std::to_string(i) + " must be " + range.Describe() +
                       ", got " + entry.Scalar());
      ok = false;
    }
    parsed.push_back(v);
  }
  if (ok) value = parsed;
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
  bool ok = true;
  for (std::size_t i = 0; i < child.size(); ++i) {
    const YAML::Node row = child[i];
    double lo = 0, hi = 0;
    if (!row.IsSequence() || row.size() != 2 || !row[0].IsScalar() || !row[1].IsScalar() ||
        !internal::ParseScalar(row[0], &lo) || !internal::ParseScalar(row[1], &hi)) {
      ctx_.ErrorAt(path, row.Mark(),
                   expected + "; entry " + std::to_string(i) + " is " + internal::Describe(row));
      ok = false;
    } else if (!(lo <= hi) || !range.Contains(lo) || !range.Contains(hi)) {
      ctx_.ErrorAt(path, row.Mark(),
                   expected + " with lo <= hi, each " + range.Describe() + "; entry " +
                       std::to_string(i) + " is [" + row[0].Scalar() + ", " + row[1].Scalar() +
                       "]");
      ok = false;
    }
    parsed.push_back({lo, hi});
  }
  if (ok) value = parsed;
}

void Reader::operator()(const char* key, std::string& value, const char*, const RunName&) {
  const YAML::Node child = Child(key);
  if (!child) return;
  const std::string path = internal::Join(prefix_, key);
  std::string parsed;
  if (!ScalarOrError(child, path, &parsed)) return;
  if (const std::string why = RunNameProblem(parsed); !why.empty()) {
    ctx_.Error(path, "'" + path + "' = '" + PrintableCut(parsed) + "' " + why +
                         " (it names the results directory results/<name>/)");
    return;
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
  bool ok = true;
  for (std::size_t i = 0; i < child.size(); ++i) {
    const YAML::Node entry = child[i];
    if (!entry.IsScalar()) {
      ctx_.ErrorAt(path, entry.Mark(),
                   "'" + path + "' entry " + std::to_string(i) + " must be a string, got " +
                       internal::Describe(entry));
      ok = false;
      continue;
    }
    parsed.push_back(entry.Scalar());
  }
  if (ok) value = parsed;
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
  bool ok = true;
  for (std::size_t i = 0; i < child.size(); ++i) {
    const YAML::Node entry = child[i];
    if (!entry.IsScalar()) {
      ctx_.ErrorAt(path, entry.Mark(),
                   "'" + path + "' entry " + std::to_string(i) + " must be a name, got " +
                       internal::Describe(entry));
      ok = false;
      continue;
    }
    const std::string name = entry.Scalar();
    if (!one_of.Contains(name)) {
      std::string msg =
          "'" + path + "' entry '" + name + "' is unknown; allowed: " + one_of.Describe();
      const std::string near = ClosestMatch(name, allowed.values);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      ctx_.ErrorAt(path, entry.Mark(), msg);
      ok = false;
      continue;
    }
    if (std::find(parsed.begin(), parsed.end(), name) != parsed.end()) {
      ctx_.ErrorAt(path, entry.Mark(), "'" + path + "' lists '" + name + "' twice");
      ok = false;
      continue;
    }
    parsed.push_back(name);
  }
  if (ok) value = parsed;
}

namespace {

// Checks that every mapping in a document, at any depth, has each key once
// and only names as keys. yaml-cpp keeps both entries of a repeated key, and
// lookups find the first: without this check `trials: 2` then `trials: 5`
// would silently run 2 trials, and a second `pg:` would drop a section.
class KeyChecker {
 public:
  using Report = std::function<void(const YAML::Mark&, const std::string&)>;
  // `in_file`: the document is the config file, so the first of two equal
  // keys is named by its line (an override's text has no useful lines).
  KeyChecker(Report report, bool in_file) : report_(std::move(report)), in_file_(in_file) {}

  void Check(const YAML::Node& node, const std::string& prefix, int depth = 0) {
    // Aliases can make a document recursive (`x: &a [*a]`) or exponentially
    // large; a config is a few levels deep, so both bounds are generous.
    if (stopped_) return;
    if (depth > kMaxDepth || ++visited_ > kMaxNodes) {
      // The top-level key: the full path of a recursive alias never ends.
      const std::string top = prefix.substr(0, prefix.find_first_of(".["));
      report_(node.Mark(), "'" + top + "' is nested too deeply or too large (over " +
                               std::to_string(kMaxDepth) + " levels or " +
                               std::to_string(kMaxNodes) + " nodes; a recursive alias?)");
      stopped_ = true;
      return;
    }
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        Check(node[i], prefix + "[" + std::to_string(i) + "]", depth + 1);
      return;
    }
    if (!node.IsMap()) return;
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      // A copy: yaml-cpp's iterator hands out a temporary pair, so a reference
      // to its `first` dangles after this statement (ASan:
      // stack-use-after-scope).
      const YAML::Node key = it->first;
      if (!key.IsScalar()) {
        report_(key.Mark(), "a key must be a name, got " + internal::Describe(key) +
                                (prefix.empty() ? "" : " in '" + prefix + "'"));
        continue;
      }
      const std::string path = internal::Join(prefix, key.Scalar());
      const auto [first, inserted] = seen.emplace(key.Scalar(), key.Mark());
      if (!inserted)
        report_(key.Mark(),
                "duplicate key '" + path + "'" +
                    (in_file_ ? " (first at line " + std::to_string(first->second.line + 1) + ")"
                              : std::string()));
      Check(it->second, path, depth + 1);
    }
  }

 private:
  static constexpr int kMaxDepth = 64;
  static constexpr long kMaxNodes = 1'000'000;
  Report report_;
  bool in_file_;
  long visited_ = 0;
  bool stopped_ = false;
};

// Parses the config file: one YAML document whose keys are all distinct.
// *no_document is set when it holds none (empty, only comments or blank).
YAML::Node ParseConfigFile(const std::string& file, Context& ctx, bool* no_document = nullptr) {
  std::string problem;
  YAML::Mark mark = YAML::Mark::null_mark();
  const std::string text = ReadConfigText(file, &problem, &mark);
  if (!problem.empty()) {
    ctx.ErrorAtMark(mark, problem);
    return {};
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    ctx.ErrorAtMark(e.mark, "YAML syntax error: " + e.msg);
    return {};
  }
  // A trailing `---` leaves an empty document, harmless; any later document
  // with content is an error (YAML::Load would silently read only the first).
  bool several = false;
  for (std::size_t i = 1; i < documents.size(); ++i) {
    if (!documents[i].IsDefined() || documents[i].IsNull()) continue;
    ctx.ErrorAtMark(documents[i].Mark(),
                    "a second YAML document (after '---'); a config is one document");
    several = true;
  }
  if (several) return {};
  YAML::Node root = YAML::Node(YAML::NodeType::Map);
  if (!documents.empty() && !documents[0].IsNull()) root = documents[0];
  if (no_document) *no_document = documents.empty() || documents[0].IsNull();
  KeyChecker([&ctx](const YAML::Mark& mark,
                    const std::string& message) { ctx.ErrorAtMark(mark, message); },
             /*in_file=*/true)
      .Check(root, "");
  return root;
}

// A file without a document would run every default, silently: most likely
// the wrong file. (`{}` says "every default"; with overrides the keys come
// from the command line.) True when refused.
bool RefusedAsEmpty(bool no_document, const std::vector<std::string>& overrides, Context& ctx) {
  if (!no_document || !overrides.empty()) return false;
  ctx.ErrorAtMark(YAML::Mark::null_mark(),
                  "no keys: is this the right file? (it is empty or only comments; for every "
                  "default write {})");
  return true;
}

// "a.b.c" -> {a, b, c} (an empty part stays, for the error).
std::vector<std::string> SplitKeyPath(const std::string& path) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace

YAML::Node LoadYaml(const std::string& file, const std::vector<std::string>& overrides,
                    Context& ctx) {
  bool no_document = false;
  YAML::Node root = ParseConfigFile(file, ctx, &no_document);
  if (ctx.HasErrors()) return root;
  if (RefusedAsEmpty(no_document, overrides, ctx)) return root;
  CheckUtf8(root, "", [&ctx](const YAML::Mark& m, const std::string& e) { ctx.ErrorAtMark(m, e); });
  if (!root.IsMap()) {
    ctx.ErrorAtMark(root.Mark(),
                    "a config must be a mapping of keys, got " + internal::Describe(root));
    return root;
  }
  for (const std::string& text : overrides) {
    if (const std::string why = Utf8Problem(text); !why.empty()) {
      ctx.OverrideError(Printable(text), why);
      continue;
    }
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      ctx.OverrideError(text, "must look like key.path=value");
      continue;
    }
    const std::string path = text.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::ParserException& e) {
      ctx.OverrideError(text, "bad YAML value: " + e.msg);
      continue;
    }
    bool value_ok = true;
    KeyChecker(
        [&](const YAML::Mark&, const std::string& message) {
          ctx.OverrideError(text, message);
          value_ok = false;
        },
        /*in_file=*/false)
        .Check(value, path);
    if (!value_ok) continue;
    const std::vector<std::string> parts = SplitKeyPath(path);
    if (std::find(parts.begin(), parts.end(), "") != parts.end()) {
      ctx.OverrideError(text, "empty key in '" + path + "'");
      continue;
    }
    // Walk (and create) the maps along the path; Node::reset rebinds, where
    // assignment would overwrite the node's contents. A mapping the override
    // creates is its own: errors about it (an unknown key `foo` of
    // `foo.bar=1`) name the override, not the file.
    YAML::Node cur;
    cur.reset(root);
    std::string prefix;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const std::string& part = parts[i];
      prefix = internal::Join(prefix, part);
      if (i + 1 == parts.size()) {
        cur[part] = value;
        ctx.RecordOverride(prefix, text, path);
        break;
      }
      YAML::Node next = cur[part];
      if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
        ctx.OverrideError(text, "'" + prefix + "' is not a mapping");
        break;
      }
      if (!next.IsDefined() || next.IsNull()) {
        cur[part] = YAML::Node(YAML::NodeType::Map);
        ctx.RecordOverride(prefix, text, path);
      }
      YAML::Node child = cur[part];
      cur.reset(child);
    }
  }
  return root;
}

YAML::Node LoadStrictYamlFile(const std::string& file) {
  Context ctx(file);
  YAML::Node root = ParseConfigFile(file, ctx);
  ctx.ThrowIfErrors();
  return root;
}

}  // namespace tadell::config
