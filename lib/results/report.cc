#include "results/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "core/check.h"
#include "core/files.h"
#include "results/report_sanity.h"
#include "results/summary_schema.h"

namespace tadell {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ReportRun {
  std::string dir;
  std::string label;  // its column's heading (RunLabels)
  json summary;
};

// One row of a table: a label (phase, method, statistic) and one cell per run.
struct ReportRow {
  std::string group, method, statistic;
  std::vector<const json*> cells;  // null where a run lacks the cell
};

std::string ReportNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

const json* Find(const json& j, std::initializer_list<std::string> path) {
  const json* at = &j;
  for (const std::string& key : path) {
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
  }
  return at;
}

bool IsCell(const json* c) { return c != nullptr && c->is_object() && c->contains("mean"); }

// " [lo, hi]" of an interval [lo, hi] with two numbers, else "".
std::string IntervalText(const json& c, const char* key) {
  if (!c.contains(key)) return "";
  const json& ci = c[key];
  if (!ci.is_array() || ci.size() != 2 || !ci[0].is_number() || !ci[1].is_number()) return "";
  return " [" + ReportNumber(ci[0].get<double>()) + ", " + ReportNumber(ci[1].get<double>()) + "]";
}

// "mean [lo, hi]" (the bootstrap interval), "mean" when n < 2; a plain
// number (unstable_fraction) as itself.
std::string CellText(const json* c) {
  if (c != nullptr && c->is_number()) return ReportNumber(c->get<double>());
  if (!IsCell(c) || !(*c)["mean"].is_number()) return "-";
  return ReportNumber((*c)["mean"].get<double>()) + IntervalText(*c, "ci");
}

// "iqm [lo, hi]" (rliable's interquartile mean of the per-(trial, task)
// scores and its trial-bootstrap interval) where the cell has one, else "-".
std::string IqmText(const json* c) {
  if (!IsCell(c) || !c->contains("iqm") || !(*c)["iqm"].is_number()) return "-";
  return ReportNumber((*c)["iqm"].get<double>()) + IntervalText(*c, "iqm_ci");
}

bool HasIqm(const json* c) { return IqmText(c) != "-"; }

// The probability_of_improvement entries of a run, per phase in first-seen
// order: (phase, score, methods in first-seen order, (a, b) -> entry).
struct ImprovementTable {
  std::string phase, score;
  std::vector<std::string> methods;
  std::map<std::pair<std::string, std::string>, const json*> entries;
};

std::vector<ImprovementTable> ImprovementTables(const json& summary) {
  std::vector<ImprovementTable> tables;
  const json* list = Find(summary, {"probability_of_improvement"});
  if (!list || !list->is_array()) return tables;
  for (const json& e : *list) {
    if (!e.is_object() || !e.contains("phase") || !e["phase"].is_string() || !e.contains("a") ||
        !e["a"].is_string() || !e.contains("b") || !e["b"].is_string())
      continue;
    const std::string phase = e["phase"], a = e["a"], b = e["b"];
    auto it = std::find_if(tables.begin(), tables.end(),
                           [&](const ImprovementTable& t) { return t.phase == phase; });
    if (it == tables.end()) {
      tables.push_back(
          {phase, e.contains("score") && e["score"].is_string() ? e["score"] : "", {}, {}});
      it = tables.end() - 1;
    }
    for (const std::string& m : {a, b})
      if (std::find(it->methods.begin(), it->methods.end(), m) == it->methods.end())
        it->methods.push_back(m);
    it->entries[{a, b}] = &e;
  }
  return tables;
}

// "p [lo, hi]" of an entry, "-" on the diagonal or where there is none.
std::string ImprovementText(const ImprovementTable& t, const std::string& a, const std::string& b) {
  const auto it = t.entries.find({a, b});
  if (it == t.entries.end() || !(*it->second).contains("p") || !(*it->second)["p"].is_number())
    return "-";
  return ReportNumber((*it->second)["p"].get<double>()) + IntervalText(*it->second, "ci");
}

ReportRun LoadRun(const std::string& dir) { return {dir, dir, ReadRunSummary(dir)}; }

// `dir` without "." or ".." parts where they can go, and a trailing "/".
fs::path NormalDir(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  return p.filename().empty() && p.has_relative_path() ? p.parent_path() : p;
}

// The names of `dir`'s path, its root left out: "/a/./b/" -> {a, b}.
std::vector<std::string> PathNames(const std::string& dir) {
  std::vector<std::string> names;
  for (const fs::path& part : NormalDir(dir).relative_path())
    if (!part.empty() && part != ".") names.push_back(part.string());
  return names;
}

// A run's own label: a sweep point (points/<label>/ of a directory holding
// sweep.json) by its point's label, else the run's name (summary.json's,
// else config.yaml's), else its directory.
std::string OwnLabel(const ReportRun& r) {
  const std::vector<std::string> names = PathNames(r.dir);
  std::error_code ec;
  if (names.size() >= 2 && names[names.size() - 2] == "points" && names.back() != ".." &&
      fs::is_regular_file(NormalDir(r.dir).parent_path().parent_path() / "sweep.json", ec))
    return names.back();
  if (r.summary.contains("name") && r.summary["name"].is_string() &&
      !r.summary["name"].get<std::string>().empty())
    return r.summary["name"];
  try {
    const YAML::Node name = YAML::LoadFile((fs::path(r.dir) / "config.yaml").string())["name"];
    if (name.IsScalar() && !name.Scalar().empty()) return name.Scalar();
  } catch (const YAML::Exception&) {
    // No readable config.yaml: the directory labels the run.
  }
  return r.dir;
}

// Every run's own label, where two runs would share one each of them
// labelled instead by the shortest suffix of its path (the last k names)
// that no other run of the group shares and that is no other run's label;
// where none does (the same directory twice), by its directory as given.
void RunLabels(std::vector<ReportRun>& runs) {
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].label = OwnLabel(runs[i]);
    by_label[runs[i].label].push_back(i);
  }
  for (const auto& [label, group] : by_label) {
    if (group.size() < 2) continue;
    std::size_t longest = 0;
    for (std::size_t i : group) longest = std::max(longest, PathNames(runs[i].dir).size());
    bool found = false;
    for (std::size_t k = 1; k <= longest && !found; ++k) {
      std::set<std::string> suffixes;
      std::vector<std::string> labels;
      for (std::size_t i : group) {
        const std::vector<std::string> names = PathNames(runs[i].dir);
        std::string suffix;
        for (std::size_t j = names.size() - std::min(k, names.size()); j < names.size(); ++j)
          suffix += (suffix.empty() ? "" : "/") + names[j];
        labels.push_back(suffix);
        suffixes.insert(suffix);
      }
      found = suffixes.size() == group.size() &&
              std::none_of(labels.begin(), labels.end(), [&](const std::string& l) {
                return l != label && by_label.count(l) > 0;
              });
      for (std::size_t g = 0; found && g < group.size(); ++g) runs[group[g]].label = labels[g];
    }
    if (!found)
      for (std::size_t i : group) runs[i].label = runs[i].dir;
  }
}

