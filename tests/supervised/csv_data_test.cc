// LoadCsvData (lib/supervised/csv_data.h) on the two shipped data sets, with
// counts and values checked against the files independently (awk), and every
// input error on a small file written to a temporary directory.
#include "supervised/csv_data.h"

#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "config/loader.h"
#include "core/check.h"
#include "runs/units.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

const std::string kCsvSourceDir = TADELL_SOURCE_DIR;

CsvDataOptions SchoolOptions() {
  CsvDataOptions o;
  o.file = kCsvSourceDir + "/data/school.csv.gz";
  o.task = "school";
  o.features = {"x1..x21"};
  o.target = "score";
  o.descriptor = {"x22..x27", "mean(x4)", "mean(x5)"};
  return o;
}

// A small data set: tasks b and a interleaved (so first appearance is b),
// c constant within each task.
const char* const kCsvSmall =
    "g,x1,x2,c,y\n"
    "b,1,2,5,0\n"
    "a,3,4,7,1\n"
    "b,5,6,5,1\n"
    "a,7,8,7,0\n"
    "a,2,0,7,1\n";

CsvDataOptions SmallOptions(const std::string& file) {
  CsvDataOptions o;
  o.file = file;
  o.problem = Problem::kClassification;
  o.task = "g";
  o.features = {"x1", "x2"};
  o.target = "y";
  o.descriptor = {"c", "mean(x1)", "std(x1)", "min(x2)", "max(x2)", "rows"};
  o.min_samples = 2;
  return o;
}

