#include "rl/headline.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/report.h"

namespace tadell {

namespace {

// The helpers' names differ from report.cc's: a unity build may compile the
// two files as one.
using nlohmann::json;
using TextRow = std::vector<std::string>;

// The three columns of the method table: where in summary.json each
// method's cell is, and its heading.
struct HeadlineColumn {
  const char* heading;
  const char* section;  // "phases" or "zero_shot"
  const char* phase;    // the phase under phases, or "" under zero_shot
  const char* statistic;
};

constexpr HeadlineColumn kHeadlineColumns[] = {
    {"learning auc", "phases", "learning", "auc"},
    {"zero-shot reward", "zero_shot", "", "reward"},
    {"warm-start auc", "phases", "warm_start", "auc"},
};

// A comparison the paper makes (docs/reproduction.md, "Claim by claim";
// scripts/tadell_results/claims.py): the entry of summary.json's `list`
// for a − b, shown as `where`, "a − b" and the note on b.
struct PaperComparison {
  const char* list;  // "comparisons" or "zero_shot_vs_trained"
  const char* phase;
  const char* statistic;
  const char* a;
  const char* b;
  const char* where;
  const char* b_note;
};

constexpr PaperComparison kPaperComparisons[] = {
    {"comparisons", "learning", "auc", "tadell", "pg_ella", "learning auc", ""},
    {"comparisons", "learning", "auc", "pg_ella", "pg", "learning auc", ""},
    {"comparisons", "learning", "auc", "tadell", "tademtl", "learning auc", ""},
    {"comparisons", "zero_shot", "reward", "tadell", "pg", "zero-shot reward", " (theta_init)"},
    {"comparisons", "zero_shot", "reward", "tadell", "sinapov", "zero-shot reward", ""},
    {"comparisons", "warm_start", "auc", "tadell", "pg", "warm-start auc", ""},
    {"zero_shot_vs_trained", "zero_shot_vs_trained", "reward-last", "tadell", "pg",
     "zero-shot vs trained", " (trained)"},
};

std::string HeadlineNumber(const char* format, const json& v) {
  if (!v.is_number()) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v.get<double>());
  return buf;
}

std::string HeadlineString(const json& c, const char* key) {
  return c.is_object() && c.contains(key) && c[key].is_string() ? c[key].get<std::string>() : "";
}

const json* HeadlineFind(const json& j, const std::vector<std::string>& path) {
  const json* at = &j;
  for (const std::string& key : path) {
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
  }
  return at;
}

const json* ColumnCell(const json& summary, const HeadlineColumn& c, const std::string& method) {
  if (std::string(c.section) == "zero_shot")
    return HeadlineFind(summary, {"zero_shot", method, c.statistic});
  return HeadlineFind(summary, {"phases", c.phase, method, c.statistic});
}

// "mean [lo, hi]", "mean" without an interval (one trial), "-" without a cell.
std::string HeadlineCell(const json* c) {
  if (c == nullptr || !c->is_object() || !c->contains("mean")) return "-";
  std::string s = HeadlineNumber("%.4g", (*c)["mean"]);
  if (c->contains("ci") && (*c)["ci"].is_array() && (*c)["ci"].size() == 2 &&
      (*c)["ci"][0].is_number() && (*c)["ci"][1].is_number())
    s += " [" + HeadlineNumber("%.4g", (*c)["ci"][0]) + ", " +
         HeadlineNumber("%.4g", (*c)["ci"][1]) + "]";
  return s;
}

// The methods in summary.json's own order (curves.csv's, the config's):
// first as the comparisons name them, then any the comparisons leave out
// (one alone in its phase, or with curves of another length) in key order,
// the model-based reference lqr last.
std::vector<std::string> HeadlineMethods(const json& summary) {
  std::vector<std::string> methods;
  auto add = [&methods](const json& name) {
    if (name.is_string() &&
        std::find(methods.begin(), methods.end(), name.get<std::string>()) == methods.end())
      methods.push_back(name.get<std::string>());
  };
  for (const char* list : {"comparisons", "zero_shot_vs_trained"})
    if (const json* l = HeadlineFind(summary, {list}); l && l->is_array())
      for (const json& c : *l)
        if (c.is_object())
          for (const char* side : {"a", "b"})
            if (c.contains(side)) add(c[side]);
  if (const json* phases = HeadlineFind(summary, {"phases"}); phases && phases->is_object())
    for (const auto& [phase, entries] : phases->items())
      if (entries.is_object())
        for (const auto& [method, entry] : entries.items()) add(method);
  if (const json* zs = HeadlineFind(summary, {"zero_shot"}); zs && zs->is_object())
    for (const auto& [method, entry] : zs->items()) add(method);
  std::stable_partition(methods.begin(), methods.end(),
                        [](const std::string& m) { return m != "lqr"; });
  return methods;
}

// The entry of `p` in summary.json as a − b. One stored as b − a (the
// comparisons pair a phase's methods in its order) is turned around: its
// mean negated, its wins and losses swapped; its s.e. and its two-sided
// sign-flip p hold for either direction.
bool FindPaperComparison(const json& summary, const PaperComparison& p, json* out) {
  const json* list = HeadlineFind(summary, {p.list});
  if (!list || !list->is_array()) return false;
  auto matches = [&p](const json& c, const char* a, const char* b) {
    return HeadlineString(c, "phase") == p.phase && HeadlineString(c, "statistic") == p.statistic &&
           HeadlineString(c, "a") == a && HeadlineString(c, "b") == b;
  };
  for (const json& c : *list)
    if (matches(c, p.a, p.b)) {
      *out = c;
      return true;
    }
  for (const json& c : *list)
    if (matches(c, p.b, p.a)) {
      *out = c;
      if (c.contains("mean") && c["mean"].is_number()) (*out)["mean"] = -c["mean"].get<double>();
      (*out)["wins"] = c.value("losses", json());
      (*out)["losses"] = c.value("wins", json());
      return true;
    }
  return false;
}

TextRow ComparisonRow(const PaperComparison& p, const json& c) {
  std::string diff = HeadlineNumber("%+.4g", c.value("mean", json()));
  if (c.contains("se") && c["se"].is_number()) diff += " ± " + HeadlineNumber("%.2g", c["se"]);
  std::string higher = "-";
  if (c.contains("wins") && c["wins"].is_number() && c.contains("n") && c["n"].is_number())
    higher = std::to_string(c["wins"].get<int>()) + " of " + std::to_string(c["n"].get<int>()) +
             " trials";
  return {p.where, std::string(p.a) + " − " + p.b + p.b_note, diff,
          HeadlineNumber("%.3g", c.value("sign_flip_p", json())), higher};
}

std::size_t HeadlineColumns(const std::string& s) {
  std::size_t n = 0;  // UTF-8 lead bytes: "−" is one column
  for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
  return n;
}

// Aligned columns, two spaces apart, the lines indented by two.
constexpr std::size_t kHeadlineWidth = 100;  // columns of one screen

std::string HeadlineTable(const std::vector<TextRow>& rows) {
  std::vector<std::size_t> width;
  for (const TextRow& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], HeadlineColumns(row[i]));
    }
  // Two spaces between columns, one when two would pass the 100 columns of
  // one screen (a long method name such as descriptor_ridge).
  std::size_t total = 2;
  for (std::size_t w : width) total += w + 2;
  const std::size_t gap = total - 2 > kHeadlineWidth ? 1 : 2;
  std::string out;
  for (const TextRow& row : rows) {
    out += "  ";
    for (std::size_t i = 0; i < row.size(); ++i) {
      out += row[i];
      if (i + 1 < row.size()) out += std::string(width[i] + gap - HeadlineColumns(row[i]), ' ');
    }
    out += "\n";
  }
  return out;
}

