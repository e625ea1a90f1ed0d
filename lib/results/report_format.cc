// `tadell report --format`.
#include "core/check.h"
#include "results/report.h"

namespace tadell {

ReportFormat ParseReportFormat(const std::string& name) {
  if (name == "text") return ReportFormat::kText;
  if (name == "markdown") return ReportFormat::kMarkdown;
  if (name == "json") return ReportFormat::kJson;
  throw InputError("--format '" + name + "': expected text, markdown or json");
}

}  // namespace tadell
