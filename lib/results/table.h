// The row model of a run's tables (docs/results.md documents every column),
// for any problem family.
//
// Every CSV file of a run is a table of one row type. Each row type lists
// its columns once, in file order, in a static `Visit(row, v)` (the pattern
// of the config options' Visit): `v(name, field)` per column, with fields of
// four kinds, int, std::string, double and std::vector<double> (a vector
// column expands to one CSV column per entry, named by the family's
// ColumnNamer), a static `kFile` (its file name) and a static `GroupBy()`
// (the string columns its merge groups by). From that one list come
//   * the CSV writer (`WriteCsv`): ints as decimal, doubles as the shortest
//     text that reads back exactly (core/format.h), nan / inf / -inf spelled
//     out;
//   * the unit codec (`TableToJson` / `TableFromJson`): a table as
//     {"columns": [...], "rows": [[...], ...]}, doubles as JSON numbers and
//     non-finite doubles in the one encoding of core/json_number.h;
//   * the merge of units (`MergeRows`): rows of every unit, grouped by the
//     row type's `GroupBy` columns in first-seen order, then by unit, which
//     is the order a single in-memory run would have written them.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/format.h"
#include "core/json_number.h"

namespace tadell {

// The CSV column names of a vector column (e.g. "params" -> the task
// parameters' names); the problem family knows them.
using ColumnNamer = std::function<std::vector<std::string>(const std::string& column)>;

// The CSV header's column names of row type Row, vector columns named by `names`.
template <class Row>
std::vector<std::string> CsvColumns(const ColumnNamer& names) {
  std::vector<std::string> columns;
  Row row;
  auto visit = [&](const char* name, const auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::vector<double>>) {
      for (auto& n : names(name)) columns.push_back(std::move(n));
    } else {
      columns.emplace_back(name);
    }
  };
  Row::Visit(std::as_const(row), visit);
  return columns;
}

// A whole CSV file: the header, then one line per row.
template <class Row>
std::string WriteCsv(const std::vector<Row>& rows, const ColumnNamer& names) {
  std::string out;
  for (const auto& name : CsvColumns<Row>(names)) out += (out.empty() ? "" : ",") + name;
  out += "\n";
  for (const Row& row : rows) {
    bool first = true;
    auto cell = [&](const char*, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      auto sep = [&] {
        if (!first) out += ',';
        first = false;
      };
      if constexpr (std::is_same_v<T, int>) {
        sep();
        out += std::to_string(field);
      } else if constexpr (std::is_same_v<T, double>) {
        sep();
        AppendDouble(out, field);
      } else if constexpr (std::is_same_v<T, std::string>) {
        sep();
        out += field;
      } else {
        static_assert(std::is_same_v<T, std::vector<double>>,
                      "a row column is int, double, string or vector");
        for (double x : field) {
          sep();
          AppendDouble(out, x);
        }
      }
    };
    Row::Visit(row, cell);
    out += "\n";
  }
  return out;
}

// The column names of Row as stored in a unit (vector columns unexpanded).
template <class Row>
std::vector<std::string> UnitColumns() {
  std::vector<std::string> names;
  Row row;
  auto visit = [&](const char* name, const auto&) { names.emplace_back(name); };
  Row::Visit(std::as_const(row), visit);
  return names;
}

// A table as stored in a unit: {"columns": [...], "rows": [[...], ...]}.
template <class Row>
nlohmann::json TableToJson(const std::vector<Row>& rows) {
  nlohmann::json out_rows = nlohmann::json::array();
  for (const Row& row : rows) {
    nlohmann::json cells = nlohmann::json::array();
    auto cell = [&](const char*, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, double>) {
        cells.push_back(JsonNumber(field));
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        nlohmann::json a = nlohmann::json::array();
        for (double x : field) a.push_back(JsonNumber(x));
        cells.push_back(std::move(a));
      } else {
        cells.push_back(field);
      }
    };
    Row::Visit(row, cell);
    out_rows.push_back(std::move(cells));
  }
  return {{"columns", UnitColumns<Row>()}, {"rows", std::move(out_rows)}};
}

// The inverse of TableToJson; throws std::runtime_error when the columns are
// not Row's (a unit of another format) or a cell has the wrong type.
template <class Row>
std::vector<Row> TableFromJson(const nlohmann::json& j) {
  const std::vector<std::string> columns = UnitColumns<Row>();
  if (j.at("columns").get<std::vector<std::string>>() != columns)
    throw std::runtime_error(std::string("the columns of ") + Row::kFile +
                             " differ from this version's");
  std::vector<Row> rows;
  for (const auto& cells : j.at("rows")) {
    if (cells.size() != columns.size())
      throw std::runtime_error(std::string("a row of ") + Row::kFile +
                               " has the wrong number of cells");
    Row row;
    std::size_t i = 0;
    auto cell = [&](const char*, auto& field) {
      using T = std::decay_t<decltype(field)>;
      const nlohmann::json& c = cells[i++];
      if constexpr (std::is_same_v<T, double>) {
        field = NumberFromJson(c);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        field.clear();
        for (const auto& x : c) field.push_back(NumberFromJson(x));
      } else {
        field = c.get<T>();
      }
    };
    Row::Visit(row, cell);
    rows.push_back(std::move(row));
  }
  return rows;
}

// The GroupBy key of a row: its group columns' values (string columns)
// joined by newlines.
template <class Row>
std::string GroupKey(const Row& row, const std::vector<std::string>& group) {
  std::string key;
  auto visit = [&](const char* name, const auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::string>) {
      if (std::find(group.begin(), group.end(), name) != group.end()) key += field + "\n";
    }
  };
  Row::Visit(row, visit);
  return key;
}

// The rows of every part (units in trial order), grouped by GroupKey in
// first-seen order, then by part: the order one in-memory run writes.
template <class Row>
std::vector<Row> MergeRows(const std::vector<const std::vector<Row>*>& parts) {
  const std::vector<std::string> group = Row::GroupBy();
  std::map<std::string, std::size_t> rank;  // key -> first-seen position
  std::vector<std::pair<std::size_t, const Row*>> keyed;
  for (const auto* rows : parts)
    for (const Row& row : *rows) {
      const std::size_t k = rank.emplace(GroupKey(row, group), rank.size()).first->second;
      keyed.emplace_back(k, &row);
    }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Row> out;
  out.reserve(keyed.size());
  for (const auto& [k, row] : keyed) out.push_back(*row);
  return out;
}


// Finite or flagged (docs/results.md, "Finite results"): every number of
// every table must be finite. The first non-finite cell of `rows`, as
// "data row <i> (<its int and string columns>): <column> is nan", or "".
template <class Row>
std::string FirstNonFiniteCell(const std::vector<Row>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string bad;
    auto find = [&bad](const char* name, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if (!bad.empty()) return;
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(field)) bad = std::string(name) + " is " + FormatDouble(field);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        for (std::size_t j = 0; j < field.size() && bad.empty(); ++j)
          if (!std::isfinite(field[j]))
            bad =
                std::string(name) + " entry " + std::to_string(j) + " is " + FormatDouble(field[j]);
      }
    };
    Row::Visit(rows[i], find);
    if (bad.empty()) continue;
    std::string key;
    auto describe = [&key](const char* name, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, int>) {
        key += (key.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(field);
      } else if constexpr (std::is_same_v<T, std::string>) {
        key += (key.empty() ? "" : ", ") + std::string(name) + " " + field;
      }
    };
    Row::Visit(rows[i], describe);
    return "data row " + std::to_string(i + 1) + " (" + key + "): " + bad;
  }
  return "";
}


}  // namespace tadell
