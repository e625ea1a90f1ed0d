// Name-keyed registries (OpenSpiel's game registry): every domain, base
// learner, method and experiment is registered under the name that appears
// in YAML; `tadell list` prints them and an unknown name is an error that
// lists the known ones.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "core/check.h"

namespace tadell {

template <class T>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string summary;
    T value;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void Add(std::string name, std::string summary, T value) {
    TADELL_CHECK_MSG(!Contains(name), kind_ << " '" << name << "' registered twice");
    entries_.push_back({std::move(name), std::move(summary), std::move(value)});
    std::sort(entries_.begin(), entries_.end(),
              [](const Entry& a, const Entry& b) { return a.name < b.name; });
  }

  bool Contains(const std::string& name) const { return Find(name) != nullptr; }

  // Throws InputError naming the known entries when `name` is unknown.
  const T& Get(const std::string& name) const {
    if (const Entry* e = Find(name)) return e->value;
    throw InputError("unknown " + kind_ + " '" + name + "'; known: " + JoinedNames());
  }

  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& kind() const { return kind_; }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& e : entries_) names.push_back(e.name);
    return names;
  }

  std::string JoinedNames() const {
    std::string out;
    for (const auto& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }

 private:
  const Entry* Find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }

  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace tadell
