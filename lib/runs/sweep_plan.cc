#include "runs/sweep_plan.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "core/check.h"

namespace tadell {

namespace {

constexpr std::size_t kMaxLabel = 200;  // bytes; a file name may have 255

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// Splits `text` at `sep` where it stands outside brackets, braces and
// quotes; `found` says whether it did anywhere.
std::vector<std::string> SplitTopLevel(const std::string& text, char sep, bool* found) {
  std::vector<std::string> parts(1);
  std::vector<char> open;
  char quote = 0;
  *found = false;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{' || c == '(') {
      open.push_back(c);
    } else if (c == ']' || c == '}' || c == ')') {
      const char want = c == ']' ? '[' : c == '}' ? '{' : '(';
      if (open.empty() || open.back() != want)
        throw InputError("'" + text + "': unbalanced '" + std::string(1, c) + "'");
      open.pop_back();
    } else if (c == sep && open.empty()) {
      *found = true;
      parts.emplace_back();
      continue;
    }
    parts.back() += c;
  }
  if (quote) throw InputError("'" + text + "': unclosed quote");
  if (!open.empty()) throw InputError("'" + text + "': unclosed '" + std::string(1, open.back()) + "'");
  return parts;
}

// The keys of `key1,key2`: dotted names of letters, digits and '_'.
std::vector<std::string> ParseKeys(const std::string& text, const std::string& where) {
  bool several = false;
  std::vector<std::string> keys = SplitTopLevel(text, ',', &several);
  std::set<std::string> seen;
  for (std::string& key : keys) {
    key = Trim(key);
    bool ok = !key.empty() && key.front() != '.' && key.back() != '.' &&
              key.find("..") == std::string::npos;
    for (char c : key)
      ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.');
    if (!ok)
      throw InputError(where + ": '" + key +
                       "' is not a config key (dotted names such as pg.sigma; several keys set "
                       "together are written key1,key2=...)");
    if (!seen.insert(key).second) throw InputError(where + ": the key '" + key + "' is repeated");
  }
  return keys;
}

// A tied axis is named by its keys' common last part ("k" of tadell.k and
// pg_ella.k), else by its keys joined with '+'.
std::string AxisName(const std::vector<std::string>& keys) {
  if (keys.size() == 1) return keys[0];
  auto last = [](const std::string& k) { return k.substr(k.find_last_of('.') + 1); };
  const std::string common = last(keys[0]);
  bool same = true;
  for (const auto& k : keys) same = same && last(k) == common;
  if (same) return common;
  std::string name;
  for (const auto& k : keys) name += (name.empty() ? "" : "+") + k;
  return name;
}

// A value as part of a directory name: letters, digits and ._+- kept,
// brackets, braces and quotes dropped, anything else '_'.
std::string LabelValue(const std::string& value) {
  std::string out;
  for (char c : value) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '.' || c == '_' || c == '+' || c == '-')
      out += c;
    else if (c == '[' || c == ']' || c == '{' || c == '}' || c == '\'' || c == '"')
      continue;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  while (!out.empty() && out.front() == '_') out.erase(out.begin());
  return out.empty() ? "_" : out;
}

std::string OverrideKey(const std::string& override_text) {
  return override_text.substr(0, override_text.find('='));
}

// `a` is `b` or a mapping above it (pg and pg.sigma).
bool Covers(const std::string& a, const std::string& b) {
  return a == b || (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '.');
}

}  // namespace

std::vector<std::string> SplitSweepValues(const std::string& text) {
  if (Trim(text).empty()) return {text};
  bool bars = false, commas = false;
  std::vector<std::string> values = SplitTopLevel(text, '|', &bars);
  if (!bars) values = SplitTopLevel(text, ',', &commas);
  for (std::string& v : values) {
    v = Trim(v);
    if (v.empty())
      throw InputError("'" + text + "': an empty value (values are separated by ',' or '|')");
  }
  return values;
}