// The rows of every run, in the first run's order, then whatever later runs add.
std::vector<ReportRow> Rows(const std::vector<ReportRun>& runs) {
  std::vector<ReportRow> rows;
  std::set<std::string> seen;
  auto add = [&](const std::string& group, const std::string& method, const std::string& stat,
                 std::initializer_list<std::string> path) {
    const std::string key = group + "/" + method + "/" + stat;
    if (!seen.insert(key).second) return;
    ReportRow row{group, method, stat, {}};
    for (const auto& r : runs) row.cells.push_back(Find(r.summary, path));
    rows.push_back(std::move(row));
  };
  for (const auto& run : runs) {
    if (const json* phases = Find(run.summary, {"phases"}); phases && phases->is_object())
      for (const auto& [phase, methods] : phases->items())
        if (methods.is_object())
          for (const auto& [method, entry] : methods.items())
            for (const char* stat : {"first", "last", "auc"})
              if (entry.is_object() && entry.contains(stat))
                add(phase, method, stat, {"phases", phase, method, stat});
    if (const json* zs = Find(run.summary, {"zero_shot"}); zs && zs->is_object())
      for (const auto& [method, entry] : zs->items())
        for (const char* stat : {"reward", "jumpstart", "unstable_fraction"})
          if (entry.is_object() && entry.contains(stat))
            add("zero_shot", method, stat, {"zero_shot", method, stat});
  }
  return rows;
}

