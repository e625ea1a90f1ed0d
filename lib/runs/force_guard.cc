// --force refusals (runs/run_dir.h, RefuseForceOn): the directories that
// --force may not move aside however it is asked.
#include <filesystem>
#include <string>
#include <vector>

#include "core/check.h"
#include "runs/run_dir.h"

namespace tadell {

namespace fs = std::filesystem;

namespace {

// `p` is `root` or below it (both absolute and normalised).
bool WithinDir(const fs::path& p, const fs::path& root) {
  const std::string a = p.string(), r = root.string();
  if (r == "/") return true;
  return a == r || (a.size() > r.size() && a.compare(0, r.size(), r) == 0 && a[r.size()] == '/');
}

// `path` absolute and normalised, symbolic links resolved where it exists.
fs::path Resolved(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  std::string s = p.string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace

void RefuseForceOn(const fs::path& dir, const std::string& d,
                   const std::vector<std::string>& inputs) {
  const fs::path target = Resolved(dir);
  std::error_code ec;
  const fs::path cwd = Resolved(fs::current_path(ec));
  const std::string no = "--force " + d + ": ";
  const std::string why = "; --force moves a run's directory aside, give another --out";
  if (WithinDir(cwd, target))
    throw InputError(no +
                     (cwd == target ? "it is the working directory"
                                    : "it holds the working directory " + cwd.string()) +
                     why);
  if (fs::exists(target / ".git", ec))
    throw InputError(no + "it holds .git (a source checkout?)" + why);
  for (const std::string& f : inputs)
    if (!f.empty() && WithinDir(Resolved(f), target))
      throw InputError(no + "it holds " + f + ", which this run reads" + why);
}

}  // namespace tadell