SweepAxis ParseSweepArgument(const std::string& text) {
  const std::string where = "sweep argument '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where + ": must look like key=value or key=v1,v2,...");
  SweepAxis axis;
  axis.keys = ParseKeys(text.substr(0, eq), where);
  try {
    axis.values = SplitSweepValues(text.substr(eq + 1));
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() != axis.values.size())
    throw InputError(where + ": a value is repeated");
  axis.name = AxisName(axis.keys);
  return axis;
}

std::vector<SweepAxis> ReadSweepFile(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError("--grid " + file + " is a directory, not a YAML grid file");
  const YAML::Node root = config::LoadStrictYamlFile(file);
  auto where = [&file](const YAML::Mark& m) {
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  if (!root.IsMap() || root.size() == 0)
    throw InputError(file + ": a grid file is a mapping of config keys to lists of values, e.g. "
                            "'pg.sigma: [0.1, 0.5]'");
  std::vector<SweepAxis> axes;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: the iterator's pair is a temporary
    const YAML::Node value = it->second;
    const std::string at = where(key.Mark());
    SweepAxis axis;
    if (key.Scalar() == "variants") {
      if (!value.IsMap() || value.size() == 0)
        throw InputError(at + ": 'variants' must map names to mappings of key: value, e.g. "
                              "'variants: {literal: {descriptor.constant: 0}, shipped: {}}'");
      axis.name = "variant";
      std::set<std::string> all_keys;
      for (auto v = value.begin(); v != value.end(); ++v) {
        const YAML::Node name = v->first;
        const YAML::Node sets = v->second;
        const std::string vat = where(name.Mark());
        const std::string label = LabelValue(name.Scalar());
        if (!name.IsScalar() || label != name.Scalar())
          throw InputError(vat + ": a variant's name is letters, digits and ._+- (got '" +
                           name.Scalar() + "')");
        if (!sets.IsMap() && !sets.IsNull())
          throw InputError(vat + ": variant '" + name.Scalar() +
                           "' must be a mapping of key: value ({} for none)");
        std::vector<std::string> overrides;
        if (sets.IsMap())
          for (auto kv = sets.begin(); kv != sets.end(); ++kv) {
            const YAML::Node k = kv->first;
            const YAML::Node val = kv->second;
            for (const std::string& one : ParseKeys(k.Scalar(), where(k.Mark()))) {
              YAML::Emitter out;
              out << YAML::Flow << val;
              overrides.push_back(one + "=" + out.c_str());
              all_keys.insert(one);
            }
          }
        axis.values.push_back(name.Scalar());
        axis.variant_overrides.push_back(std::move(overrides));
      }
      axis.keys.assign(all_keys.begin(), all_keys.end());
      if (axis.keys.empty()) axis.keys.push_back("variant");  // none sets anything
      axes.push_back(std::move(axis));
      continue;
    }
    axis.keys = ParseKeys(key.Scalar(), at);
    if (!value.IsSequence() || value.size() == 0)
      throw InputError(at + ": '" + key.Scalar() +
                       "' must be a non-empty list of the values to try, e.g. [0.1, 0.5] (one "
                       "fixed value is a list of one; a list value is a list of lists)");
    for (std::size_t i = 0; i < value.size(); ++i) {
      YAML::Emitter out;
      out << YAML::Flow << value[i];
      axis.values.push_back(out.c_str());
    }
    if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() !=
        axis.values.size())
      throw InputError(at + ": '" + key.Scalar() + "' repeats a value");
    axis.name = AxisName(axis.keys);
    axes.push_back(std::move(axis));
  }
  return axes;
}

