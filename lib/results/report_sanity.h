// The sanity section of `tadell report`: a family that checks its models
// against a reference that learned nothing (the supervised family: every
// zero-shot method against the constant model) writes summary.json's
// `sanity` = {reference, rule, methods: {m: {difference, sign_flip_p,
// worse}}, failed: [m...]}; the report prints it as summary.json has it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace tadell {

// Appends the sanity section of one run's summary (nothing when it has
// none). `label` names the run when several are reported ("" = one run).
void AppendSanity(std::string& out, const nlohmann::json& summary, const std::string& label,
                  bool markdown);

}  // namespace tadell
