// The domain registry: one line per domain.
#include "core/check.h"
#include "domains/bicycle.h"
#include "domains/cartpole.h"
#include "domains/domain_impl.h"
#include "domains/quadrotor.h"
#include "domains/sm.h"

namespace tadell {

const DomainRegistry& Domains() {
  static const DomainRegistry registry = [] {
    DomainRegistry r("domain");
    auto add = [&r](std::shared_ptr<const Domain> d) {
      std::string name = d->spec().name;
      std::string summary = d->spec().summary;
      r.Add(std::move(name), std::move(summary), std::move(d));
    };
    add(std::make_shared<DomainImpl<SpringMassDamper>>());
    add(std::make_shared<DomainImpl<CartPole>>());
    add(std::make_shared<DomainImpl<Bicycle>>());
    add(std::make_shared<DomainImpl<Quadrotor>>());
    return r;
  }();
  return registry;
}

Task SampleTask(const DomainSpec& spec, const std::vector<Interval>& start_box, Rng& rng) {
  TADELL_CHECK_EQ(static_cast<int>(start_box.size()), spec.state_dim());
  Task t;
  for (const auto& p : spec.params) t.params.push_back(rng.Uniform(p.lo, p.hi));
  t.x0.resize(spec.state_dim());
  for (int i = 0; i < spec.state_dim(); ++i)
    t.x0[i] = rng.Uniform(start_box[i].lo, start_box[i].hi);
  return t;
}

std::vector<double> ParamsFromNamed(const DomainSpec& spec,
                                    const std::vector<std::pair<std::string, double>>& named) {
  std::vector<double> values(spec.params.size(), 0.0);
  std::vector<bool> seen(spec.params.size(), false);
  std::string known;
  for (const auto& p : spec.params) known += (known.empty() ? "" : ", ") + p.name;
  for (const auto& [name, value] : named) {
    std::size_t i = 0;
    while (i < spec.params.size() && spec.params[i].name != name) ++i;
    if (i == spec.params.size())
      throw InputError("domain '" + spec.name + "' has no task parameter '" + name +
                       "'; its parameters are: " + known);
    if (seen[i]) throw InputError("task parameter '" + name + "' given twice");
    values[i] = value;
    seen[i] = true;
  }
  std::string missing;
  for (std::size_t i = 0; i < spec.params.size(); ++i)
    if (!seen[i]) missing += (missing.empty() ? "" : ", ") + spec.params[i].name;
  if (!missing.empty())
    throw InputError("missing task parameter(s) for domain '" + spec.name + "': " + missing +
                     " (all of: " + known + ")");
  return values;
}

}  // namespace tadell