// The message of loading `o`, "" when it loads.
std::string CsvLoadError(const CsvDataOptions& o) {
  try {
    LoadCsvData(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class CsvDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("tadell_csv_data_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  std::string WriteGz(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    gzFile gz = gzopen(path.c_str(), "wb");
    EXPECT_NE(gz, nullptr);
    EXPECT_EQ(gzwrite(gz, content.data(), static_cast<unsigned>(content.size())),
              static_cast<int>(content.size()));
    gzclose(gz);
    return path;
  }
  fs::path dir_;
};

TEST(CsvData, SchoolHas139TasksOf22To251Students) {
  const SupervisedData data = LoadCsvData(SchoolOptions());
  ASSERT_EQ(data.tasks.size(), 139u);
  EXPECT_EQ(data.problem, Problem::kRegression);
  EXPECT_EQ(data.feature_names.size(), 21u);
  EXPECT_EQ(data.feature_names.back(), "x21");
  EXPECT_EQ(data.descriptor_names, (std::vector<std::string>{"x22", "x23", "x24", "x25", "x26",
                                                             "x27", "mean(x4)", "mean(x5)"}));
  EXPECT_EQ(data.source_hash.size(), 16u);
  std::map<std::string, long> rows;
  long total = 0, smallest = 1 << 30, largest = 0;
  for (std::size_t i = 0; i < data.tasks.size(); ++i) {
    const SupervisedTask& t = data.tasks[i];
    EXPECT_EQ(t.id, static_cast<int>(i));
    EXPECT_EQ(t.name, std::to_string(i + 1));  // the file lists schools 1..139 in order
    ASSERT_EQ(t.x.cols(), 22);
    EXPECT_TRUE((t.x.col(21).array() == 1.0).all());
    EXPECT_EQ(t.y.size(), t.x.rows());
    ASSERT_EQ(t.descriptor.size(), 8);
    // x22..x27: two one-hot groups of three.
    EXPECT_EQ(t.descriptor.head(3).sum(), 1.0);
    EXPECT_EQ(t.descriptor.segment(3, 3).sum(), 1.0);
    rows[t.name] = t.x.rows();
    total += t.x.rows();
    smallest = std::min<long>(smallest, t.x.rows());
    largest = std::max<long>(largest, t.x.rows());
  }
  EXPECT_EQ(total, 15362);
  EXPECT_EQ(smallest, 22);
  EXPECT_EQ(largest, 251);
  EXPECT_EQ(rows["76"], 22);
  EXPECT_EQ(rows["30"], 251);
  EXPECT_EQ(rows["1"], 200);
  EXPECT_EQ(rows["139"], 23);
  // School 1 (first row 1,1,0,0,24,18,...,1,0,0,1,0,0,17): x22..x27 and the
  // means of x4, x5 over its 200 students (computed with awk from the file).
  const SupervisedTask& first = data.tasks[0];
  EXPECT_EQ(first.descriptor.head(6), (Eigen::VectorXd(6) << 1, 0, 0, 1, 0, 0).finished());
  EXPECT_NEAR(first.descriptor(6), 35.4, 1e-12);
  EXPECT_NEAR(first.descriptor(7), 15.875, 1e-12);
  EXPECT_EQ(first.x.row(0).head(5), (Eigen::RowVectorXd(5) << 1, 0, 0, 24, 18).finished());
  EXPECT_EQ(first.y(0), 17.0);
  EXPECT_EQ(data.tasks[138].descriptor.head(6),
            (Eigen::VectorXd(6) << 0, 0, 1, 1, 0, 0).finished());
}

TEST(CsvData, SchoolYearAttributesAreNotConstantWithinASchool) {
  // x4 is constant only within a school and year: as a descriptor column
  // it is refused, naming the file, a line, the column and the school.
  CsvDataOptions o = SchoolOptions();
  o.descriptor = {"x4"};
  try {
    LoadCsvData(o);
    FAIL() << "x4 accepted as a school-level column";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("school.csv.gz:"), std::string::npos) << m;
    EXPECT_NE(m.find("column 'x4'"), std::string::npos) << m;
    EXPECT_NE(m.find("task school = '"), std::string::npos) << m;
    EXPECT_NE(m.find("constant within every task"), std::string::npos) << m;
  }
}

TEST(CsvData, LandmineHas29FieldsWithTheirTerrainAsDescriptor) {
  CsvDataOptions o;
  o.file = kCsvSourceDir + "/data/landmine.csv.gz";
  o.problem = Problem::kClassification;
  o.task = "field";
  o.features = {"x1..x9"};
  o.target = "mine";
  o.descriptor_file = kCsvSourceDir + "/data/landmine_tasks.csv";
  o.descriptor_columns = {"foliated"};
  const SupervisedData data = LoadCsvData(o);
  ASSERT_EQ(data.tasks.size(), 29u);
  EXPECT_EQ(data.descriptor_names, std::vector<std::string>{"foliated"});
  long total = 0;
  for (std::size_t i = 0; i < data.tasks.size(); ++i) {
    const SupervisedTask& t = data.tasks[i];
    EXPECT_EQ(t.name, std::to_string(i + 1));
    EXPECT_EQ(t.x.cols(), 10);
    EXPECT_GE(t.x.rows(), 445);
    EXPECT_LE(t.x.rows(), 690);
    EXPECT_TRUE((t.y.array() == 0.0 || t.y.array() == 1.0).all());
    ASSERT_EQ(t.descriptor.size(), 1);
    EXPECT_EQ(t.descriptor(0), i < 15 ? 1.0 : 0.0) << "field " << t.name;
    total += t.x.rows();
  }
  EXPECT_EQ(total, 14820);
  // Counted with awk: field 1 has 690 samples, 40 mines; field 29 449, 42.
  EXPECT_EQ(data.tasks[0].x.rows(), 690);
  EXPECT_EQ(data.tasks[0].y.sum(), 40.0);
  EXPECT_EQ(data.tasks[28].x.rows(), 449);
  EXPECT_EQ(data.tasks[28].y.sum(), 42.0);
}

TEST_F(CsvDataTest, TasksInOrderOfFirstAppearanceWithExactAggregates) {
  const SupervisedData data = LoadCsvData(SmallOptions(Write("small.csv", kCsvSmall)));
  ASSERT_EQ(data.tasks.size(), 2u);
  EXPECT_EQ(data.tasks[0].name, "b");
  EXPECT_EQ(data.tasks[1].name, "a");
  const Eigen::MatrixXd xb = (Eigen::MatrixXd(2, 3) << 1, 2, 1, 5, 6, 1).finished();
  EXPECT_EQ(data.tasks[0].x, xb);
  EXPECT_EQ(data.tasks[1].y, Eigen::Vector3d(1, 0, 1));
  // c, mean(x1), std(x1) (population), min(x2), max(x2), rows.
  EXPECT_EQ(data.tasks[0].descriptor, (Eigen::VectorXd(6) << 5, 3, 2, 2, 6, 2).finished());
  const Eigen::VectorXd a = data.tasks[1].descriptor;
  EXPECT_EQ(a(0), 7.0);
  EXPECT_EQ(a(1), 4.0);
  EXPECT_NEAR(a(2), std::sqrt((1.0 + 9.0 + 4.0) / 3.0), 1e-15);
  EXPECT_EQ(a.tail(3), Eigen::Vector3d(0, 8, 3));
  EXPECT_EQ(data.descriptor_names.front(), "c");
  EXPECT_EQ(data.descriptor_names.back(), "rows");
}

TEST_F(CsvDataTest, ARangeInsideAnAggregateGivesOneEntryPerColumn) {
  CsvDataOptions o = SmallOptions(Write("small.csv", kCsvSmall));
  o.descriptor = {"max(x1..x2)", "c"};
  const SupervisedData data = LoadCsvData(o);
  EXPECT_EQ(data.descriptor_names, (std::vector<std::string>{"max(x1)", "max(x2)", "c"}));
  EXPECT_EQ(data.tasks[0].descriptor, Eigen::Vector3d(5, 6, 5));
  EXPECT_EQ(data.tasks[1].descriptor, Eigen::Vector3d(7, 8, 7));
}

TEST_F(CsvDataTest, PlainAndGzipReadAlikeAndTheHashFollowsTheBytes) {
  const SupervisedData plain = LoadCsvData(SmallOptions(Write("s.csv", kCsvSmall)));
  const SupervisedData gz = LoadCsvData(SmallOptions(WriteGz("s.csv.gz", kCsvSmall)));
  ASSERT_EQ(plain.tasks.size(), gz.tasks.size());
  for (std::size_t i = 0; i < plain.tasks.size(); ++i) {
    EXPECT_EQ(plain.tasks[i].x, gz.tasks[i].x);
    EXPECT_EQ(plain.tasks[i].descriptor, gz.tasks[i].descriptor);
  }
  EXPECT_EQ(plain.source_hash, gz.source_hash);  // of the decompressed bytes
  EXPECT_EQ(plain.source_hash, ConfigHash(kCsvSmall));
  const std::string changed = std::string(kCsvSmall) + "b,1,2,5,1\n";
  EXPECT_NE(LoadCsvData(SmallOptions(Write("t.csv", changed))).source_hash, plain.source_hash);
}

TEST(CsvData, RangesExpandAndMalformedOnesAreRefused) {
  EXPECT_EQ(ExpandColumnRanges({"a", "x1..x3", "m08..m10"}, "k"),
            (std::vector<std::string>{"a", "x1", "x2", "x3", "m08", "m09", "m10"}));
  EXPECT_EQ(ExpandColumnRanges({"x5..x5"}, "k"), std::vector<std::string>{"x5"});
  for (const char* bad : {"x3..x1", "x1..y3", "x1..", "..x3", "x..x"}) {
    try {
      ExpandColumnRanges({bad}, "data.features");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'data.features' entry '" + std::string(bad) + "'"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(CsvData, OptionsTheSchemaCannotCheck) {
  std::string error;
  CsvDataOptions o = SchoolOptions();
  EXPECT_TRUE(o.IsValid("data", &error)) << error;
  const auto invalid = [&](CsvDataOptions bad, const std::string& expect) {
    std::string message;
    EXPECT_FALSE(bad.IsValid("data", &message)) << expect;
    EXPECT_NE(message.find(expect), std::string::npos) << message;
  };
  CsvDataOptions b = o;
  b.file = "";
  invalid(b, "'data.file' is required");
  b = o;
  b.features = {"x1", "score"};
  invalid(b, "the target column");
  b = o;
  b.features = {"x1..x3", "x2"};
  invalid(b, "names column 'x2' twice");
  b = o;
  b.descriptor = {"median(x4)"};
  invalid(b, "'data.descriptor' entry 'median(x4)'");
  b = o;
  b.descriptor = {};
  invalid(b, "no descriptor entry");
  b = o;
  b.descriptor_file = "tasks.csv";
  invalid(b, "go together");
  EXPECT_FALSE(CsvLoadError(b).empty());  // LoadCsvData checks them too
}

// Loading `o` fails with a message holding every one of `parts`.
void ExpectCsvError(const CsvDataOptions& o, const std::vector<std::string>& parts) {
  const std::string message = CsvLoadError(o);
  EXPECT_FALSE(message.empty()) << "loaded";
  for (const auto& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

// kCsvSmall with line `line` (1 = the header) replaced by `text`.
std::string CsvSmallWithLine(int line, const std::string& text) {
  std::string out, rest = kCsvSmall;
  for (int i = 1; !rest.empty(); ++i) {
    const std::size_t end = rest.find('\n');
    out += (i == line ? text : rest.substr(0, end)) + "\n";
    rest = rest.substr(end + 1);
  }
  return out;
}

TEST_F(CsvDataTest, MissingEmptyAndNonCsvFiles) {
  const std::string missing = (dir_ / "nope.csv.gz").string();
  ExpectCsvError(SmallOptions(missing), {missing, "does not exist"});
  ExpectCsvError(SmallOptions(Write("empty.csv", "\n\n")), {"empty.csv", "empty file"});
  ExpectCsvError(SmallOptions(Write("header.csv", "g,x1,x2,c,y\n")),
                 {"header.csv", "no data rows"});
  ExpectCsvError(SmallOptions(Write("bin.csv", std::string("g,x1\n1,\0\x01", 10))),
                 {"bin.csv:2", "not a CSV file"});
  // A gzip file cut short: the stream ends before its trailer.
  std::string big;
  for (int i = 0; i < 2000; ++i) big += "b," + std::to_string(i) + ",2,5,0\n";
  const std::string gz = WriteGz("cut.csv.gz", std::string("g,x1,x2,c,y\n") + big);
  fs::resize_file(gz, fs::file_size(gz) / 2);
  ExpectCsvError(SmallOptions(gz), {"cut.csv.gz", "not a valid gzip-compressed file"});
}

TEST_F(CsvDataTest, AMissingColumnIsNamedWithTheClosestOne) {
  CsvDataOptions o = SmallOptions(Write("small.csv", kCsvSmall));
  o.target = "yy";
  ExpectCsvError(o,
                 {"small.csv:1: the header has no column 'yy' (the target)", "did you mean 'y'?"});
  o = SmallOptions(o.file);
  o.descriptor = {"mean(x3)"};
  ExpectCsvError(o, {"small.csv:1", "no column 'x3' (descriptor entry 'mean(x3)')"});
  o = SmallOptions(o.file);
  o.task = "group";
  ExpectCsvError(o, {"no column 'group' (the task column)"});
}

TEST_F(CsvDataTest, BadValuesAndRowsNameTheLineAndColumn) {
  ExpectCsvError(SmallOptions(Write("a.csv", CsvSmallWithLine(3, "a,3,abc,7,1"))),
                 {"a.csv:3, column 'x2': 'abc' is not a number"});
  ExpectCsvError(SmallOptions(Write("b.csv", CsvSmallWithLine(4, "b,nan,6,5,1"))),
                 {"b.csv:4, column 'x1': 'nan' is not finite"});
  ExpectCsvError(SmallOptions(Write("c.csv", CsvSmallWithLine(5, "a,7,8,7,0,1"))),
                 {"c.csv:5: 6 fields, but the header (line 1) has 5"});
  ExpectCsvError(SmallOptions(Write("d.csv", CsvSmallWithLine(2, "b,1,2,5,2"))),
                 {"d.csv:2, column 'y': 2; a classification target must be 0 or 1"});
  // The same value is fine for regression.
  CsvDataOptions o = SmallOptions(Write("e.csv", CsvSmallWithLine(2, "b,1,2,5,2")));
  o.problem = Problem::kRegression;
  EXPECT_EQ(CsvLoadError(o), "");
}

TEST_F(CsvDataTest, TasksWithTooFewRowsOrOneClassAreRefused) {
  CsvDataOptions o = SmallOptions(Write("small.csv", kCsvSmall));
  o.min_samples = 3;
  ExpectCsvError(
      o, {"small.csv: task g = 'b' (first at line 2) has 2 rows", "fewer than min_samples = 3"});
  ExpectCsvError(SmallOptions(Write("one.csv", CsvSmallWithLine(4, "b,5,6,5,0"))),
                 {"one.csv: task g = 'b'", "only label 0", "both classes"});
}

TEST_F(CsvDataTest, ADescriptorColumnVaryingWithinATaskIsRefused) {
  ExpectCsvError(SmallOptions(Write("vary.csv", CsvSmallWithLine(5, "a,7,8,6,0"))),
                 {"vary.csv:5, column 'c': 6, but 7 at line 3 for task g = 'a'",
                  "constant within every task"});
}

TEST_F(CsvDataTest, DescriptorFileAddsTaskColumnsAndChecksItsRows) {
  CsvDataOptions o = SmallOptions(Write("small.csv", kCsvSmall));
  o.descriptor = {"rows"};
  o.descriptor_columns = {"t1..t2"};
  o.descriptor_file = Write("tasks.csv", "t2,g,t1\n0.5,a,1\n-2,b,3\nx,z,4\n");
  // Rows are matched by the task's text, in any order; unused rows are ignored.
  ExpectCsvError(o, {"tasks.csv:4, column 't2': 'x' is not a number"});
  o.descriptor_file = Write("tasks.csv", "t2,g,t1\n0.5,a,1\n-2,b,3\n7,z,4\n");
  const SupervisedData data = LoadCsvData(o);
  EXPECT_EQ(data.descriptor_names, (std::vector<std::string>{"rows", "t1", "t2"}));
  EXPECT_EQ(data.tasks[0].descriptor, Eigen::Vector3d(2, 3, -2));
  EXPECT_EQ(data.tasks[1].descriptor, Eigen::Vector3d(3, 1, 0.5));
  EXPECT_EQ(data.source_hash,
            ConfigHash(std::string(kCsvSmall) + "t2,g,t1\n0.5,a,1\n-2,b,3\n7,z,4\n"));

  o.descriptor_file = Write("missing.csv", "g,t1,t2\nb,1,2\n");
  ExpectCsvError(o, {"missing.csv: no row for task g = 'a'", "small.csv:3"});
  o.descriptor_file = Write("twice.csv", "g,t1,t2\nb,1,2\na,1,2\nb,3,4\n");
  ExpectCsvError(o, {"twice.csv:4: a second row for task g = 'b' (the first is line 2)"});
  o.descriptor_file = Write("nokey.csv", "field,t1,t2\nb,1,2\na,1,2\n");
  ExpectCsvError(o, {"nokey.csv:1: the header has no column 'g'"});
  o.descriptor_file = (dir_ / "absent.csv").string();
  ExpectCsvError(o, {"descriptor file", "absent.csv", "does not exist"});
}

TEST_F(CsvDataTest, OptionsReadFromYamlAndWrittenBack) {
  const std::string yaml = Write("c.yaml",
                                 "file: data/x.csv.gz\n"
                                 "problem: classification\n"
                                 "task: field\n"
                                 "features: [x1..x9]\n"
                                 "target: mine\n"
                                 "descriptor: [rows, mean(x1), x2]\n");
  CsvDataOptions o;
  config::Load(yaml, {"min_samples=5"}, o, [](const CsvDataOptions&, config::Context&) {});
  EXPECT_EQ(o.problem, Problem::kClassification);
  EXPECT_EQ(o.features, std::vector<std::string>{"x1..x9"});
  EXPECT_EQ(o.descriptor, (std::vector<std::string>{"rows", "mean(x1)", "x2"}));
  EXPECT_EQ(o.min_samples, 5);
  std::string error;
  EXPECT_TRUE(o.IsValid("data", &error)) << error;
  CsvDataOptions again;
  config::Load(Write("again.yaml", config::ToYaml(o, true)), {}, again,
               [](const CsvDataOptions&, config::Context&) {});
  EXPECT_EQ(config::ToYaml(again, false), config::ToYaml(o, false));
  CsvDataOptions bad;
  EXPECT_THROW(
      config::Load(yaml, {"min_samples=0"}, bad, [](const CsvDataOptions&, config::Context&) {}),
      config::ConfigError);
}

}  // namespace
}  // namespace tadell
