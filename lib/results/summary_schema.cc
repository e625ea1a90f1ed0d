#include "results/summary_schema.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <span>
#include <utility>

#include "core/check.h"
#include "core/text.h"

namespace tadell {

namespace {

using nlohmann::json;

// What a leaf of summary.json holds.
enum class SchemaLeaf {
  kString,
  kNumber,       // a finite number or null
  kCount,        // an integer from 0 to INT_MAX (the report reads them as int)
  kCountOrNull,  // a comparison's iteration (null: auc, zero-shot)
  kSeed,         // an unsigned 64-bit integer
  kInterval,     // [lo, hi], each a kNumber
  kNumbers,      // a list of kNumber
};

// Which summaries have a key: every one; every one with intervals, that
// is with `bootstrap` or `comparisons` (the bootstrap record, the intervals
// and the paired tests came in one version, which only the first
// results/runtime/summary.json predates); only some.
enum class Need { kRequired, kWithIntervals, kOptional };

constexpr Need kRequired = Need::kRequired, kWithIntervals = Need::kWithIntervals,
               kOptional = Need::kOptional;

// A key of an object: its name, what it holds, which summaries have it.
struct SchemaField {
  const char* key;
  SchemaLeaf leaf;
  Need need;
};

constexpr SchemaField kTopFields[] = {
    {"name", SchemaLeaf::kString, kRequired},
    {"domain", SchemaLeaf::kString, kRequired},
    {"trials", SchemaLeaf::kCount, kRequired},
    {"statistic", SchemaLeaf::kString, kRequired},
};

constexpr SchemaField kBootstrapFields[] = {
    {"resamples", SchemaLeaf::kCount, kRequired},
    {"level", SchemaLeaf::kNumber, kRequired},
    {"seed", SchemaLeaf::kSeed, kRequired},
    {"rule", SchemaLeaf::kString, kRequired},
};

// A cell of phases.<phase>.<method> (first, last, auc) and of
// zero_shot.<method> (reward, jumpstart); the aggregates (iqm ...) came with
// 0.3.0, values before it.
constexpr SchemaField kCellFields[] = {
    {"mean", SchemaLeaf::kNumber, kRequired},     {"se", SchemaLeaf::kNumber, kRequired},
    {"n", SchemaLeaf::kCount, kRequired},         {"ci", SchemaLeaf::kInterval, kWithIntervals},
    {"values", SchemaLeaf::kNumbers, kOptional},  {"iqm", SchemaLeaf::kNumber, kOptional},
    {"iqm_ci", SchemaLeaf::kInterval, kOptional}, {"median", SchemaLeaf::kNumber, kOptional},
    {"n_scores", SchemaLeaf::kCount, kOptional},
};

// A cell of studies.<study>.<variant>.<method> (reward, jumpstart): no interval.
constexpr SchemaField kStudyCellFields[] = {
    {"mean", SchemaLeaf::kNumber, kRequired},
    {"se", SchemaLeaf::kNumber, kRequired},
    {"n", SchemaLeaf::kCount, kRequired},
    {"values", SchemaLeaf::kNumbers, kOptional},
};

constexpr SchemaField kCurveFields[] = {
    {"mean", SchemaLeaf::kNumbers, kRequired},
    {"se", SchemaLeaf::kNumbers, kRequired},
    {"ci_lo", SchemaLeaf::kNumbers, kWithIntervals},
    {"ci_hi", SchemaLeaf::kNumbers, kWithIntervals},
};

// An entry of comparisons, zero_shot_vs_trained and study_comparisons
// (PairedComparisonJson, results/summary.h).
constexpr SchemaField kComparisonFields[] = {
    {"phase", SchemaLeaf::kString, kRequired},
    {"statistic", SchemaLeaf::kString, kRequired},
    {"iteration", SchemaLeaf::kCountOrNull, kRequired},
    {"a", SchemaLeaf::kString, kRequired},
    {"b", SchemaLeaf::kString, kRequired},
    {"n", SchemaLeaf::kCount, kRequired},
    {"mean", SchemaLeaf::kNumber, kRequired},
    {"se", SchemaLeaf::kNumber, kRequired},
    {"t", SchemaLeaf::kNumber, kRequired},
    {"t_p", SchemaLeaf::kNumber, kRequired},
    {"wins", SchemaLeaf::kCount, kRequired},
    {"losses", SchemaLeaf::kCount, kRequired},
    {"sign_flip_p", SchemaLeaf::kNumber, kRequired},
    {"sign_flip", SchemaLeaf::kString, kRequired},
    {"sign_flip_patterns", SchemaLeaf::kCount, kRequired},
};

constexpr SchemaField kStudyComparisonFields[] = {
    {"study", SchemaLeaf::kString, kRequired},
    {"method", SchemaLeaf::kString, kRequired},
};

constexpr SchemaField kImprovementFields[] = {
    {"phase", SchemaLeaf::kString, kRequired},     {"score", SchemaLeaf::kString, kRequired},
    {"a", SchemaLeaf::kString, kRequired},         {"b", SchemaLeaf::kString, kRequired},
    {"direction", SchemaLeaf::kString, kRequired}, {"p", SchemaLeaf::kNumber, kRequired},
    {"ci", SchemaLeaf::kInterval, kRequired},      {"pairs", SchemaLeaf::kCount, kRequired},
    {"wins", SchemaLeaf::kCount, kRequired},       {"ties", SchemaLeaf::kCount, kRequired},
    {"losses", SchemaLeaf::kCount, kRequired},
};

// coherence.<method>[r]: M(L), M(D), M(K) of trial r's basis (null: undefined).
constexpr SchemaField kCoherenceFields[] = {
    {"trial", SchemaLeaf::kCount, kRequired},
    {"L", SchemaLeaf::kNumber, kRequired},
    {"D", SchemaLeaf::kNumber, kRequired},
    {"K", SchemaLeaf::kNumber, kRequired},
};

// Walks summary.json along the schema; the first place that breaks it
// throws InputError "<file>: <path> is ...". A path is built as
// ".phases.learning" and shown without its first dot (the root is "").
class SummaryChecker {
 public:
  SummaryChecker(std::string file, const json& summary)
      : file_(std::move(file)),
        intervals_(summary.is_object() &&
                   (summary.contains("bootstrap") || summary.contains("comparisons"))) {}