// "tadell − pg_ella: +0.012 ± 0.003 (sign-flip p = 0.016, 7 of 7 trials tadell higher)".
std::string ComparisonText(const json& c) {
  auto str = [&](const char* k) {
    return c.contains(k) && c[k].is_string() ? c[k].get<std::string>() : "?";
  };
  auto num = [&](const char* k) {
    return c.contains(k) && c[k].is_number() ? c[k].get<double>() : std::nan("");
  };
  // summary.json's mean, wins and losses are of the paired differences a − b.
  std::string s = str("a") + " − " + str("b") + ": ";
  const double mean = num("mean"), se = num("se");
  char buf[96];
  std::snprintf(buf, sizeof buf, "%+.4g", mean);
  s += buf;
  if (std::isfinite(se)) s += " ± " + ReportNumber(se);
  const double p = num("sign_flip_p");
  if (std::isfinite(p)) s += " (sign-flip p = " + ReportNumber(p);
  if (c.contains("wins") && c.contains("n") && c["wins"].is_number() && c["n"].is_number())
    s += (std::isfinite(p) ? ", " : " (") + std::to_string(c["wins"].get<int>()) + " of " +
         std::to_string(c["n"].get<int>()) + " trials " + str("a") + " higher";
  if (std::isfinite(p) || c.contains("wins")) s += ")";
  return s;
}

std::string Where(const json& c) {
  std::string w =
      c.contains("phase") && c["phase"].is_string() ? c["phase"].get<std::string>() : "";
  if (c.contains("statistic") && c["statistic"].is_string())
    w += (w.empty() ? "" : " ") + c["statistic"].get<std::string>();
  if (c.contains("iteration") && c["iteration"].is_number())
    w += " at iteration " + std::to_string(c["iteration"].get<int>());
  return w;
}

std::string Header(const ReportRun& r) {
  const json& s = r.summary;
  const std::string domain =
      s.contains("domain") && s["domain"].is_string() ? s["domain"].get<std::string>() : "?";
  const int n = s.contains("trials") && s["trials"].is_number() ? s["trials"].get<int>() : -1;
  const std::string trials =
      n < 0 ? "? trials" : std::to_string(n) + (n == 1 ? " trial" : " trials");
  return (r.label == r.dir ? "" : r.label + ": ") + r.dir + " (domain " + domain + ", " + trials +
         ")";
}

std::string Pad(const std::string& s, std::size_t width) {
  // Width in characters: count UTF-8 lead bytes only ("−" is one column).
  std::size_t cols = 0;
  for (unsigned char ch : s) cols += (ch & 0xC0) != 0x80;
  return s + std::string(width > cols ? width - cols : 0, ' ');
}

// A table with a header, as markdown or as aligned text (indented by two).
void AppendTable(std::string& out, const std::vector<std::string>& head,
                 const std::vector<std::vector<std::string>>& table, bool markdown) {
  if (markdown) {
    out += "\n|";
    for (const auto& h : head) out += " " + h + " |";
    out += "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& line : table) {
      out += "|";
      for (const auto& c : line) out += " " + c + " |";
      out += "\n";
    }
    return;
  }
  std::vector<std::size_t> width(head.size(), 0);
  auto cols = [](const std::string& s) {
    std::size_t n = 0;
    for (unsigned char ch : s) n += (ch & 0xC0) != 0x80;
    return n;
  };
  for (std::size_t i = 0; i < head.size(); ++i) width[i] = cols(head[i]);
  for (const auto& line : table)
    for (std::size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], cols(line[i]));
  auto emit = [&](const std::vector<std::string>& line) {
    out += "  ";
    for (std::size_t i = 0; i < line.size(); ++i)
      out += (i + 1 < line.size() ? Pad(line[i], width[i] + 2) : line[i]);
    out += "\n";
  };
  out += "\n";
  emit(head);
  for (const auto& line : table) emit(line);
}

