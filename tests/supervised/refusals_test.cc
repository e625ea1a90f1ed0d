// The supervised family's refusals before anything runs: the CSV reader
// (one gzip stream, task names in UTF-8, one sign, magnitudes the fits can
// sum), the per-task evaluation splits (supervised/validate.h, against
// SplitTrial itself), the basis-size limit and the memory estimate
// (supervised/resources.h), and the synthetic sizes' integer arithmetic.
#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <climits>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "config/loader.h"
#include "core/check.h"
#include "core/rng.h"
#include "core/text.h"
#include "supervised/csv_data.h"
#include "supervised/csv_table.h"
#include "supervised/family.h"
#include "supervised/protocol.h"
#include "supervised/resources.h"
#include "supervised/synthetic.h"
#include "supervised/validate.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

// Two tasks of six rows, a task-constant descriptor m; `cell` replaces the
// x1 value of the second data row (line 3).
std::string RefusalCsv(const std::string& cell = "2", const std::string& task_a = "a") {
  return "task,x1,m,y\n" + task_a + ",1,1,0\n" + task_a + "," + cell + ",1,1\n" + task_a +
         ",3,1,0\n" + task_a + ",4,1,1\n" + task_a + ",5,1,0\n" + task_a + ",6,1,1\n" +
         "b,1,2,1\nb,2,2,0\nb,3,2,1\nb,4,2,0\nb,5,2,1\nb,6,2,0\n";
}

