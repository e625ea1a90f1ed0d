// Closed sets of choices as enums (Ceres' TerminationType, OpenSpiel's
// GameType::Dynamics): each enum's names are declared once, beside the enum,
// and whatever reads or writes the choice as text (the YAML config through
// config::Choice, meta.json, sweep.json, model files, messages) goes
// through them, so no code compares the text again once it is parsed.
//
//   enum class HessianForm { kFull, kDiagonal };
//   template <>
//   struct EnumNames<HessianForm> {
//     static constexpr NameTable<HessianForm, 2> kNames = {{
//         {HessianForm::kFull, "full"},
//         {HessianForm::kDiagonal, "diagonal"},
//     }};
//   };
//
// kNames lists every value of the enum once, in the order in which messages
// list the names (the allowed values of a config key).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/check.h"

namespace tadell {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, const char*>, N>;

// Specialised, with a kNames table, for every named enum.
template <class E>
struct EnumNames;

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::kNames;
};

// The name of `value`; a value missing from the table is a bug.
template <NamedEnum E>
std::string ToString(E value) {
  for (const auto& [v, name] : EnumNames<E>::kNames)
    if (v == value) return name;
  internal::CheckFailed(__FILE__, __LINE__,
                        "enum value " + std::to_string(static_cast<long long>(value)) +
                            " has no name in its EnumNames table");
}

// The value named `name`, or nullopt if no value has that name.
template <NamedEnum E>
std::optional<E> ParseEnum(std::string_view name) {
  for (const auto& [v, n] : EnumNames<E>::kNames)
    if (name == n) return v;
  return std::nullopt;
}

// Every name, in the table's order.
template <NamedEnum E>
std::vector<std::string> EnumNameList() {
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<E>::kNames) names.emplace_back(entry.second);
  return names;
}

}  // namespace tadell