  void Check(const json& summary) const;

 private:
  // `key` as a step of a path: .key, or ["key"] when it is no plain name.
  static std::string Step(const std::string& key) {
    bool plain = !key.empty();
    for (const unsigned char ch : key)
      plain = plain && (std::isalnum(ch) || ch == '_' || ch == '-');
    // (Appended piece by piece: GCC 12 warns of a bogus memcpy bound.)
    std::string step(plain ? "." : "[");
    step += plain ? key : json(key).dump();
    if (!plain) step += "]";
    return step;
  }

  // "a string", "a list", ... (a number as itself: "-1", "7.5").
  static std::string What(const json& j) {
    switch (j.type()) {
      case json::value_t::null:
        return "null";
      case json::value_t::boolean:
        return "a boolean";
      case json::value_t::string:
        return "a string";
      case json::value_t::array:
        return "a list";
      case json::value_t::object:
        return "an object";
      default:
        break;
    }
    // (Not from a parsed file, whose numbers are finite: nlohmann dumps these as null.)
    if (j.is_number_float() && std::isnan(j.get<double>())) return "NaN";
    if (j.is_number_float() && std::isinf(j.get<double>())) return "infinite";
    return j.dump();
  }

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    const std::string where = path.starts_with(".") ? path.substr(1) : path;
    throw InputError(file_ + ": " + (where.empty() ? "" : where + " ") + "is " + what);
  }

  const json& Object(const json& j, const std::string& path) const {
    if (!j.is_object()) Fail(path, What(j) + ", not an object");
    return j;
  }
  const json& List(const json& j, const std::string& path) const {
    if (!j.is_array()) Fail(path, What(j) + ", not a list");
    return j;
  }

  // The value of `key` of the object `j` at `path`; null when it has none
  // (a failure when the key is required).
  const json* Member(const json& j, const std::string& path, const char* key, Need need) const {
    const auto it = j.find(key);
    if (it != j.end()) return &*it;
    if (need == kRequired || (need == kWithIntervals && intervals_))
      Fail(path + Step(key), "missing");
    return nullptr;
  }

  // The object `j` at `path` with its `fields`.
  void Record(const json& j, const std::string& path, std::span<const SchemaField> fields) const {
    Object(j, path);
    for (const SchemaField& f : fields)
      if (const json* v = Member(j, path, f.key, f.need)) CheckLeaf(*v, path + Step(f.key), f.leaf);
  }

  // f(value, path) for every value of the object `j` at `path`, and of the list.
  template <typename F>
  void EachValue(const json& j, const std::string& path, F f) const {
    for (const auto& [key, value] : Object(j, path).items()) f(value, path + Step(key));
  }
  template <typename F>
  void EachEntry(const json& j, const std::string& path, F f) const {
    const json& list = List(j, path);
    for (std::size_t i = 0; i < list.size(); ++i) f(list[i], path + "[" + std::to_string(i) + "]");
  }