std::string Gzip(const std::string& text) {
  uLongf size = compressBound(static_cast<uLong>(text.size())) + 32;
  std::string out(size, '\0');
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

class SupervisedRefusalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("tadell_refusals_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  CsvDataOptions Options(const std::string& file) const {
    CsvDataOptions o;
    o.file = file;
    o.problem = Problem::kClassification;
    o.task = "task";
    o.features = {"x1"};
    o.target = "y";
    o.descriptor = {"m"};
    o.min_samples = 2;
    return o;
  }
  std::string LoadError(const CsvDataOptions& o) const {
    try {
      LoadCsvData(o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(SupervisedRefusalTest, OneGzipStreamReadsAsThePlainFileAndTrailingDataIsRefused) {
  const std::string text = RefusalCsv();
  EXPECT_EQ(CsvReadBytes(Write("one.csv.gz", Gzip(text)), "data file"), text);
  EXPECT_EQ(CsvReadBytes(Write("plain.csv", text), "data file"), text);
  const std::string more = "c,1,3,0\nc,2,3,1\n";
  for (const auto& [name, bytes, what] :
       {std::tuple<std::string, std::string, std::string>{"member.csv.gz", Gzip(text) + Gzip(more),
                                                          "a second gzip member"},
        {"tail.csv.gz", Gzip(text) + more, "appended data"}}) {
    SCOPED_TRACE(name);
    const std::string file = Write(name, bytes);
    const std::string error = LoadError(Options(file));
    EXPECT_TRUE(Has(error, file + ": " + std::to_string(bytes.size() - Gzip(text).size()) +
                               " bytes after the end of its gzip stream"))
        << error;
    EXPECT_TRUE(Has(error, what)) << error;
  }
  const std::string gz = Gzip(text);
  const std::string cut = Write("cut.csv.gz", gz.substr(0, gz.size() - 9));
  EXPECT_TRUE(Has(LoadError(Options(cut)), "not a valid gzip-compressed file"));
}

TEST_F(SupervisedRefusalTest, TaskNamesThatAreNotUtf8OrHoldControlCharactersAreRefused) {
  // caf\xe9 and caf\xe8 (Latin-1) would both become caf\ufffd and merge.
  const std::string latin = Write("latin.csv", RefusalCsv("2", "caf\xe9"));
  const std::string error = LoadError(Options(latin));
  EXPECT_TRUE(Has(error, latin + ":2, column 'task': the task name 'caf\\xe9' is not UTF-8"))
      << error;
  const std::string control = Write("control.csv", RefusalCsv("2", "a\x01"));
  EXPECT_TRUE(Has(LoadError(Options(control)), "'a\\x01' holds a control character"));
  EXPECT_EQ(LoadError(Options(Write("utf8.csv", RefusalCsv("2", "caf\xc3\xa9")))), "");
}

TEST_F(SupervisedRefusalTest, ANumberHasOneSignAndARange) {
  EXPECT_EQ(LoadCsvData(Options(Write("plus.csv", RefusalCsv("+2")))).tasks[0].x(1, 0), 2.0);
  for (const std::string cell : {"+-1", "++1", "-+1", "--1"}) {
    const std::string file = Write("sign.csv", RefusalCsv(cell));
    EXPECT_TRUE(
        Has(LoadError(Options(file)), file + ":3, column 'x1': '" + cell + "' is not a number"))
        << cell;
  }
  const std::string big = Write("big.csv", RefusalCsv("1e400"));
  EXPECT_TRUE(Has(LoadError(Options(big)), "'1e400' is outside the range of a double"));
}

TEST_F(SupervisedRefusalTest, MagnitudesWhoseSquaresOverflowAreRefused) {
  const std::string file = Write("huge.csv", RefusalCsv("1e200"));
  EXPECT_TRUE(Has(LoadError(Options(file)), file + ":3, column 'x1': 1e+200 is beyond +-1e100"));
  CsvDataOptions o = Options(Write("limit.csv", RefusalCsv("1e100")));
  EXPECT_EQ(LoadError(o), "");  // the bound itself is allowed
  // A descriptor column of the data file, and of a descriptor file.
  const std::string descriptor = Write(
      "descriptor.csv", "task,x1,m,y\na,1,1e300,0\na,2,1e300,1\nb,1,2,1\nb,2,2,0\n");
  EXPECT_TRUE(Has(LoadError(Options(descriptor)), descriptor + ":2, column 'm': 1e+300"));
  o = Options(Write("plain.csv", RefusalCsv()));
  o.descriptor_file = Write("tasks.csv", "task,t\na,1e300\nb,1\n");
  o.descriptor_columns = {"t"};
  EXPECT_TRUE(Has(LoadError(o), o.descriptor_file + ": task 'a', column 't': 1e+300 is beyond"));
  // A target too.
  const std::string target =
      Write("target.csv", "task,x1,m,y\na,1,1,1e300\na,2,1,1\nb,1,2,3\nb,2,2,4\n");
  o = Options(target);
  o.problem = Problem::kRegression;
  EXPECT_TRUE(Has(LoadError(o), target + ":2, column 'y'"));
}

TEST(SupervisedMessages, BomControlCharactersAndLongValuesAreShownAsEscapesAndCut) {
  EXPECT_EQ(Printable("\xef\xbb\xbftask"), "\\ufefftask");
  EXPECT_EQ(Printable("a\x01\x1b[31m"), "a\\x01\\x1b[31m");
  EXPECT_EQ(Printable("caf\xc3\xa9"), "caf\xc3\xa9");  // printable UTF-8 as it is
  const std::string huge(5'000'000, '9');
  const std::string cut = PrintableCut(huge + "x");
  EXPECT_LT(cut.size(), 120u);
  EXPECT_TRUE(Has(cut, "... (5000001 bytes)"));
  EXPECT_EQ(PrintableCut("short"), "short");
  // A cut never splits a UTF-8 sequence.
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
  EXPECT_EQ(InvalidUtf8At(PrintableCut(accents)), std::string::npos);
}

TEST_F(SupervisedRefusalTest, CarriageReturnsAloneAreRefusedAndCrlfIsALineBreak) {
  std::string cr = RefusalCsv(), crlf = RefusalCsv();
  for (char& c : cr)
    if (c == '\n') c = '\r';
  std::string with_crlf;
  for (char c : crlf) with_crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::string file = Write("cr.csv", cr);
  EXPECT_TRUE(Has(LoadError(Options(file)), file + ":1: a line ends in a carriage return alone"));
  EXPECT_EQ(LoadCsvData(Options(Write("crlf.csv", with_crlf))).tasks.size(), 2u);
}

TEST_F(SupervisedRefusalTest, AHeaderWithAByteOrderMarkSaysSo) {
  const std::string file = Write("bom.csv", "\xef\xbb\xbf" + RefusalCsv());
  const std::string error = LoadError(Options(file));
  EXPECT_TRUE(Has(error, "the file starts with a UTF-8 byte-order mark")) << error;
  EXPECT_TRUE(Has(error, "its columns: \\ufefftask, x1, m, y")) << error;
}

// SplitTrainCount, the per-task check's count, is what SplitTrial draws.
TEST(SupervisedSplitCheck, TrainCountsAgreeWithSplitTrial) {
  Rng rng(7);
  for (int round = 0; round < 40; ++round) {
    SupervisedConfig c;
    c.split.samples =
        round < 4 ? std::vector<double>{0.0, 1.0, 0.999, 0.001}[round] : rng.Uniform();
    SupervisedData data;
    data.problem = round % 2 ? Problem::kClassification : Problem::kRegression;
    for (int t = 0; t < 4; ++t) {
      SupervisedTask task;
      task.name = std::to_string(t);
      const int n = 1 + static_cast<int>(rng.UniformInt(12));
      task.x = Eigen::MatrixXd::Ones(n, 2);
      task.y.resize(n);
      for (int i = 0; i < n; ++i) task.y(i) = rng.Uniform() < 0.3 ? 1.0 : 0.0;
      task.descriptor = Eigen::VectorXd::Ones(1);
      data.tasks.push_back(task);
    }
    const TrialSplit split = SplitTrial(c, data, round);
    for (std::size_t t = 0; t < data.tasks.size(); ++t) {
      const Eigen::VectorXd& y = data.tasks[t].y;
      int expected = 0;
      if (data.problem == Problem::kRegression) {
        expected = SplitTrainCount(c.split.samples, static_cast<int>(y.size()));
      } else {
        const int ones = static_cast<int>(y.sum());
        const int zeros = static_cast<int>(y.size()) - ones;
        expected = (ones ? SplitTrainCount(c.split.samples, ones) : 0) +
                   (zeros ? SplitTrainCount(c.split.samples, zeros) : 0);
      }
      EXPECT_EQ(static_cast<int>(split.train_rows[t].size()), expected) << round << " " << t;
      EXPECT_EQ(split.train_rows[t].size() + split.eval_rows[t].size(),
                static_cast<std::size_t>(y.size()));
    }
  }
}

// The errors of ValidateSupervisedData on `data`.
std::vector<std::string> DataErrors(const SupervisedConfig& c, const SupervisedData& data) {
  config::Context ctx("c.yaml");
  ValidateSupervisedData(c, data, 0, ctx);
  try {
    ctx.ThrowIfErrors();
  } catch (const config::ConfigError& e) {
    return e.errors();
  }
  return {};
}

SupervisedData TwoTasks(Problem problem, const std::vector<double>& y_b) {
  SupervisedData data;
  data.problem = problem;
  data.source = "d.csv";
  for (const std::string name : {"a", "b"}) {
    SupervisedTask t;
    t.name = name;
    if (name == "a") {
      t.y.resize(10);
      for (int i = 0; i < 10; ++i) t.y(i) = problem == Problem::kClassification ? i % 2 : 0.1 * i;
    } else {
      t.y = Eigen::Map<const Eigen::VectorXd>(y_b.data(), static_cast<Eigen::Index>(y_b.size()));
    }
    t.x = Eigen::MatrixXd::Ones(t.y.size(), 2);
    t.descriptor = Eigen::VectorXd::Ones(1);
    data.tasks.push_back(t);
  }
  return data;
}

TEST(SupervisedSplitCheck, EvaluationPartsWithoutBothClassesOrAVarianceAreRefused) {
  SupervisedConfig c;
  c.data.source = DataSource::kCsv;
  c.data.csv.task = "field";
  EXPECT_TRUE(DataErrors(c, TwoTasks(Problem::kClassification, {0, 0, 1, 1})).empty());
  // One positive: it trains, none is left to evaluate.
  const auto one = DataErrors(c, TwoTasks(Problem::kClassification, {0, 0, 0, 1}));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(Has(one[0], "d.csv: task field = 'b' has 1 sample of class 1 (of 4)")) << one[0];
  // A constant target, and split.samples leaving one sample to evaluate.
  const auto constant = DataErrors(c, TwoTasks(Problem::kRegression, {2, 2, 2, 2}));
  ASSERT_EQ(constant.size(), 1u);
  EXPECT_TRUE(Has(constant[0], "has a constant target")) << constant[0];
  EXPECT_TRUE(DataErrors(c, TwoTasks(Problem::kRegression, {1, 2, 3, 4})).empty());
  c.split.samples = 0.999;
  const auto split = DataErrors(c, TwoTasks(Problem::kRegression, {1, 2, 3, 4}));
  ASSERT_EQ(split.size(), 1u);
  EXPECT_TRUE(Has(split[0], "split.samples = 0.999 leaves 1 to evaluate")) << split[0];
  c.split.samples = 0.5;
  const auto two = DataErrors(c, TwoTasks(Problem::kRegression, {1, 2}));
  ASSERT_EQ(two.size(), 1u);
  EXPECT_TRUE(Has(two[0], "raise data.csv.min_samples")) << two[0];
}

// The errors of ValidateSupervisedSizes with `limit` bytes of memory.
std::vector<std::string> SizeErrors(const SupervisedConfig& c, std::uint64_t limit) {
  config::Context ctx("c.yaml");
  ValidateSupervisedSizes(c, limit, ctx);
  try {
    ctx.ThrowIfErrors();
  } catch (const config::ConfigError& e) {
    return e.errors();
  }
  return {};
}

TEST(SupervisedResources, TheBasisSizeIsLimitedToFourTimesTheModelDimension) {
  SupervisedConfig c;  // synthetic: 10 features and the intercept, d + 1 = 11
  c.method_options.tadell.k = 44;
  EXPECT_TRUE(SizeErrors(c, 0).empty());
  c.method_options.tadell.k = 45;
  const auto errors = SizeErrors(c, 0);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Has(errors[0], "'tadell.k' = 45 exceeds the limit 4 (d + 1) = 44")) << errors[0];
  c.method_options.tadell.k = 4;
  c.tune.k = {2, 100000};
  EXPECT_TRUE(Has(SizeErrors(c, 0).at(0), "'tune.k' entry 1e+05 exceeds the limit"))
      << SizeErrors(c, 0).at(0);
}

TEST(SupervisedResources, AnEstimateAboveTheMachineIsRefusedAtTheKeyOfItsLargestPart) {
  constexpr std::uint64_t kGib = std::uint64_t{1} << 30;
  SupervisedConfig c;
  // The defaults (and the shipped configs) fit in far less than a GiB.
  EXPECT_LT(EstimateSupervisedMemory(c, ConfigShape(c, 0, 0)).bytes, 0.1 * kGib);
  EXPECT_TRUE(SizeErrors(c, kGib).empty());
  const auto refused = [&](const SupervisedConfig& big) {
    const auto e = SizeErrors(big, 16 * kGib);
    return e.empty() ? std::string() : e[0];
  };
  SupervisedConfig passes = c;
  passes.passes = 30'000'000;
  EXPECT_TRUE(Has(refused(passes), "c.yaml: 'passes': the run would need about"))
      << refused(passes);
  SupervisedConfig trials = c;
  trials.trials = INT_MAX;
  EXPECT_TRUE(Has(refused(trials), "'trials'"));
  SupervisedConfig tasks = c;
  tasks.data.synthetic.tasks = 100'000'000;
  EXPECT_TRUE(Has(refused(tasks), "'data.synthetic.tasks'")) << refused(tasks);
  SupervisedConfig features = c;
  features.data.synthetic.features = 1'000'000;
  EXPECT_TRUE(Has(refused(features), "'data.synthetic.features'")) << refused(features);
  // The estimate grows with what it counts.
  passes.passes = 1000;
  EXPECT_GT(EstimateSupervisedMemory(passes, ConfigShape(passes, 0, 0)).bytes,
            EstimateSupervisedMemory(c, ConfigShape(c, 0, 0)).bytes);
}

TEST(SupervisedResources, SyntheticSizesAreCheckedProductsNotOverflows) {
  SyntheticOptions o;
  std::string error;
  EXPECT_TRUE(o.IsValid("data.synthetic", &error)) << error;
  o.features = INT_MAX;  // features + 1 does not fit an int
  EXPECT_FALSE(o.IsValid("data.synthetic", &error));
  EXPECT_TRUE(Has(error, "'data.synthetic.features' is too large")) << error;
  o = SyntheticOptions();
  o.tasks = INT_MAX;
  o.samples = INT_MAX / 16;
  EXPECT_FALSE(o.IsValid("data.synthetic", &error));
  EXPECT_TRUE(Has(error, "'data.synthetic.tasks' is too large")) << error;
}

}  // namespace
}  // namespace tadell