// The report's opening: the run (or runs, side by side) and what a cell,
// the IQM columns (when `any_iqm`) and unstable_fraction (when a row has
// it) mean.
void AppendPreamble(std::string& out, const std::vector<ReportRun>& runs,
                    const std::vector<ReportRow>& rows, bool any_iqm, bool markdown) {
  if (runs.size() == 1) {
    out += (markdown ? "## " : "== ") + Header(runs[0]) + "\n";
  } else {
    out += markdown ? "## Runs side by side\n\n" : "== runs side by side\n";
    for (std::size_t i = 0; i < runs.size(); ++i)
      out += (markdown ? "- " : "  ") + Header(runs[i]) + "\n";
  }
  out += markdown ? "\n" : "";
  out += std::string(markdown ? "" : "  ") +
         "Each cell: the mean over trials of the per-trial task-mean reward, with its 95% "
         "bootstrap interval (summary.json).\n";
  if (any_iqm)
    out += std::string(markdown ? "" : "  ") +
           "IQM: the interquartile mean of the per-(trial, task) scores (auc: each task's mean "
           "reward over the iterations; zero-shot: its reward), with its 95% bootstrap interval "
           "over trials.\n";
  bool any_unstable = false;
  for (const auto& row : rows) any_unstable = any_unstable || row.statistic == "unstable_fraction";
  if (any_unstable)
    out += std::string(markdown ? "" : "  ") +
           "unstable_fraction: the share of the zero-shot policies whose closed loop on the "
           "task's sampled linearisation has spectral radius >= 1.\n";
}

// The main table. Columns: phase, method, statistic, one per run and its
// IQM where iqm[run].
void AppendCellTable(std::string& out, const std::vector<ReportRun>& runs,
                     const std::vector<ReportRow>& rows, const std::vector<bool>& iqm,
                     bool markdown) {
  std::vector<std::string> head = {"phase", "method", "statistic"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    head.push_back(runs.size() == 1 ? "mean [95% interval]" : runs[i].label);
    if (iqm[i]) head.push_back(runs.size() == 1 ? "IQM [95% interval]" : runs[i].label + " IQM");
  }
  std::vector<std::vector<std::string>> table;
  for (const auto& row : rows) {
    std::vector<std::string> line = {row.group, row.method, row.statistic};
    for (std::size_t i = 0; i < row.cells.size(); ++i) {
      line.push_back(CellText(row.cells[i]));
      if (iqm[i]) line.push_back(IqmText(row.cells[i]));
    }
    table.push_back(std::move(line));
  }
  AppendTable(out, head, table, markdown);
}

// Probability of improvement, per run and phase: a matrix of P(row > column).
void AppendImprovementMatrices(std::string& out, const std::vector<ReportRun>& runs,
                               bool markdown) {
  for (const auto& r : runs)
    for (const ImprovementTable& t : ImprovementTables(r.summary)) {
      out += markdown ? "\n### Probability of improvement: " : "\n  probability of improvement: ";
      out += t.phase + (t.score.empty() ? "" : " (" + t.score + ")") +
             (runs.size() > 1 ? " of " + r.label : std::string()) +
             (markdown ? "\n\nP(row > column): the share of the (trial, task) pairs on which "
                         "the row's method scores higher, ties half, with its 95% bootstrap "
                         "interval over trials.\n"
                       : ", P(row > column) over (trial, task) pairs, ties half [95% interval "
                         "over trials]:\n");
      std::vector<std::string> matrix_head = {"P(row > column)"};
      for (const auto& m : t.methods) matrix_head.push_back(m);
      std::vector<std::vector<std::string>> matrix;
      for (const auto& a : t.methods) {
        std::vector<std::string> line = {a};
        for (const auto& b : t.methods) line.push_back(ImprovementText(t, a, b));
        matrix.push_back(std::move(line));
      }
      AppendTable(out, matrix_head, matrix, markdown);
    }
}

// Paired comparisons, per run (they compare methods within one run): those
// of the auc, last, reward and jumpstart statistics.
void AppendComparisons(std::string& out, const std::vector<ReportRun>& runs, bool markdown) {
  for (const auto& r : runs) {
    const json* comps = Find(r.summary, {"comparisons"});
    if (!comps || !comps->is_array() || comps->empty()) continue;
    out += markdown ? "\n### Paired comparisons" : "\n  paired comparisons";
    out += (runs.size() > 1 ? " of " + r.label : std::string()) +
           (markdown ? "\n\n" : " (over trials; a − b, mean ± s.e.):\n");
    for (const auto& c : *comps) {
      if (!c.is_object()) continue;
      const std::string stat = c.contains("statistic") && c["statistic"].is_string()
                                   ? c["statistic"].get<std::string>()
                                   : "";
      if (stat != "auc" && stat != "last" && stat != "reward" && stat != "jumpstart") continue;
      out += (markdown ? "- " : "    ") + Where(c) + ", " + ComparisonText(c) + "\n";
    }
  }
}

