// The plan of a sweep (runs/sweep.h): its axes, read from command-line
// arguments (`key=v1,v2`, `k1,k2=...`) and grid files, and its points, the
// product of the axes. Pure parsing: nothing here reads a config or a
// directory.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/enum_names.h"

namespace tadell {

// Who made a sweep directory (sweep.json's "kind"): `tadell sweep` or
// `tadell tune` (a sweep with a score, runs/tune.h); each continues only its
// own.
enum class SweepKind { kSweep, kTune };
template <>
struct EnumNames<SweepKind> {
  static constexpr NameTable<SweepKind, 2> kNames = {{
      {SweepKind::kSweep, "sweep"},
      {SweepKind::kTune, "tune"},
  }};
};

// One dimension of the grid: the config keys it sets (several keys are set
// together, e.g. tadell.k and pg_ella.k) and the values it takes, each a
// YAML text as in an override.
struct SweepAxis {
  std::string name;  // its column in sweep.csv and its part of a point's label
  std::vector<std::string> keys;
  std::vector<std::string> values;
  // A variants axis (a grid file's `variants:`): value i is a name and sets
  // the overrides variant_overrides[i] ("key=value" each); `keys` is then
  // every key some variant sets.
  std::vector<std::vector<std::string>> variant_overrides;
};

struct SweepPoint {
  std::size_t index = 0;               // position in grid order
  std::string label;                   // directory-safe name, e.g. "pg.sigma=0.5,trials=2"
  std::vector<std::string> values;     // one per axis
  std::vector<std::string> overrides;  // the plan's fixed overrides, then key=value per axis key
};

struct SweepPlan {
  std::vector<std::string> fixed;  // overrides every point gets, in order
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;  // the product of the axes, the first outermost
};

// The values of a sweep argument's right-hand side: split at each `|` if it
// holds one outside brackets, braces and quotes, else at each such `,`;
// each value trimmed. "0.1,1" -> {"0.1", "1"}; "[0,0,30,6]|[0,0,10,2]" ->
// two lists; "[1,2]" -> one. Throws InputError for an empty value or
// unbalanced brackets.
std::vector<std::string> SplitSweepValues(const std::string& text);

// `key=v1,v2,...` or `key1,key2=v1,v2` (keys set together) as an axis; one
// value makes an axis of one value (a fixed override). Throws InputError
// naming the argument.
SweepAxis ParseSweepArgument(const std::string& text);

// A grid file: a YAML mapping of `key: [values to try]` (or `key1,key2:`),
// in order; a value that is not a list is an error naming its line. The
// key `variants` is a mapping of names to mappings of `key: value`: one
// axis, named `variant`, whose points set those keys (an ablation: the
// named combinations rather than a product). Throws config::ConfigError /
// InputError.
std::vector<SweepAxis> ReadSweepFile(const std::string& file);

// The plan of `fixed` overrides and `axes` (axes of one value become fixed
// overrides unless `keep_single_axes`): every combination, the first axis
// outermost. Throws InputError when an axis's key is set by anything else.
SweepPlan MakeSweepPlan(std::vector<std::string> fixed, const std::vector<SweepAxis>& axes,
                        bool keep_single_axes = false);

// The plan of command-line arguments (key=value, single values fixed, more
// values an axis) and an optional grid file's axes after them.
SweepPlan PlanFromArguments(const std::vector<std::string>& args, const std::string& grid_file);

}  // namespace tadell
