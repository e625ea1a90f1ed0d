#include "experiment/units.h"

#include <cstdio>
#include <type_traits>

#include "core/files.h"
#include "experiment/rows.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string ConfigHash(const ExperimentConfig& config) {
  const std::string yaml = ResolvedYaml(config);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : yaml) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

json TrialResultToJson(const TrialResult& r) {
  json tables = json::object();
  Tables::ForEach(r.tables, [&](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    tables[Row::kFile] = TableToJson(rows);
  });
  json models = json::array();
  for (const auto& [file, model] : r.models) models.push_back({{"file", file}, {"model", model}});
  return {{"trial", r.trial},
          {"tables", tables},
          {"coherence", r.coherence},
          {"models", models},
          {"timings", r.timings}};
}

TrialResult TrialResultFromJson(const json& j) {
  TrialResult r;
  r.trial = j.at("trial").get<int>();
  const json& tables = j.at("tables");
  Tables::ForEach(r.tables, [&](auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    rows = TableFromJson<Row>(tables.at(Row::kFile));
  });
  r.coherence = j.at("coherence");
  for (const auto& m : j.at("models"))
    r.models.emplace_back(m.at("file").get<std::string>(), m.at("model"));
  r.timings = j.at("timings");
  return r;
}

fs::path UnitPath(const fs::path& dir, int unit) {
  return dir / "units" / ("trial" + std::to_string(unit) + ".json");
}

void WriteUnit(const fs::path& dir, const TrialResult& result, const std::string& config_hash) {
  fs::create_directories(dir / "units");
  const json j = {{"format", kUnitFormat},
                  {"config_hash", config_hash},
                  {"unit", result.trial},
                  {"result", TrialResultToJson(result)}};
  // dump(-1): compact; nlohmann writes each double as a text that reads back exactly.
  WriteFileAtomic(UnitPath(dir, result.trial), j.dump() + "\n");
}

std::optional<TrialResult> ReadUnit(const fs::path& dir, int unit, const std::string& config_hash,
                                    std::string* mismatch) {
  const fs::path path = UnitPath(dir, unit);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  json j;
  try {
    j = json::parse(ReadFile(path));
  } catch (const json::exception& e) {
    // Cannot happen for files this program wrote (they are renamed into
    // place complete); someone else's file is reported, never reused.
    if (mismatch) *mismatch = path.string() + " is not a unit file: " + e.what();
    return std::nullopt;
  }
  if (j.value("format", 0) != kUnitFormat || j.value("config_hash", "") != config_hash ||
      j.value("unit", -1) != unit) {
    if (mismatch)
      *mismatch = path.string() + " belongs to another config (hash " +
                  j.value("config_hash", "?") + ", this run " + config_hash + ")";
    return std::nullopt;
  }
  try {
    return TrialResultFromJson(j.at("result"));
  } catch (const std::exception& e) {
    if (mismatch) *mismatch = path.string() + " is not a unit of this version: " + e.what();
    return std::nullopt;
  }
}

}  // namespace tadell
