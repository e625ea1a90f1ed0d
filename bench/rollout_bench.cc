// Micro-benchmarks of the inner loops (docs/performance.md).
//
//   BM_Rollouts/<domain>/score:{0,1}  Domain::Rollouts, 20 episodes x 100 steps
//       (policy, noise, RK4, failure test and reward included); items = simulated
//       steps, so items_per_second is steps/s on one core. score:1 also
//       accumulates psi and the x x' sums (a learning batch), score:0 only the
//       rewards (an evaluation batch). It runs on the active rollout kernel
//       (core/kernel.h: the widest this CPU supports, or TADELL_KERNEL).
//   BM_Rollouts/<domain>/score:1/kernel:{sse2,avx2,avx512}  the same on each
//       kernel this CPU supports, with that kernel's lane width.
//   BM_Rollouts/<domain>/score:1/lanes:{1,2,4,8}  the same with W episodes in
//       lock step on the sse2 kernel; lanes:1 is the one-episode-at-a-time path.
//   BM_PlainLoop/<domain>  a plain loop written here: the same arithmetic
//       (DomainImpl's Rk4, failure test, reward and action, the same streams),
//       one episode after the other, no masks; it checks once that it
//       reproduces Rollouts' rewards to the bit.
//   BM_Enac/<domain>, BM_Reinforce/<domain>, BM_HessianGamma/<domain>
//       the estimator alone on one fixed 20-episode batch (items = batches).
//   BM_PgIteration/<domain>  PolicyGradient::Iterate: rollouts + eNAC + step.
//
// Every domain is run with the discrete-time LQR gain of its linearisation
// (the reference controller of docs/method.md, section 4.7, computed here), so the episodes run
// their full horizon instead of failing early: a failed episode skips its
// remaining steps and would flatter the steps/s figure. The counter fail_frac
// reports the fraction of episodes that failed anyway.
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include <Eigen/Dense>
#include <benchmark/benchmark.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/check.h"
#include "core/kernel.h"
#include "core/rng.h"
#include "domains/bicycle.h"
#include "domains/cartpole.h"
#include "domains/domain.h"
#include "domains/domain_impl.h"
#include "domains/quadrotor.h"
#include "domains/sm.h"
#include "pg/estimators.h"
#include "pg/policy_gradient.h"

