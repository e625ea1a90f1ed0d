#include "runs/units.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include "core/files.h"
#include "core/version.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string ConfigHash(const std::string& yaml) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : yaml) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string ConfigHash(const RunConfig& config) { return ConfigHash(config.ResolvedYaml()); }

namespace {

bool Listed(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The first scalar below `v` (at `path`, under object key `key`) that is
// not a number and not allowed there; "" when there is none.
std::string NonNumberAt(const json& v, const std::string& path, const std::string& key,
                        bool in_null_key, const std::vector<std::string>& text_keys,
                        const std::vector<std::string>& null_keys) {
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) {
      std::string p = NonNumberAt(x, path + "." + k, k, in_null_key || Listed(null_keys, k),
                                  text_keys, null_keys);
      if (!p.empty()) return p;
    }
    return "";
  }
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      std::string p = NonNumberAt(v[i], path + "[" + std::to_string(i) + "]", key, in_null_key,
                                  text_keys, null_keys);
      if (!p.empty()) return p;
    }
    return "";
  }
  if (v.is_number()) return "";
  if (v.is_null() && in_null_key) return "";
  if ((v.is_string() || v.is_boolean()) && Listed(text_keys, key)) return "";
  std::string shown = v.dump();
  if (shown.size() > 40) shown = shown.substr(0, 37) + "...";
  return path + " is " + shown + ", where a number belongs";
}

}  // namespace

std::string ModelNumbersProblem(const json& models, const std::vector<std::string>& text_keys,
                                const std::vector<std::string>& null_keys) {
  return NonNumberAt(models, "models", "", false, text_keys, null_keys);
}

fs::path UnitPath(const fs::path& dir, int unit) {
  return dir / "units" / ("trial" + std::to_string(unit) + ".json");
}

namespace {

// The `format` field of a unit file: names the kind of file, not only its
// version, so that another program's JSON is told apart from an old unit.
constexpr const char* kUnitFormatPrefix = "tadell-unit-";

std::string UnitFormatName() { return kUnitFormatPrefix + std::to_string(kUnitFormat); }

// A JSON value for a message, cut short: a foreign file may hold anything.
std::string Brief(const json& v) {
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// Why `j`, read from the file of unit `unit`, cannot be reused by a run of
// `config_hash`; "" when it can. Checks the whole envelope before the
// result is read, field by field, so the message says what differs.
std::string UnitProblem(const json& j, int unit, const std::string& config_hash) {
  if (!j.is_object())
    return std::string("not a unit file (a JSON ") + j.type_name() + ", not an object)";
  const auto format = j.find("format");
  if (format == j.end()) return "not a unit file (no 'format')";
  if (*format != UnitFormatName()) {
    // Formats 1 and 2 wrote the bare number.
    const bool older_unit =
        format->is_number_integer() ||
        (format->is_string() && format->get<std::string>().starts_with(kUnitFormatPrefix));
    if (older_unit)
      return "a unit of another format (" + Brief(*format) + "; this version reads \"" +
             UnitFormatName() + "\")";
    return "not a unit file (format " + Brief(*format) + ")";
  }
  // Only the version that wrote a unit is known to give its numbers (0.2.0
  // changed every number, 0.2.1 the runtime study's seconds): reuse is
  // limited to the same version.
  const auto version = j.find("tadell_version");
  if (version == j.end() || !version->is_string()) return "not a unit file (no 'tadell_version')";
  if (version->get<std::string>() != Version())
    return "written by tadell " + Brief(*version) + ", not by this version (" + Version() + ")";
  const auto hash = j.find("config_hash");
  if (hash == j.end() || !hash->is_string()) return "not a unit file (no 'config_hash')";
  if (hash->get<std::string>() != config_hash)
    return "belongs to another config (the unit's hash " + hash->get<std::string>() +
           ", this run's " + config_hash + ")";
  const auto index = j.find("unit");
  if (index == j.end() || !index->is_number_integer() || index->get<std::int64_t>() != unit)
    return "holds unit " + (index == j.end() ? std::string("?") : Brief(*index)) + ", not unit " +
           std::to_string(unit) + " as its name says (a copied or renamed file?)";
  const auto result = j.find("result");
  if (result == j.end() || !result->is_object()) return "not a unit file (no 'result')";
  return "";
}

}  // namespace

void WriteUnit(const fs::path& dir, int unit, const json& body, const std::string& config_hash) {
  fs::create_directories(dir / "units");
  const json j = {{"format", UnitFormatName()},
                  {"tadell_version", Version()},
                  {"config_hash", config_hash},
                  {"unit", unit},
                  {"result", body}};
  // dump(-1): compact; nlohmann writes each double as a text that reads back exactly.
  WriteFileAtomic(UnitPath(dir, unit),
                  j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n");
}

std::optional<json> ReadUnit(const fs::path& dir, int unit, const std::string& config_hash,
                             const RunConfig& config, std::string* mismatch) {
  const fs::path path = UnitPath(dir, unit);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  // Never throws: whatever the file holds, the caller recomputes the unit
  // (resume) or names the file (merge); `mismatch` says why.
  auto reject = [&](const std::string& why) -> std::optional<json> {
    if (mismatch) *mismatch = path.string() + ": " + why;
    return std::nullopt;
  };
  if (!fs::is_regular_file(path, ec)) return reject("not a unit file (not a regular file)");
  json j;
  try {
    j = json::parse(ReadFile(path));
  } catch (const json::exception& e) {
    // Cannot happen for files this program wrote (they are renamed into
    // place complete); someone else's file is reported, never reused.
    return reject(std::string("not a unit file (not valid JSON: ") + e.what() + ")");
  } catch (const std::exception& e) {
    return reject(e.what());
  }
  if (const std::string why = UnitProblem(j, unit, config_hash); !why.empty()) return reject(why);
  try {
    config.CheckUnit(j.at("result"), unit);
  } catch (const std::exception& e) {
    return reject(e.what());
  }
  return std::move(j.at("result"));
}

}  // namespace tadell
