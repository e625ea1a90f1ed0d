#include "results/report_sanity.h"

#include "core/format.h"

namespace tadell {

void AppendSanity(std::string& out, const nlohmann::json& summary, const std::string& label,
                  bool markdown) {
  if (!summary.contains("sanity") || !summary["sanity"].is_object()) return;
  const nlohmann::json& s = summary["sanity"];
  if (!s.contains("methods") || !s["methods"].is_object()) return;
  const std::string reference = s.value("reference", std::string("the reference"));
  out += markdown ? "\n### Sanity" : "\n  sanity";
  out += (label.empty() ? std::string() : " of " + label) + ": zero-shot against the " +
         reference + " model" + (markdown ? "\n\n" : "\n");
  for (const auto& [method, m] : s["methods"].items()) {
    if (!m.is_object() || !m.contains("difference") || !m["difference"].is_number()) continue;
    const double p = m.contains("sign_flip_p") && m["sign_flip_p"].is_number()
                         ? m["sign_flip_p"].get<double>()
                         : 1.0;
    const bool worse = m.value("worse", false);
    out += (markdown ? "- " : "    ") + method + " − " + reference + ": " +
           FormatFixed(m["difference"].get<double>(), 4) + " (sign-flip p " + FormatFixed(p, 3) +
           ")" + (worse ? ": FAILS, worse than a model that ignores the features" : ": ok") +
           "\n";
  }
}

}  // namespace tadell