namespace tadell {
namespace {

constexpr int kEpisodes = 20;  // the PG batch, docs/method.md, section 3.2 (`pg.trajectories`)
constexpr int kHorizon = 100;

// Policy noise per domain, as in the first reproduction's configs.
double Sigma(const std::string& domain) {
  static const std::map<std::string, double> sigma = {
      {"sm", 0.5}, {"cartpole", 1.0}, {"bicycle", 0.5}, {"quadrotor", 0.1}};
  const auto it = sigma.find(domain);
  return it == sigma.end() ? 0.5 : it->second;
}

// Discrete-time LQR for the zero-order-hold discretisation of (A, B) at step
// dt, state cost I and action cost c_u I, by Riccati iteration. Returns theta
// (action-major) for a = Theta x.
Eigen::VectorXd LqrTheta(const Domain& domain, const Task& task, double action_cost) {
  const Linearization lin = domain.Linearize(task);
  const int ds = static_cast<int>(lin.A.rows()), da = static_cast<int>(lin.B.cols());
  const double dt = domain.spec().dt;
  // ZOH: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]].
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ds + da, ds + da);
  m.topLeftCorner(ds, ds) = lin.A * dt;
  m.topRightCorner(ds, da) = lin.B * dt;
  const Eigen::MatrixXd e = m.exp();
  const Eigen::MatrixXd ad = e.topLeftCorner(ds, ds), bd = e.topRightCorner(ds, da);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(ds, ds);
  const Eigen::MatrixXd r = action_cost * Eigen::MatrixXd::Identity(da, da);
  Eigen::MatrixXd p = q, k;
  for (int it = 0; it < 100000; ++it) {
    k = (r + bd.transpose() * p * bd).ldlt().solve(bd.transpose() * p * ad);
    const Eigen::MatrixXd next = q + ad.transpose() * p * (ad - bd * k);
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = 0.5 * (next + next.transpose());
    if (change < 1e-10 * p.cwiseAbs().maxCoeff()) break;
  }
  Eigen::VectorXd theta(ds * da);  // a = -K x
  for (int j = 0; j < da; ++j)
    for (int i = 0; i < ds; ++i) theta[j * ds + i] = -k(j, i);
  return theta;
}

struct Setup {
  const Domain* domain;
  Task task;
  Eigen::VectorXd theta;
  RolloutOptions options;
};

Setup MakeSetup(const std::string& name, bool score) {
  Setup s{&GetDomain(name), {}, {}, {}};
  Rng task_rng(1);
  s.task = SampleTask(s.domain->spec(), s.domain->spec().start_box, task_rng);
  s.options.horizon = kHorizon;
  s.options.sigma = Sigma(name);
  s.options.accumulate_score = score;
  s.theta = LqrTheta(*s.domain, s.task, s.options.reward.action_cost);
  return s;
}

// lanes 0: Rollouts (the active kernel); lanes -1: RolloutsOnKernel(kernel);
// else RolloutsInLockStep(lanes).
void BM_Rollouts(benchmark::State& state, const std::string& name, bool score, int lanes,
                 Kernel kernel) {
  const Setup s = MakeSetup(name, score);
  Rng rng(2);
  RolloutBatch batch;
  long failures = 0;
  for (auto _ : state) {
    if (lanes == 0)
      s.domain->Rollouts(s.task, s.theta, s.options, kEpisodes, rng, &batch);
    else if (lanes < 0)
      s.domain->RolloutsOnKernel(s.task, s.theta, s.options, kEpisodes, rng, &batch, kernel);
    else
      s.domain->RolloutsInLockStep(s.task, s.theta, s.options, kEpisodes, rng, &batch, lanes);
    benchmark::DoNotOptimize(batch.reward_sum.data());
    failures += batch.failures;
  }
  const double episodes = static_cast<double>(state.iterations()) * kEpisodes;
  state.SetItemsProcessed(state.iterations() * kEpisodes * kHorizon);
  state.counters["fail_frac"] = failures / episodes;
}

// The plain loop: episode after episode, step after step, with the same
// arithmetic and streams as Rollouts (its one-episode path without the
// masks), accumulating the rewards and the score. Returns sum_e reward_sum.
template <class D>
double PlainRollouts(const Setup& s, Rng& rng, Eigen::VectorXd* reward_sum) {
  using Impl = DomainImpl<D>;
  using State = typename Impl::template StateOf<double>;
  using Action = typename Impl::template ActionOf<double>;
  constexpr int kS = D::kStateDim, kA = D::kActionDim;
  const typename D::Params p = D::FromVector(s.task.params);
  const typename Impl::Gain gain = Impl::ToGain(s.theta);
  const RolloutOptions& o = s.options;
  const double inv_var = 1.0 / (o.sigma * o.sigma);
  const std::uint64_t key = rng.NextU64();
  double total = 0;
  for (int e = 0; e < kEpisodes; ++e) {
    Rng er = Rng::ForStream(key, {static_cast<std::uint64_t>(e)});
    State x;
    for (int i = 0; i < kS; ++i) x[i] = s.task.x0[i] + o.start_noise * er.Normal();
    std::array<double, kA * kS> psi{};
    double sum = 0, disc = 0, discount = 1;
    for (int h = 0; h < o.horizon; ++h) {
      Action noise;
      for (int j = 0; j < kA; ++j) noise[j] = o.sigma * er.Normal();
      const Action a = Impl::template Act<double>(gain, x, noise);
      const State next = Impl::template Rk4<double>(p, x, a, D::kDt);
      const double w = discount * inv_var;
      for (int j = 0; j < kA; ++j)
        for (int i = 0; i < kS; ++i) psi[j * kS + i] += (w * noise[j]) * x[i];
      const bool failed = Impl::template IsFailure<double>(next);
      const double r =
          failed ? o.reward.fail_reward : Impl::template StepReward<double>(next, a, o.reward);
      disc += discount * r;
      sum += r;
      discount *= o.gamma;
      if (failed) {  // the remaining steps' r_fail in closed form, as Rollouts
        const int remaining = o.horizon - h - 1;
        disc += discount * ((1.0 - std::pow(o.gamma, remaining)) / (1.0 - o.gamma)) *
                o.reward.fail_reward;
        sum += remaining * o.reward.fail_reward;
        break;
      }
      x = next;
    }
    benchmark::DoNotOptimize(psi.data());
    benchmark::DoNotOptimize(disc);
    if (reward_sum) (*reward_sum)[e] = sum;
    total += sum;
  }
  return total;
}

template <class D>
void BM_PlainLoop(benchmark::State& state) {
  const std::string name = D::Spec().name;
  const Setup s = MakeSetup(name, true);
  {
    // Once: the plain loop and Rollouts compute the same episodes.
    Rng a(5), b(5);
    Eigen::VectorXd plain(kEpisodes);
    PlainRollouts<D>(s, a, &plain);
    RolloutBatch batch;
    s.domain->Rollouts(s.task, s.theta, s.options, kEpisodes, b, &batch);
    TADELL_CHECK(plain == batch.reward_sum);
  }
  Rng rng(2);
  for (auto _ : state) benchmark::DoNotOptimize(PlainRollouts<D>(s, rng, nullptr));
  state.SetItemsProcessed(state.iterations() * kEpisodes * kHorizon);
}

RolloutBatch OneBatch(const Setup& s) {
  Rng rng(3);
  RolloutBatch batch;
  s.domain->Rollouts(s.task, s.theta, s.options, kEpisodes, rng, &batch);
  return batch;
}

void BM_Enac(benchmark::State& state, const std::string& name) {
  const RolloutBatch batch = OneBatch(MakeSetup(name, true));
  for (auto _ : state) benchmark::DoNotOptimize(EnacGradient(batch));
  state.SetItemsProcessed(state.iterations());
}

void BM_Reinforce(benchmark::State& state, const std::string& name) {
  const RolloutBatch batch = OneBatch(MakeSetup(name, true));
  for (auto _ : state) benchmark::DoNotOptimize(ReinforceGradient(batch));
  state.SetItemsProcessed(state.iterations());
}

void BM_HessianGamma(benchmark::State& state, const std::string& name) {
  const Setup s = MakeSetup(name, true);
  const RolloutBatch batch = OneBatch(s);
  const int da = s.domain->spec().action_dim();
  for (auto _ : state) benchmark::DoNotOptimize(HessianGamma(batch, s.options.sigma, da, {}));
  state.SetItemsProcessed(state.iterations());
}

void BM_PgIteration(benchmark::State& state, const std::string& name) {
  const Setup s = MakeSetup(name, true);
  PgOptions pg;
  pg.sigma = s.options.sigma;
  pg.trajectories = kEpisodes;
  pg.learning_rate = 1e-6;  // stay near the LQR gain so every batch costs the same
  const PolicyGradient learner(*s.domain, s.task, pg, s.options);
  Eigen::VectorXd theta = s.theta;
  Rng rng(4);
  for (auto _ : state) benchmark::DoNotOptimize(learner.Iterate(theta, rng));
  state.SetItemsProcessed(state.iterations() * kEpisodes * kHorizon);
}

void RegisterAll() {
  for (const auto& entry : Domains().entries()) {
    const std::string& name = entry.name;
    for (bool score : {true, false})
      benchmark::RegisterBenchmark(
          ("BM_Rollouts/" + name + (score ? "/score:1" : "/score:0")).c_str(), BM_Rollouts, name,
          score, 0, Kernel::kSse2);
    for (Kernel kernel : kKernels)
      if (CpuSupports(kernel))
        benchmark::RegisterBenchmark(
            ("BM_Rollouts/" + name + "/score:1/kernel:" + KernelName(kernel)).c_str(),
            BM_Rollouts, name, true, -1, kernel);
    for (int lanes : {1, 2, 4, 8})
      benchmark::RegisterBenchmark(
          ("BM_Rollouts/" + name + "/score:1/lanes:" + std::to_string(lanes)).c_str(), BM_Rollouts,
          name, true, lanes, Kernel::kSse2);
    benchmark::RegisterBenchmark(("BM_Enac/" + name).c_str(), BM_Enac, name);
    benchmark::RegisterBenchmark(("BM_Reinforce/" + name).c_str(), BM_Reinforce, name);
    benchmark::RegisterBenchmark(("BM_HessianGamma/" + name).c_str(), BM_HessianGamma, name);
    benchmark::RegisterBenchmark(("BM_PgIteration/" + name).c_str(), BM_PgIteration, name);
  }
  benchmark::RegisterBenchmark("BM_PlainLoop/sm", BM_PlainLoop<SpringMassDamper>);
  benchmark::RegisterBenchmark("BM_PlainLoop/cartpole", BM_PlainLoop<CartPole>);
  benchmark::RegisterBenchmark("BM_PlainLoop/bicycle", BM_PlainLoop<Bicycle>);
  benchmark::RegisterBenchmark("BM_PlainLoop/quadrotor", BM_PlainLoop<Quadrotor>);
}

}  // namespace
}  // namespace tadell

int main(int argc, char** argv) {
  tadell::RegisterAll();
  benchmark::AddCustomContext("rollout_kernel", tadell::KernelReport());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