  void CheckLeaf(const json& j, const std::string& path, SchemaLeaf leaf) const;
  void Number(const json& j, const std::string& path) const;
  void Count(const json& j, const std::string& path) const;
  void Interval(const json& j, const std::string& path) const;
  void PhaseMethod(const json& entry, const std::string& path) const;
  void ZeroShotMethod(const json& entry, const std::string& path) const;
  void Comparisons(const json& list, const std::string& path, bool study) const;
  void Optional(const json& summary) const;
  void Metric(const json& entry, const std::string& path) const;

  std::string file_;
  bool intervals_;  // it has bootstrap or comparisons: kWithIntervals keys are required
};

void SummaryChecker::Check(const json& summary) const {
  Record(summary, "", kTopFields);
  if (const json* b = Member(summary, "", "bootstrap", kWithIntervals))
    Record(*b, ".bootstrap", kBootstrapFields);
  EachValue(*Member(summary, "", "phases", kRequired), ".phases",
            [this](const json& phase, const std::string& at) {
              EachValue(phase, at,
                        [this](const json& m, const std::string& to) { PhaseMethod(m, to); });
            });
  EachValue(*Member(summary, "", "zero_shot", kRequired), ".zero_shot",
            [this](const json& m, const std::string& at) { ZeroShotMethod(m, at); });
  if (const json* l = Member(summary, "", "comparisons", kWithIntervals))
    Comparisons(*l, ".comparisons", false);
  Optional(summary);
}

// The keys only some summaries have: newer ones, and the RL family's.
void SummaryChecker::Optional(const json& summary) const {
  if (const json* l = Member(summary, "", "zero_shot_vs_trained", kOptional))
    Comparisons(*l, ".zero_shot_vs_trained", false);
  if (const json* l = Member(summary, "", "study_comparisons", kOptional))
    Comparisons(*l, ".study_comparisons", true);
  if (const json* l = Member(summary, "", "probability_of_improvement", kOptional))
    EachEntry(*l, ".probability_of_improvement",
              [this](const json& e, const std::string& at) { Record(e, at, kImprovementFields); });
  // The supervised family's: methods (their names, in report order) and
  // metrics.<metric> (supervised/summary.h), each the phases, zero_shot and
  // comparisons of a summary of that metric's scores.
  if (const json* m = Member(summary, "", "methods", kOptional))
    EachEntry(*m, ".methods", [this](const json& name, const std::string& at) {
      CheckLeaf(name, at, SchemaLeaf::kString);
    });
  if (const json* m = Member(summary, "", "metrics", kOptional))
    EachValue(*m, ".metrics",
              [this](const json& metric, const std::string& at) { Metric(metric, at); });
  if (const json* a = Member(summary, "", "aggregates", kOptional))
    EachValue(*a, ".aggregates", [this](const json& text, const std::string& at) {
      CheckLeaf(text, at, SchemaLeaf::kString);
    });
  // coherence.<method>: one entry per trial.
  if (const json* c = Member(summary, "", "coherence", kOptional))
    EachValue(*c, ".coherence", [this](const json& m, const std::string& at) {
      EachEntry(m, at,
                [this](const json& e, const std::string& to) { Record(e, to, kCoherenceFields); });
    });
  // studies.<study>.<variant>.<method>: reward and jumpstart.
  if (const json* s = Member(summary, "", "studies", kOptional))
    EachValue(*s, ".studies", [this](const json& study, const std::string& at) {
      EachValue(study, at, [this](const json& variant, const std::string& v) {
        EachValue(variant, v, [this](const json& method, const std::string& m) {
          Object(method, m);
          for (const char* cell : {"reward", "jumpstart"})
            Record(*Member(method, m, cell, kRequired), m + Step(cell), kStudyCellFields);
        });
      });
    });
}

void SummaryChecker::Metric(const json& entry, const std::string& path) const {
  Object(entry, path);
  EachValue(*Member(entry, path, "phases", kRequired), path + ".phases",
            [this](const json& phase, const std::string& at) {
              EachValue(phase, at,
                        [this](const json& m, const std::string& to) { PhaseMethod(m, to); });
            });
  EachValue(*Member(entry, path, "zero_shot", kRequired), path + ".zero_shot",
            [this](const json& m, const std::string& at) { ZeroShotMethod(m, at); });
  if (const json* l = Member(entry, path, "comparisons", kOptional))
    Comparisons(*l, path + ".comparisons", false);
  if (const json* l = Member(entry, path, "probability_of_improvement", kOptional))
    EachEntry(*l, path + ".probability_of_improvement",
              [this](const json& e, const std::string& at) { Record(e, at, kImprovementFields); });
  if (const json* h = Member(entry, path, "higher_is_better", kOptional); h && !h->is_boolean())
    Fail(path + ".higher_is_better", What(*h) + ", not true or false");
}

void SummaryChecker::Number(const json& j, const std::string& path) const {
  if (j.is_null() || (j.is_number() && std::isfinite(j.get<double>()))) return;
  Fail(path, What(j) + ", not a number or null");
}

void SummaryChecker::Count(const json& j, const std::string& path) const {
  constexpr std::int64_t kMax = std::numeric_limits<int>::max();
  const bool count = j.is_number_unsigned() ? j.get<std::uint64_t>() <= std::uint64_t{kMax}
                     : j.is_number_integer()
                         ? j.get<std::int64_t>() >= 0 && j.get<std::int64_t>() <= kMax
                         : false;
  if (!count) Fail(path, What(j) + ", not an integer from 0 to " + std::to_string(kMax));
}

void SummaryChecker::Interval(const json& j, const std::string& path) const {
  if (!j.is_array() || j.size() != 2)
    Fail(path, (j.is_array() ? "a list of " + std::to_string(j.size()) : What(j)) +
                   ", not a list of two numbers or nulls [lo, hi]");
  EachEntry(j, path, [this](const json& x, const std::string& at) { Number(x, at); });
}

void SummaryChecker::CheckLeaf(const json& j, const std::string& path, SchemaLeaf leaf) const {
  switch (leaf) {
    case SchemaLeaf::kString:
      if (!j.is_string()) Fail(path, What(j) + ", not a string");
      return;
    case SchemaLeaf::kNumber:
      return Number(j, path);
    case SchemaLeaf::kCount:
      return Count(j, path);
    case SchemaLeaf::kCountOrNull:
      if (!j.is_null()) Count(j, path);
      return;
    case SchemaLeaf::kSeed:
      if (!j.is_number_unsigned()) Fail(path, What(j) + ", not an integer from 0 to 2^64 - 1");
      return;
    case SchemaLeaf::kInterval:
      return Interval(j, path);
    case SchemaLeaf::kNumbers:
      EachEntry(j, path, [this](const json& x, const std::string& at) { Number(x, at); });
      return;
  }
}

// phases.<phase>.<method>: iterations, and (but for an empty curve) the
// cells first, last, auc and the arrays of curve.
void SummaryChecker::PhaseMethod(const json& entry, const std::string& path) const {
  Object(entry, path);
  CheckLeaf(*Member(entry, path, "iterations", kRequired), path + ".iterations",
            SchemaLeaf::kCount);
  for (const char* cell : {"first", "last", "auc"})
    if (const json* c = Member(entry, path, cell, kOptional))
      Record(*c, path + Step(cell), kCellFields);
  if (const json* c = Member(entry, path, "curve", kOptional))
    Record(*c, path + ".curve", kCurveFields);
}

void SummaryChecker::ZeroShotMethod(const json& entry, const std::string& path) const {
  Object(entry, path);
  for (const char* cell : {"reward", "jumpstart"})
    Record(*Member(entry, path, cell, kRequired), path + Step(cell), kCellFields);
  if (const json* u = Member(entry, path, "unstable_fraction", kOptional))
    Number(*u, path + ".unstable_fraction");
}

void SummaryChecker::Comparisons(const json& list, const std::string& path, bool study) const {
  EachEntry(list, path, [&](const json& c, const std::string& at) {
    Record(c, at, kComparisonFields);
    if (study) Record(c, at, kStudyComparisonFields);
  });
}

}  // namespace

// ":line:column, key 'k'" of the first number of the JSON `text` that
// overflows a double, or "" when none does.
std::string JsonOverflowPlace(const std::string& text) {
  std::size_t line = 1, column = 1;
  bool in_string = false;
  std::string last_key, string_text;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        string_text += c;
        if (i + 1 < text.size()) {
          string_text += text[++i];
          ++column;
        }
      } else if (c == '"') {
        in_string = false;
        std::size_t j = i + 1;
        while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j < text.size() && text[j] == ':') last_key = string_text;
      } else {
        string_text += c;
      }
    } else if (c == '"') {
      in_string = true;
      string_text.clear();
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < text.size() && std::strchr("+-.eE0123456789", text[j]) != nullptr) ++j;
      const std::string number = text.substr(i, j - i);
      if (std::isinf(std::strtod(number.c_str(), nullptr)))
        return ":" + std::to_string(line) + ":" + std::to_string(column) +
               (last_key.empty() ? "" : ", key '" + PrintableCut(last_key) + "'") + ", " +
               PrintableCut(number);
      column += j - i;
      i = j - 1;
      continue;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "";
}

void ValidateSummary(const json& summary, const std::string& file) {
  SummaryChecker(file, summary).Check(summary);
}

}  // namespace tadell