std::string TextOrMarkdown(const std::vector<ReportRun>& runs, bool markdown) {
  const std::vector<ReportRow> rows = Rows(runs);
  // An IQM column per run that has any (summaries before rliable's
  // aggregates have none).
  std::vector<bool> iqm(runs.size(), false);
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.cells.size(); ++i) iqm[i] = iqm[i] || HasIqm(row.cells[i]);
  const bool any_iqm = std::find(iqm.begin(), iqm.end(), true) != iqm.end();
  std::string out;
  AppendPreamble(out, runs, rows, any_iqm, markdown);
  AppendCellTable(out, runs, rows, iqm, markdown);
  AppendImprovementMatrices(out, runs, markdown);
  AppendComparisons(out, runs, markdown);
  for (const auto& r : runs) AppendSanity(out, r.summary, runs.size() > 1 ? r.label : "", markdown);
  return out;
}

std::string Json(const std::vector<ReportRun>& runs) {
  json out = json::array();
  for (const auto& r : runs) {
    json run = {{"label", r.label},
                {"dir", r.dir},
                {"rows", json::array()},
                {"comparisons", json::array()}};
    const std::vector<ReportRun> one = {r};  // Rows points into it: keep it alive
    for (const auto& row : Rows(one)) {
      const json* c = row.cells[0];
      json cell = {{"phase", row.group}, {"method", row.method}, {"statistic", row.statistic}};
      if (c != nullptr && c->is_number()) {  // unstable_fraction
        cell["value"] = *c;
        run["rows"].push_back(cell);
        continue;
      }
      if (!IsCell(c)) continue;
      cell["mean"] = (*c)["mean"];
      for (const char* key : {"ci", "n", "iqm", "iqm_ci", "median", "n_scores"})
        if (c->contains(key)) cell[key] = (*c)[key];
      run["rows"].push_back(cell);
    }
    if (const json* comps = Find(r.summary, {"comparisons"}); comps && comps->is_array())
      for (const auto& c : *comps) {
        json e = c;
        e.erase("values");
        if (c.contains("a") && c.contains("b") && c["a"].is_string() && c["b"].is_string())
          e["direction"] = c["a"].get<std::string>() + " − " + c["b"].get<std::string>();
        run["comparisons"].push_back(e);
      }
    // rliable's P(a > b), as summary.json lists them (direction "a > b").
    if (const json* p = Find(r.summary, {"probability_of_improvement"}); p && p->is_array())
      run["probability_of_improvement"] = *p;
    if (const json* s = Find(r.summary, {"sanity"}); s && s->is_object()) run["sanity"] = *s;
    out.push_back(run);
  }
  return out.dump(2) + "\n";
}

}  // namespace

json ReadRunSummary(const std::string& dir) {
  const fs::path file = fs::path(dir) / "summary.json";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError("report: " + dir + ": no such directory");
  if (!fs::is_regular_file(file, ec))
    throw InputError("report: " + dir + " holds no summary.json (not a finished tadell run)");
  json summary;
  const std::string text = ReadFile(file);
  try {
    summary = json::parse(text);
  } catch (const json::exception& e) {  // a number overflow (1e400): where
    throw InputError("report: " + file.string() + JsonOverflowPlace(text) + ": " + e.what());
  }
  if (!summary.is_object()) throw InputError("report: " + file.string() + ": not a summary");
  try {
    ValidateSummary(summary, file.string());
  } catch (const InputError& e) {
    throw InputError(std::string("report: ") + e.what());
  }
  return summary;
}

std::string Report(const std::vector<std::string>& dirs, ReportFormat format) {
  if (dirs.empty()) throw InputError("report: name at least one run directory");
  std::vector<ReportRun> runs;
  for (const auto& d : dirs) runs.push_back(LoadRun(d));
  RunLabels(runs);
  if (format == ReportFormat::kJson) return Json(runs);
  return TextOrMarkdown(runs, format == ReportFormat::kMarkdown);
}

}  // namespace tadell