SweepPlan MakeSweepPlan(std::vector<std::string> fixed, const std::vector<SweepAxis>& axes,
                        bool keep_single_axes) {
  SweepPlan plan;
  plan.fixed = std::move(fixed);
  for (const SweepAxis& a : axes) {
    if (a.values.empty() || a.keys.empty()) throw InputError("the axis " + a.name + " is empty");
    if (a.values.size() == 1 && !keep_single_axes) {
      if (!a.variant_overrides.empty())
        for (const auto& o : a.variant_overrides[0]) plan.fixed.push_back(o);
      else
        for (const auto& k : a.keys) plan.fixed.push_back(k + "=" + a.values[0]);
    } else {
      plan.axes.push_back(a);
    }
  }
  // An axis key may be set by no other axis or fixed override: which one
  // won would depend on their order.
  std::vector<std::pair<std::string, std::string>> keys;  // key, who sets it
  for (const auto& a : plan.axes)
    for (const auto& k : a.keys) keys.emplace_back(k, "the axis " + a.name);
  std::set<std::string> names;
  for (const auto& a : plan.axes)
    if (!names.insert(a.name).second)
      throw InputError("two axes are named '" + a.name + "'; give one of them its keys in another way");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    for (std::size_t j = i + 1; j < keys.size(); ++j)
      if (Covers(keys[i].first, keys[j].first) || Covers(keys[j].first, keys[i].first))
        throw InputError("'" + keys[i].first + "' and '" + keys[j].first + "' are both swept (" +
                         keys[i].second + ", " + keys[j].second + ")");
    for (const auto& f : plan.fixed) {
      const std::string fk = OverrideKey(f);
      if (Covers(fk, keys[i].first) || Covers(keys[i].first, fk))
        throw InputError("'" + keys[i].first + "' is swept (" + keys[i].second +
                         ") and also set by '" + f + "'");
    }
  }
  std::size_t n = 1;
  for (const auto& a : plan.axes) {
    if (n > 100000 / a.values.size())
      throw InputError("the sweep has over 100000 points; split it into several sweeps");
    n *= a.values.size();
  }
  std::set<std::string> labels;
  bool clash = false;
  for (std::size_t i = 0; i < n; ++i) {
    SweepPoint p;
    p.index = i;
    p.overrides = plan.fixed;
    // Mixed radix, the last axis fastest (itertools.product order).
    std::vector<std::size_t> at(plan.axes.size());
    std::size_t rest = i;
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      at[a] = rest % plan.axes[a].values.size();
      rest /= plan.axes[a].values.size();
    }
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      const std::string& v = plan.axes[a].values[at[a]];
      p.values.push_back(v);
      if (!plan.axes[a].variant_overrides.empty())
        for (const auto& o : plan.axes[a].variant_overrides[at[a]]) p.overrides.push_back(o);
      else
        for (const auto& k : plan.axes[a].keys) p.overrides.push_back(k + "=" + v);
      p.label += (a ? "," : "") + plan.axes[a].name + "=" + LabelValue(v);
    }
    if (p.label.empty()) p.label = "config";
    clash = clash || p.label.size() > kMaxLabel || !labels.insert(p.label).second;
    plan.points.push_back(std::move(p));
  }
  // Labels that two values share once made directory-safe, or too long: the
  // point's number first keeps them apart.
  if (clash) {
    const int width = static_cast<int>(std::to_string(n - 1).size());
    for (SweepPoint& p : plan.points) {
      char prefix[32];
      std::snprintf(prefix, sizeof(prefix), "p%0*zu-", width, p.index);
      p.label = prefix + p.label.substr(0, kMaxLabel - 32);
    }
  }
  return plan;
}

SweepPlan PlanFromArguments(const std::vector<std::string>& args, const std::string& grid_file) {
  std::vector<std::string> fixed;
  std::vector<SweepAxis> axes;
  for (const std::string& a : args) {
    SweepAxis axis = ParseSweepArgument(a);
    if (axis.values.size() == 1 && axis.keys.size() == 1)
      fixed.push_back(a);  // as typed, like any override
    else
      axes.push_back(std::move(axis));
  }
  // A key set twice among the fixed overrides is refused like a key of two
  // axes: which value won would depend on their order.
  for (std::size_t i = 0; i < fixed.size(); ++i)
    for (std::size_t j = i + 1; j < fixed.size(); ++j) {
      const std::string a = OverrideKey(fixed[i]), b = OverrideKey(fixed[j]);
      if (Covers(a, b) || Covers(b, a))
        throw InputError("'" + b + "' is set twice ('" + fixed[i] + "' and '" + fixed[j] +
                         "'); give each key once");
    }
  if (!grid_file.empty())
    for (auto& axis : ReadSweepFile(grid_file)) axes.push_back(std::move(axis));
  return MakeSweepPlan(std::move(fixed), axes);
}

}  // namespace tadell