// `dir` as one shell word: as it is when it holds only characters no shell
// treats specially, else single-quoted.
std::string ShellWord(const std::string& dir) {
  const bool plain = !dir.empty() && std::all_of(dir.begin(), dir.end(), [](unsigned char ch) {
    return std::isalnum(ch) ||
           std::string("/._-+=,:@%").find(static_cast<char>(ch)) != std::string::npos;
  });
  if (plain) return dir;
  std::string out = "'";
  for (char ch : dir) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string HeadlineTitle(const json& s, const std::string& dir) {
  const std::string name = HeadlineString(s, "name"), domain = HeadlineString(s, "domain");
  const int n = s.contains("trials") && s["trials"].is_number() ? s["trials"].get<int>() : -1;
  const std::string trials =
      n < 0 ? "? trials" : std::to_string(n) + (n == 1 ? " trial" : " trials");
  return "== " + (name.empty() ? "run" : name) + " (domain " + (domain.empty() ? "?" : domain) +
         ", " + trials + "): " + dir + "\n";
}

// Per method, a line of its cells in the columns the run has; none when it
// has none of them.
std::string MethodTable(const json& summary) {
  std::vector<const HeadlineColumn*> columns;
  const std::vector<std::string> methods = HeadlineMethods(summary);
  for (const HeadlineColumn& c : kHeadlineColumns)
    if (std::any_of(methods.begin(), methods.end(), [&](const std::string& m) {
          return HeadlineCell(ColumnCell(summary, c, m)) != "-";
        }))
      columns.push_back(&c);
  if (columns.empty()) return "\n  (no learning, zero-shot or warm-start results in this run)\n";
  std::vector<TextRow> rows = {{"method"}};
  for (const HeadlineColumn* c : columns) rows[0].push_back(c->heading);
  for (const std::string& m : methods) {
    TextRow row = {m};
    for (const HeadlineColumn* c : columns) row.push_back(HeadlineCell(ColumnCell(summary, *c, m)));
    if (std::any_of(row.begin() + 1, row.end(), [](const std::string& s) { return s != "-"; }))
      rows.push_back(std::move(row));
  }
  const bool zero_shot = std::any_of(columns.begin(), columns.end(), [](const HeadlineColumn* c) {
    return std::string(c->section) == "zero_shot";
  });
  return "\n  Each cell: the mean over trials of the per-trial task-mean reward [95% bootstrap\n"
         "  interval]; auc: over the curve's iterations 0..N." +
         std::string(zero_shot ? " Zero-shot pg is theta_init." : "") + "\n\n" +
         HeadlineTable(rows);
}

std::string ComparisonTable(const json& summary) {
  std::vector<TextRow> rows = {{"", "a − b", "mean ± s.e.", "sign-flip p", "a higher in"}};
  for (const PaperComparison& p : kPaperComparisons)
    if (json c; FindPaperComparison(summary, p, &c)) rows.push_back(ComparisonRow(p, c));
  if (rows.size() == 1) return "";
  return "\n  The paper's comparisons (paired over trials; pg (trained): warm-start pg's last\n"
         "  iteration):\n\n" +
         HeadlineTable(rows);
}

}  // namespace

std::string HeadlineReport(const std::string& dir) {
  const json summary = ReadRunSummary(dir);
  return HeadlineTitle(summary, dir) + MethodTable(summary) + ComparisonTable(summary) +
         "\nfull report: tadell report " + ShellWord(dir) + "\n";
}

}  // namespace tadell
