// The YAML side of the options structs (schema.h): reading with errors that
// name file, line, column and key; command-line overrides `a.b=value`; and
// the resolved config (defaults filled in) written back as YAML.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/scalars.h"
#include "config/schema.h"
#include "core/check.h"
#include "core/format.h"

namespace tadell::config {

// Every problem found in a config, one per line; the CLI exits with status 2.
class ConfigError : public InputError {
 public:
  explicit ConfigError(const std::vector<std::string>& errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

// Where keys came from and what went wrong, shared by the whole load.
class Context {
 public:
  explicit Context(std::string file) : file_(std::move(file)) {}

  // "file:line:column" of a key, or the command-line override that set it.
  std::string Where(const std::string& path) const;
  void Error(const std::string& path, const std::string& message);
  // An error about a part of `path`'s value (a list entry) at `mark`, unless
  // the value came from an override, which is then named instead.
  void ErrorAt(const std::string& path, const YAML::Mark& mark, const std::string& message);
  void ErrorAtMark(const YAML::Mark& mark, const std::string& message);
  // An error of the override `text` itself ("command-line override 'a=1': ...").
  void OverrideError(const std::string& text, const std::string& message);
  void ThrowIfErrors() const;
  bool HasErrors() const { return !errors_.empty(); }

  void RecordMark(const std::string& path, const YAML::Mark& mark) { marks_[path] = mark; }
  // Override `text` set `path`, or created the mapping `path` on its way to
  // `key` (`foo.bar=1` creates `foo`): errors about `path` name `text`.
  void RecordOverride(const std::string& path, const std::string& text, const std::string& key) {
    overrides_[path] = {text, key};
  }
  // The key of the override that set or created exactly `path`, else "".
  std::string OverrideKey(const std::string& path) const;
  const std::string& file() const { return file_; }

 private:
  struct Override {
    std::string text;  // as typed: "foo.bar=1"
    std::string key;   // "foo.bar"
  };
  // The override covering `path` (the longest overridden prefix), or null.
  const Override* Covering(const std::string& path) const;

  std::string file_;
  std::map<std::string, YAML::Mark> marks_;
  std::map<std::string, Override> overrides_;
  std::vector<std::string> errors_;
};

// "" when `name` may name a run's results directory, else why not: empty,
// "." or "..", holding '/' or a control character, or longer than 255 bytes
// (a file name's limit, NAME_MAX).
std::string RunNameProblem(const std::string& name);

// The closest of `candidates` to `word` by edit distance, or "" if none is close.
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

namespace internal {

inline std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

}  // namespace internal

// Reads one YAML mapping into an options struct.
class Reader {
 public:
  Reader(const YAML::Node& node, std::string prefix, Context& ctx)
      : node_(node), prefix_(std::move(prefix)), ctx_(ctx) {}

  template <Visitable T>
  static void Read(const YAML::Node& node, const std::string& prefix, Context& ctx, T& value) {
    if (node && !node.IsNull() && !node.IsMap()) {
      ctx.Error(prefix,
                "'" + prefix + "' must be a mapping of keys, got " + internal::Describe(node));
      return;
    }
    Reader r(node, prefix, ctx);
    value.Visit(r);
    r.CheckUnknownKeys();
  }

  // A nested options struct.
  template <Visitable T>
  void operator()(const char* key, T& value, const char* /*doc*/) {
    const YAML::Node child = Child(key);
    if (!child) return;
    Read(child, internal::Join(prefix_, key), ctx_, value);
  }

  // A scalar with a numeric range.
  template <class T>
  requires(std::is_arithmetic_v<T>) void operator()(const char* key, T& value, const char* /*doc*/,
                                                    const Range& range) {
    const YAML::Node child = Child(key);
    if (!child) return;
    const std::string path = internal::Join(prefix_, key);
    T parsed{};
    if (!ScalarOrError(child, path, &parsed)) return;
    if (!range.Contains(static_cast<double>(parsed))) {
      ctx_.Error(path, "'" + path + "' must be " + range.Describe() + ", got " + child.Scalar());
      return;
    }
    value = parsed;
  }

  void operator()(const char* key, bool& value, const char* /*doc*/) {
    const YAML::Node child = Child(key);
    if (!child) return;
    bool parsed = false;
    if (ScalarOrError(child, internal::Join(prefix_, key), &parsed)) value = parsed;
  }

  void operator()(const char* key, std::string& value, const char* /*doc*/, const OneOf& allowed) {
    const YAML::Node child = Child(key);
    if (!child) return;
    const std::string path = internal::Join(prefix_, key);
    std::string parsed;
    if (!ScalarOrError(child, path, &parsed)) return;
    if (!allowed.Contains(parsed)) {
      std::string msg = "'" + path + "' is '" + parsed + "'; allowed: " + allowed.Describe();
      const std::string near = ClosestMatch(parsed, allowed.values);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      ctx_.Error(path, msg);
      return;
    }
    value = parsed;
  }

  // An enum read as one of its names: the checks and messages of OneOf.
  template <NamedEnum E>
  void operator()(const char* key, E& value, const char* doc, const Choice&) {
    std::string name = ToString(value);
    (*this)(key, name, doc, OneOf{EnumNameList<E>()});
    const std::optional<E> parsed = ParseEnum<E>(name);
    TADELL_CHECK(parsed.has_value());  // OneOf kept `name` or took an allowed one
    value = *parsed;
  }

  void operator()(const char* key, std::string& value, const char* /*doc*/, const AnyString&) {
    const YAML::Node child = Child(key);
    if (!child) return;
    std::string parsed;
    if (ScalarOrError(child, internal::Join(prefix_, key), &parsed)) value = parsed;
  }

  // A run name (RunName): a string that RunNameProblem accepts.
  void operator()(const char* key, std::string& value, const char* /*doc*/, const RunName&);

  // `auto` or a number in `range`.
  void operator()(const char* key, AutoNumber& value, const char* doc, const Range& range);

  // A list of numbers, each in `range`.
  void operator()(const char* key, std::vector<double>& value, const char* doc, const Range& range);
  // A list of [lo, hi] pairs.
  void operator()(const char* key, std::vector<std::vector<double>>& value, const char* doc,
                  const Range& range);
  // A list of strings (checked elsewhere).
  void operator()(const char* key, std::vector<std::string>& value, const char* doc,
                  const AnyString&);
  // A list of names, each allowed.
  void operator()(const char* key, std::vector<std::string>& value, const char* doc,
                  const EachOneOf& allowed);

 private:
  YAML::Node Child(const char* key);
  template <class T>
  bool ScalarOrError(const YAML::Node& n, const std::string& path, T* out) {
    if (!n.IsScalar() || !internal::ParseScalar(n, out)) {
      ctx_.Error(path, "'" + path + "' must be " + internal::TypeName<T>() + ", got " +
                           internal::Describe(n));
      return false;
    }
    return true;
  }
  void CheckUnknownKeys();

  YAML::Node node_;
  std::string prefix_;
  Context& ctx_;
  std::vector<std::string> visited_;
};

// Writes an options struct as YAML (every field, defaults included), each
// key preceded by its documentation as a comment when `comments` is set.
class Writer {
 public:
  Writer(YAML::Emitter& out, bool comments) : out_(out), comments_(comments) {}

  template <Visitable T>
  void operator()(const char* key, T& value, const char* doc) {
    out_ << YAML::Key << key << YAML::Value;
    Comment(doc);
    out_ << YAML::BeginMap;
    value.Visit(*this);
    out_ << YAML::EndMap;
  }
  template <class T, class C>
  void operator()(const char* key, T& value, const char* doc, const C&) {
    out_ << YAML::Key << key << YAML::Value;
    Emit(value);
    Comment(doc);
  }
  void operator()(const char* key, bool& value, const char* doc) {
    out_ << YAML::Key << key << YAML::Value << (value ? "true" : "false");
    Comment(doc);
  }

 private:
  void Comment(const char* doc) {
    if (comments_ && doc && *doc) out_ << YAML::Comment(doc);
  }
  void Emit(double v) { out_ << FormatDouble(v); }
  void Emit(const AutoNumber& v) {
    if (v.is_auto)
      out_ << "auto";
    else
      Emit(v.value);
  }
  void Emit(int v) { out_ << v; }
  void Emit(std::uint64_t v) { out_ << v; }
  void Emit(const std::string& v) { out_ << YAML::DoubleQuoted << v; }
  template <NamedEnum E>
  void Emit(E v) {
    Emit(ToString(v));  // as the string it was before it became an enum
  }
  void Emit(const std::vector<double>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (double x : v) out_ << FormatDouble(x);
    out_ << YAML::EndSeq;
  }
  void Emit(const std::vector<std::string>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const auto& x : v) out_ << x;
    out_ << YAML::EndSeq;
  }
  void Emit(const std::vector<std::vector<double>>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (const auto& row : v) Emit(row);
    out_ << YAML::EndSeq;
  }

  YAML::Emitter& out_;
  bool comments_;
};

// The largest config file read: anything bigger is refused before parsing.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;  // 1 MiB

// The text of config file `file` as the loader reads it; when it cannot be
// opened, holds more than kMaxConfigBytes or has CR-only line endings,
// *problem says so (at *mark, or a null mark) and the text is "".
std::string ReadConfigText(const std::string& file, std::string* problem, YAML::Mark* mark);

// Parses `file`, applies the overrides ("a.b=value", value parsed as YAML),
// and returns the root node; syntax errors and malformed overrides go to ctx.
YAML::Node LoadYaml(const std::string& file, const std::vector<std::string>& overrides,
                    Context& ctx);

// Reads any YAML file as strictly as a config file (one document, every key
// of every mapping once); throws ConfigError naming file, line and column.
YAML::Node LoadStrictYamlFile(const std::string& file);

// Reads `file` with `overrides` into `options`; throws ConfigError listing
// every problem. `validate(options, ctx)` adds cross-field checks.
template <Visitable T, class Validate>
void Load(const std::string& file, const std::vector<std::string>& overrides, T& options,
          Validate&& validate) {
  Context ctx(file);
  const YAML::Node root = LoadYaml(file, overrides, ctx);
  ctx.ThrowIfErrors();
  Reader::Read(root, "", ctx, options);
  if (!ctx.HasErrors()) validate(options, ctx);
  ctx.ThrowIfErrors();
}

// The resolved config as YAML text.
template <Visitable T>
std::string ToYaml(T& options, bool comments) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer w(out, comments);
  options.Visit(w);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace tadell::config
