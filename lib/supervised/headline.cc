// The end-of-run table of a supervised run (docs/supervised.md): per method
// its learning and zero-shot scores in every metric, mean over trials with
// the standard error, then the comparisons the supervised claims rest on.
#include <algorithm>
#include <string>
#include <vector>

#include "core/format.h"
#include "core/text.h"
#include "results/report_sanity.h"
#include "supervised/family.h"

namespace tadell {

namespace {

using json = nlohmann::json;

const json* SummaryPath(const json& j, const std::vector<std::string>& path) {
  const json* cur = &j;
  for (const auto& key : path) {
    if (!cur->is_object() || !cur->contains(key)) return nullptr;
    cur = &(*cur)[key];
  }
  return cur;
}

std::string Cell(const json* cell) {
  if (!cell || !cell->contains("mean") || !(*cell)["mean"].is_number()) return "-";
  std::string out = FormatFixed((*cell)["mean"].get<double>(), 4);
  if (cell->contains("se") && (*cell)["se"].is_number())
    out += " ± " + FormatFixed((*cell)["se"].get<double>(), 4);
  return out;
}

std::vector<std::string> HeadlineMethods(const json& summary) {
  std::vector<std::string> methods;
  if (const json* order = SummaryPath(summary, {"methods"}); order && order->is_array())
    for (const auto& m : *order)
      if (m.is_string()) methods.push_back(m.get<std::string>());
  auto add = [&](const std::string& m) {
    for (const auto& x : methods)
      if (x == m) return;
    methods.push_back(m);
  };
  if (const json* l = SummaryPath(summary, {"phases", "learning"}))
    for (const auto& [m, _] : l->items()) add(m);
  if (const json* z = SummaryPath(summary, {"zero_shot"}))
    for (const auto& [m, _] : z->items()) add(m);
  return methods;
}

// Code points of UTF-8 text (the table's "±" is one column wide).
std::size_t Utf8Length(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

std::string Table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], Utf8Length(r[c]));
    }
  std::string out;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c)
      line += (c ? "  " : "  ") + r[c] + std::string(width[c] - Utf8Length(r[c]), ' ');
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

// a − b of a comparisons entry: mean, wins/losses and the sign-flip p.
std::string Comparison(const json& summary, const std::string& phase, const std::string& stat,
                       const std::string& a, const std::string& b) {
  const json* list = SummaryPath(summary, {"comparisons"});
  if (!list || !list->is_array()) return "";
  for (const auto& c : *list) {
    if (c.value("phase", "") != phase || c.value("statistic", "") != stat ||
        !c["mean"].is_number())
      continue;
    // Entries hold each pair once, in the phase's method order.
    const bool same = c.value("a", "") == a && c.value("b", "") == b;
    const bool flipped = c.value("a", "") == b && c.value("b", "") == a;
    if (!same && !flipped) continue;
    const double sign = same ? 1.0 : -1.0;
    const std::string p = c.contains("sign_flip_p") && c["sign_flip_p"].is_number()
                              ? FormatFixed(c["sign_flip_p"].get<double>(), 3)
                              : "-";
    const int wins = c.value(same ? "wins" : "losses", 0);
    return "  " + a + " − " + b + " (" + (phase == "zero_shot" ? "zero-shot" : phase) +
           "): " + FormatFixed(sign * c["mean"].get<double>(), 4) + ", " + a + " better in " +
           std::to_string(wins) + " of " + std::to_string(c.value("n", 0)) +
           " trials, sign-flip p " + p + "\n";
  }
  return "";
}

}  // namespace

std::string SupervisedHeadline(const json& summary, const std::string& dir) {
  const std::string primary = summary.value("primary_metric", "");
  std::vector<std::string> metrics;
  if (const json* m = SummaryPath(summary, {"metrics"}))
    for (const auto& [name, _] : m->items()) metrics.push_back(name);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head = {"method"};
  for (const auto& m : metrics) head.push_back("learning " + m);
  for (const auto& m : metrics) head.push_back("zero-shot " + m);
  rows.push_back(head);
  for (const std::string& method : HeadlineMethods(summary)) {
    std::vector<std::string> r = {method};
    for (const auto& m : metrics)
      r.push_back(Cell(SummaryPath(summary, {"metrics", m, "phases", "learning", method, "auc"})));
    for (const auto& m : metrics)
      r.push_back(Cell(SummaryPath(summary, {"metrics", m, "zero_shot", method, "reward"})));
    rows.push_back(r);
  }
  std::string out = summary.value("name", "") + ": " + summary.value("problem", "") + " on '" +
                    summary.value("domain", "") + "', " +
                    std::to_string(summary.value("trials", 0)) +
                    " trials (mean ± s.e. over trials of the task-mean score; learning on the "
                    "training tasks, zero-shot on the test tasks from descriptors alone)\n";
  out += Table(rows);
  std::string claims;
  claims += Comparison(summary, "learning", "auc", "tadell", "ella");
  claims += Comparison(summary, "learning", "auc", "tadell", "tademtl");
  for (const char* b : {"pooled", "nearest", "mean", "descriptor_ridge", "tademtl", "constant"})
    claims += Comparison(summary, "zero_shot", "reward", "tadell", b);
  if (!claims.empty()) out += "paired differences in " + primary + ":\n" + claims;
  AppendSanity(out, summary, "", false);
  out += "full report: tadell report " + dir + "\n";
  return out;
}

}  // namespace tadell
