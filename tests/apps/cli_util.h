// Helpers of the end-to-end tests that run the `tadell` binary: scratch
// directories, running the binary with captured output, and comparing the
// result files of two runs byte for byte.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"

namespace tadell::testing_cli {

namespace fs = std::filesystem;

inline const std::string kSmoke = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in:\n" << text;
}

// A directory unique to this process and call, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& label) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("tadell_cli_" + label + "_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  out += '\'';
  return out;
}

struct Result {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out;
  std::string err;
};

// Runs `tadell <args>` with stdout and stderr captured in `scratch`.
inline Result Tadell(const std::vector<std::string>& args, const fs::path& scratch) {
  static std::atomic<int> counter{0};
  const std::string id = std::to_string(counter++);
  const fs::path out = scratch / ("stdout." + id), err = scratch / ("stderr." + id);
  std::string cmd = Quote(TADELL_BINARY);
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on " " + string.
  for (const auto& a : args) {
    cmd += ' ';
    cmd += Quote(a);
  }
  cmd += " >";
  cmd += Quote(out.string());
  cmd += " 2>";
  cmd += Quote(err.string());
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = ReadFile(out);
  r.err = ReadFile(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

inline std::string Write(const fs::path& path, const std::string& content) {
  std::ofstream(path) << content;
  return path.string();
}

inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> Fields(const std::string& csv_line) {
  std::vector<std::string> fields;
  std::istringstream in(csv_line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

// "YYYY-MM-DDTHH:MM:SSZ". Checked by hand: std::regex trips a false
// -Wmaybe-uninitialized of GCC 12 in the sanitizer build.
inline bool IsIsoUtc(const std::string& t) {
  const std::string pattern = "dddd-dd-ddTdd:dd:ddZ";
  if (t.size() != pattern.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool ok = pattern[i] == 'd' ? std::isdigit(static_cast<unsigned char>(t[i])) != 0
                                      : t[i] == pattern[i];
    if (!ok) return false;
  }
  return true;
}

// meta.json records wall times, threads and how the run was done, so it
// differs between runs by design (docs/results.md); runtime.csv's seconds
// columns are wall times (only its first three columns are compared). The
// units/ and shards/ directories are a run's intermediate state, not results.
const std::set<std::string> kTimingFiles = {"meta.json"};

// runtime.csv without its wall-time columns (method,n_tasks,trial,...).
inline std::string WithoutSeconds(const std::string& csv) {
  std::string out;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string f;
    for (int i = 0; i < 3 && std::getline(fields, f, ','); ++i) out += (i ? "," : "") + f;
    out += "\n";
  }
  return out;
}

// Every regular result file under `dir` (by path relative to it) with its
// content, except the timing files and intermediate state.
inline std::map<std::string, std::string> ResultFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (!e.is_regular_file() || kTimingFiles.count(rel) || rel.rfind("units/", 0) == 0 ||
        rel.rfind("shards/", 0) == 0 || rel.rfind("slurm/", 0) == 0)
      continue;
    files[rel] = rel == "runtime.csv" ? WithoutSeconds(ReadFile(e.path())) : ReadFile(e.path());
  }
  return files;
}

// Byte-for-byte equality of two runs' files, naming the first that differs.
inline ::testing::AssertionResult SameResults(const fs::path& a, const fs::path& b) {
  const auto fa = ResultFiles(a), fb = ResultFiles(b);
  for (const auto& [name, content] : fa) {
    const auto it = fb.find(name);
    if (it == fb.end()) return ::testing::AssertionFailure() << name << " only in " << a;
    if (it->second != content)
      return ::testing::AssertionFailure() << name << " differs between " << a << " and " << b;
  }
  for (const auto& [name, content] : fb)
    if (!fa.count(name)) return ::testing::AssertionFailure() << name << " only in " << b;
  return ::testing::AssertionSuccess() << fa.size() << " files identical";
}

}  // namespace tadell::testing_cli
