// The row model (rl/rows.h): the one CSV writer writes exactly the
// text of a hand-made file, the merge of units keeps the order of one
// in-memory run, and docs/results.md lists exactly the columns of every file.
#include "rl/rows.h"

#include <limits>
#include <set>

#include <gtest/gtest.h>

#include "core/files.h"
#include "domains/domain.h"

namespace tadell {
namespace {

DomainSpec TwoByOne() {
  DomainSpec spec;
  spec.name = "toy";
  spec.state_names = {"p", "v"};
  spec.action_names = {"F"};
  spec.params = {{"m", 1, 2, ""}, {"k", 3, 4, ""}};
  return spec;
}

TEST(Rows, CsvIsTheHandWrittenText) {
  const DomainSpec spec = TwoByOne();
  const std::vector<TaskRow> tasks = {{0, "train", 1, {1.5, 0.1 + 0.2}, {-0.0, 1e-300}}};
  EXPECT_EQ(WriteCsv(tasks, spec),
            "trial,split,task,m,k,x0_p,x0_v\n"
            "0,train,1,1.5,0.30000000000000004,-0,1e-300\n");
  const std::vector<ZeroShotRow> zs = {
      {2, 0, "tadell", -0.5, std::numeric_limits<double>::quiet_NaN(), 0.75},
      {2, 1, "pg", -std::numeric_limits<double>::infinity(), 0, 1}};
  EXPECT_EQ(WriteCsv(zs, spec),
            "trial,task,method,reward,jumpstart,spectral_radius\n2,0,tadell,-0.5,nan,0.75\n"
            "2,1,pg,-inf,0,1\n");
  const std::vector<PolicyRow> policies = {{1, "test", 0, "lqr", {-1, 0.25}, 0.5}};
  EXPECT_EQ(WriteCsv(policies, spec),
            "trial,split,task,method,theta_F_p,theta_F_v,spectral_radius\n"
            "1,test,0,lqr,-1,0.25,0.5\n");
  EXPECT_EQ(WriteCsv(std::vector<CurveRow>{}, spec), "phase,method,trial,task,iteration,reward\n");
}

TEST(Rows, MergeGroupsByKeyInFirstSeenOrderThenByUnit) {
  // Two units with learning curves of pg and tadell and pg's warm start:
  // the merge is every (phase, method) group in unit 0's order, and within
  // it unit 0's rows before unit 1's, each in its own order.
  Tables u0, u1;
  for (int trial = 0; trial < 2; ++trial) {
    Tables& u = trial == 0 ? u0 : u1;
    for (const char* m : {"pg", "tadell"})
      for (int task = 0; task < 2; ++task)
        u.curves.push_back({"learning", m, trial, task, 0, trial + 0.1 * task});
    u.curves.push_back({"warm_start", "pg", trial, 0, 0, -1.0 * trial});
    u.tasks.push_back({trial, "train", 0, {1}, {0}});
  }
  const Tables merged = MergeTables({&u0, &u1});
  std::vector<std::string> got;
  for (const CurveRow& r : merged.curves)
    got.push_back(r.phase + "/" + r.method + "/" + std::to_string(r.trial) + "/" +
                  std::to_string(r.task));
  const std::vector<std::string> want = {
      "learning/pg/0/0",     "learning/pg/0/1",     "learning/pg/1/0",     "learning/pg/1/1",
      "learning/tadell/0/0", "learning/tadell/0/1", "learning/tadell/1/0", "learning/tadell/1/1",
      "warm_start/pg/0/0",   "warm_start/pg/1/0"};
  EXPECT_EQ(got, want);
  ASSERT_EQ(merged.tasks.size(), 2u);  // no group: units in order
  EXPECT_EQ(merged.tasks[1].trial, 1);
}

// The column names docs/results.md gives in the `| column | meaning |` table
// of the section "### `<file>`": the backticked names of each row's first cell.
std::vector<std::string> DocumentedColumns(const std::string& doc, const std::string& file) {
  const std::string heading = "### `" + file + "`";
  const std::size_t start = doc.find(heading);
  if (start == std::string::npos) return {"<no section " + heading + ">"};
  std::size_t end = doc.find("\n#", start + heading.size());
  const std::string section =
      doc.substr(start, end == std::string::npos ? std::string::npos : end - start);
  const std::size_t table = section.find("| column | meaning |");
  if (table == std::string::npos) return {"<no column table in " + heading + ">"};
  std::vector<std::string> names;
  std::size_t line = section.find('\n', section.find('\n', table) + 1) + 1;  // past the |---| line
  while (line < section.size() && section[line] == '|') {
    const std::size_t eol = section.find('\n', line);
    const std::string row = section.substr(line, eol - line);
    const std::string first = row.substr(1, row.find('|', 1) - 1);
    // The backticked names: the text between each pair of backticks.
    for (std::size_t open = first.find('`'); open != std::string::npos;) {
      const std::size_t close = first.find('`', open + 1);
      if (close == std::string::npos) break;
      names.push_back(first.substr(open + 1, close - open - 1));
      open = first.find('`', close + 1);
    }
    if (eol == std::string::npos) break;
    line = eol + 1;
  }
  return names;
}

TEST(Rows, ResultsDocListsExactlyTheColumnsOfEveryFile) {
  const std::string doc = ReadFile(std::string(TADELL_SOURCE_DIR) + "/docs/results.md");
  // Vector columns are documented by their pattern.
  DomainSpec pattern;
  pattern.state_names = {"<state>"};
  pattern.action_names = {"<action>"};
  pattern.params = {{"<parameter>", 0, 0, ""}};
  int files = 0;
  const Tables empty;
  Tables::ForEach(empty, [&](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    EXPECT_EQ(DocumentedColumns(doc, Row::kFile), CsvColumns<Row>(pattern)) << Row::kFile;
    ++files;
  });
  EXPECT_GE(files, 7);  // the seven files of the paper's experiments, at least
}

}  // namespace
}  // namespace tadell
