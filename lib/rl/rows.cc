#include "rl/rows.h"

#include "core/check.h"

namespace tadell {

std::vector<std::string> VectorColumnNames(const std::string& column, const DomainSpec& spec) {
  std::vector<std::string> names;
  if (column == "params") {
    for (const auto& p : spec.params) names.push_back(p.name);
  } else if (column == "x0") {
    for (const auto& s : spec.state_names) names.push_back("x0_" + s);
  } else if (column == "theta") {
    for (const auto& a : spec.action_names)
      for (const auto& x : spec.state_names) names.push_back("theta_" + a + "_" + x);
  } else {
    TADELL_CHECK_MSG(false, "no CSV names for the vector column '" << column << "'");
  }
  return names;
}

ColumnNamer DomainColumns(const DomainSpec& spec) {
  return [spec](const std::string& column) { return VectorColumnNames(column, spec); };
}

Tables MergeTables(const std::vector<const Tables*>& parts) {
  Tables out;
  Tables::ForEach(out, [&](auto& merged) {
    using Rows = std::decay_t<decltype(merged)>;
    std::vector<const Rows*> rows;
    for (const Tables* part : parts)
      Tables::ForEach(*part, [&](const auto& table) {
        if constexpr (std::is_same_v<std::decay_t<decltype(table)>, Rows>) rows.push_back(&table);
      });
    merged = MergeRows(rows);
  });
  return out;
}

std::pair<std::string, std::string> FirstNonFiniteCell(const Tables& tables) {
  std::pair<std::string, std::string> bad;
  Tables::ForEach(tables, [&bad](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    if (!bad.first.empty()) return;
    if (std::string cell = FirstNonFiniteCell(rows); !cell.empty()) bad = {Row::kFile, cell};
  });
  return bad;
}

}  // namespace tadell
