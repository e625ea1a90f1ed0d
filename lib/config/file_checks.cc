// What the loader checks before and beside parsing (config/loader.h): the
// text of a config file (ReadConfigText), bounded in size before anything
// parses it and with line endings a YAML reader sees, and a run's name
// (RunNameProblem).
#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "config/loader.h"
#include "core/text.h"

namespace tadell::config {

std::string ReadConfigText(const std::string& file, std::string* problem, YAML::Mark* mark) {
  *problem = "";
  *mark = YAML::Mark::null_mark();
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *problem = "cannot open config file";
    return "";
  }
  // The size is checked before anything is parsed: a YAML parser takes far
  // more memory than its input (a 4 MB list took over 1 GB).
  std::string text;
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxConfigBytes) {
      *problem = "more than " + std::to_string(kMaxConfigBytes >> 20) +
                 " MiB, larger than any config: is this the right file?";
      return "";
    }
  }
  // A carriage return not followed by a newline: YAML readers do not agree
  // that it breaks a line (yaml-cpp does not), so a file with CR-only
  // (classic Mac) line endings would read as one line, a comment if it
  // starts with one.
  for (std::size_t i = text.find('\r'); i != std::string::npos; i = text.find('\r', i + 1)) {
    if (i + 1 < text.size() && text[i + 1] == '\n') continue;
    const std::size_t line_start = text.rfind('\n', i);
    mark->line =
        static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(i), '\n'));
    mark->column = static_cast<int>(line_start == std::string::npos ? i : i - line_start - 1);
    *problem =
        "a line ends in a carriage return alone (CR-only line endings), which is not read "
        "as a line break; convert the file to LF line endings";
    return "";
  }
  return text;
}

std::string RunNameProblem(const std::string& name) {
  constexpr std::size_t kMaxNameBytes = 255;  // NAME_MAX of Linux file systems
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is not a directory name";
  if (name.find('/') != std::string::npos) return "contains '/'";
  if (HasControlCharacter(name)) return "contains a control character";
  if (name.size() > kMaxNameBytes)
    return "is " + std::to_string(name.size()) + " bytes long, more than " +
           std::to_string(kMaxNameBytes);
  return "";
}

}  // namespace tadell::config
