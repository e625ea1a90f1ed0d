// DomainImpl<D>: the episode loop of docs/method.md, section 2.1, compiled once per
// concrete domain with fixed-size Eigen types, so a simulation step does no
// allocation and no virtual call.
//
// A concrete domain D provides:
//   static constexpr int kStateDim, kActionDim;
//   struct Params;  static Params FromVector(const std::vector<double>&);
//   static DomainSpec Spec();
//   template <class S, class A> static S Derivative(const Params&, const S&, const A&);
//   template <class S> static bool OutOfBounds(const S&);
//   static Linearization Linearize(const Params&);
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "core/check.h"
#include "core/kernel.h"
#include "core/lanes.h"
#include "domains/domain.h"

namespace tadell {

template <class D>
class DomainImpl final : public Domain {
 public:
  static constexpr int kS = D::kStateDim;
  static constexpr int kA = D::kActionDim;
  using State = Eigen::Matrix<double, kS, 1>;
  using Action = Eigen::Matrix<double, kA, 1>;
  using Gain = Eigen::Matrix<double, kA, kS>;  // Theta
  using Params = typename D::Params;
  // The simulation's own state and action types, for T = double (one
  // episode) and T = Lanes<W>::V (W episodes in lock step).
  template <class T>
  using StateOf = std::array<T, kS>;
  template <class T>
  using ActionOf = std::array<T, kA>;

  DomainImpl() : spec_(D::Spec()) {
    TADELL_CHECK_EQ(spec_.state_dim(), kS);
    TADELL_CHECK_EQ(spec_.action_dim(), kA);
  }

  const DomainSpec& spec() const override { return spec_; }

  // Classic RK4 with the action held over the step.
  template <class T>
  static StateOf<T> Rk4(const Params& p, const StateOf<T>& x, const ActionOf<T>& u, double dt) {
    const double half = 0.5 * dt;
    StateOf<T> y;
    const StateOf<T> k1 = D::Derivative(p, x, u);
    for (int i = 0; i < kS; ++i) y[i] = x[i] + half * k1[i];
    const StateOf<T> k2 = D::Derivative(p, y, u);
    for (int i = 0; i < kS; ++i) y[i] = x[i] + half * k2[i];
    const StateOf<T> k3 = D::Derivative(p, y, u);
    for (int i = 0; i < kS; ++i) y[i] = x[i] + dt * k3[i];
    const StateOf<T> k4 = D::Derivative(p, y, u);
    for (int i = 0; i < kS; ++i)
      y[i] = x[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return y;
  }

  // Not finite, or out of the domain's bounds (per lane for vectors).
  template <class T>
  static auto IsFailure(const StateOf<T>& x) {
    auto finite = IsFinite(x[0]);
    for (int i = 1; i < kS; ++i) finite = And(finite, IsFinite(x[i]));
    return Or(D::OutOfBounds(x), Not(finite));
  }

  // ||v||, the sum of squares in coordinate order.
  template <class T, std::size_t N>
  static T Norm(const std::array<T, N>& v) {
    T sum = v[0] * v[0];
    for (std::size_t i = 1; i < N; ++i) sum = sum + v[i] * v[i];
    return Sqrt(sum);
  }

  // r_h = -||x_{h+1}|| - c_u ||a_h|| (docs/method.md, Eq. 11).
  template <class T>
  static T StepReward(const StateOf<T>& next, const ActionOf<T>& a, const RewardOptions& reward) {
    return -Norm(next) - reward.action_cost * Norm(a);
  }

  // a = Theta x + noise, the sum over state coordinates in order.
  template <class T>
  static ActionOf<T> Act(const Gain& gain, const StateOf<T>& x, const ActionOf<T>& noise) {
    ActionOf<T> a;
    for (int j = 0; j < kA; ++j) {
      T sum = gain(j, 0) * x[0];
      for (int i = 1; i < kS; ++i) sum = sum + gain(j, i) * x[i];
      a[j] = sum + noise[j];
    }
    return a;
  }

  // theta[j*ds + i] = Theta(j, i) (docs/method.md, section 1, action-major).
  static Gain ToGain(const Eigen::VectorXd& theta) {
    TADELL_CHECK_EQ(theta.size(), kS * kA);
    Gain g;
    for (int j = 0; j < kA; ++j)
      for (int i = 0; i < kS; ++i) g(j, i) = theta[j * kS + i];
    return g;
  }

  // The one-trajectory loop (simulate, tests). act(h, x) returns a_h;
  // step(h, x_h, a_h, r_h) sees every step that took an action (the failing
  // one earns r_fail); tail(h, x, r_fail) is called once after a failure, with
  // x the first out-of-bounds state: steps h..H-1 (possibly none) all earn
  // r_fail.
  template <class ActFn, class StepFn, class Tail>
  void Episode(const Params& p, StateOf<double> x, int horizon, const RewardOptions& reward,
               ActFn&& act, StepFn&& step, Tail&& tail) const {
    const double dt = spec_.dt;
    for (int h = 0; h < horizon; ++h) {
      const ActionOf<double> a = act(h, x);
      const StateOf<double> next = Rk4<double>(p, x, a, dt);
      if (IsFailure<double>(next)) {
        step(h, x, a, reward.fail_reward);
        tail(h + 1, next, reward.fail_reward);
        return;
      }
      step(h, x, a, StepReward<double>(next, a, reward));
      x = next;
    }
  }

  Eigen::VectorXd Derivative(const Task& task, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& u) const override {
    return FromArray(D::Derivative(D::FromVector(task.params), ToState(x), ToAction(u)));
  }

  Eigen::VectorXd Step(const Task& task, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& u) const override {
    return FromArray(Rk4<double>(D::FromVector(task.params), ToState(x), ToAction(u), spec_.dt));
  }

  bool Failed(const Eigen::VectorXd& x) const override { return IsFailure<double>(ToState(x)); }

  Linearization Linearize(const Task& task) const override {
    return D::Linearize(D::FromVector(task.params));
  }

  void Rollouts(const Task& task, const Eigen::VectorXd& theta, const RolloutOptions& o,
                int episodes, Rng& rng, RolloutBatch* out) const override {
    RolloutsOnKernel(task, theta, o, episodes, rng, out, ActiveKernel());
  }

  void RolloutsInLockStep(const Task& task, const Eigen::VectorXd& theta, const RolloutOptions& o,
                          int episodes, Rng& rng, RolloutBatch* out, int lanes) const override {
    RunBatch(task, theta, o, episodes, rng, out, [&](const Params& p, const Gain& gain,
                                                     std::uint64_t key, XxSums* xx_total) {
      switch (lanes) {
        case 1:
          LockStep<Lanes<1>::V>(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        case 2:
          LockStep<Lanes<2>::V>(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        case 4:
          LockStep<Lanes<4>::V>(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        case 8:
          LockStep<Lanes<8>::V>(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        default:
          TADELL_CHECK_MSG(false, "lanes must be 1, 2, 4 or 8");
      }
    });
  }

  void RolloutsOnKernel(const Task& task, const Eigen::VectorXd& theta, const RolloutOptions& o,
                        int episodes, Rng& rng, RolloutBatch* out, Kernel kernel) const override {
    TADELL_CHECK_MSG(CpuSupports(kernel), "this CPU cannot run the " << KernelName(kernel)
                                                                     << " kernel");
    RunBatch(task, theta, o, episodes, rng, out, [&](const Params& p, const Gain& gain,
                                                     std::uint64_t key, XxSums* xx_total) {
      switch (kernel) {
        case Kernel::kSse2:
          LockStep<typename Lanes<kRolloutLanes>::V>(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        case Kernel::kAvx2:
          LockStepAvx2(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
        case Kernel::kAvx512:
          LockStepAvx512(p, gain, o, task.x0, episodes, key, out, xx_total);
          break;
      }
    });
  }

  Trajectory SimulatePolicy(const Task& task, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& theta, double sigma, int steps,
                            const RewardOptions& reward, Rng& rng) const override {
    const Gain gain = ToGain(theta);
    return Record(task, x0, steps, reward, [&](int, const StateOf<double>& x) {
      ActionOf<double> noise;
      for (int j = 0; j < kA; ++j) noise[j] = sigma > 0 ? sigma * rng.Normal() : 0.0;
      return Act<double>(gain, x, noise);
    });
  }

  Trajectory SimulateActions(const Task& task, const Eigen::VectorXd& x0,
                             const Eigen::MatrixXd& actions,
                             const RewardOptions& reward) const override {
    TADELL_CHECK_EQ(actions.cols(), kA);
    return Record(task, x0, static_cast<int>(actions.rows()), reward,
                  [&](int h, const StateOf<double>&) {
                    ActionOf<double> a;
                    for (int j = 0; j < kA; ++j) a[j] = actions(h, j);
                    return a;
                  });
  }

 private:
  using XxSums = Eigen::Matrix<double, kS, kS>;

  // The checks and the bookkeeping of a batch around `run(p, gain, key, &xx_total)`, which
  // fills `out` and the x x' sums: one LockStep of some lane type.
  template <class Run>
  void RunBatch(const Task& task, const Eigen::VectorXd& theta, const RolloutOptions& o,
                int episodes, Rng& rng, RolloutBatch* out, Run&& run) const {
    TADELL_CHECK_GT(episodes, 0);
    TADELL_CHECK_GT(o.horizon, 0);
    TADELL_CHECK_EQ(task.x0.size(), kS);
    if (o.accumulate_score) TADELL_CHECK_GT(o.sigma, 0.0);
    if (!o.start_box.empty()) TADELL_CHECK_EQ(static_cast<int>(o.start_box.size()), kS);

    out->psi.setZero(o.accumulate_score ? episodes : 0, kS * kA);
    out->disc_return.setZero(episodes);
    out->reward_sum.setZero(episodes);
    out->weighted_xx.setZero(kS, kS);
    out->horizon = o.horizon;
    out->failures = 0;
    // One draw of the batch's stream keys the episodes' own streams
    // {key, e} (domain.h), so episode e's numbers depend on nothing else.
    const std::uint64_t key = rng.NextU64();
    const Params p = D::FromVector(task.params);
    const Gain gain = ToGain(theta);
    XxSums xx_total = XxSums::Zero();
    run(p, gain, key, &xx_total);
    out->weighted_xx = xx_total;
  }

  // Episodes per lock-step group of the sse2 kernel (any choice gives the
  // same bits): D::kRolloutLanes if the domain sets it, else 4 (two SSE2
  // registers), the fastest for sm, cart-pole and the bicycle in the portable
  // build; 8 (one AVX-512 register) on every domain when the whole build
  // targets AVX-512 (TADELL_NATIVE on such a machine; docs/performance.md).
  static constexpr int kRolloutLanes = [] {
#if defined(__AVX512F__)
    return 8;
#else
    if constexpr (requires { D::kRolloutLanes; })
      return D::kRolloutLanes;
    else
      return 4;
#endif
  }();

  // The avx2 and avx512 kernels (core/kernel.h): LockStep with 4 lanes in one YMM register and
  // with 8 in one ZMM register, compiled for those instruction sets by the target attribute.
  // Only these two functions are: `flatten` inlines every call in them (LockStep, RK4, the
  // domain's Derivative, the normals, ...) into their bodies, which are compiled for the
  // target; a call that is not inlined (the ziggurat's noinline slow path, libm's pow) goes to
  // the one portable copy of its function. So no AVX-compiled copy of a function shared with
  // the rest of the program exists for the linker to pick (tests/domains/kernel_isa_check.sh
  // checks the binary). The same bits as the sse2 kernel: each lane does the IEEE operations
  // of the one-episode loop in the same order (core/lanes.h), nothing is contracted into a
  // fused multiply-add (-ffp-contract=off, CMakeLists.txt), the sums over episodes run in
  // episode order whatever the width, and libm is called per episode as in the sse2 kernel.
  template <class V = V4d>
  [[gnu::target("avx2"), gnu::flatten]] void LockStepAvx2(const Params& p, const Gain& gain,
                                                          const RolloutOptions& o,
                                                          const Eigen::VectorXd& x0, int episodes,
                                                          std::uint64_t key, RolloutBatch* out,
                                                          XxSums* xx_total) const {
    LockStep<V>(p, gain, o, x0, episodes, key, out, xx_total);
  }
  template <class V = V8d>
  [[gnu::target("avx2,avx512f,avx512dq,avx512bw,avx512vl"), gnu::flatten]] void LockStepAvx512(
      const Params& p, const Gain& gain, const RolloutOptions& o, const Eigen::VectorXd& x0,
      int episodes, std::uint64_t key, RolloutBatch* out, XxSums* xx_total) const {
    LockStep<V>(p, gain, o, x0, episodes, key, out, xx_total);
  }

  static StateOf<double> ToState(const Eigen::VectorXd& x) {
    TADELL_CHECK_EQ(x.size(), kS);
    StateOf<double> s;
    for (int i = 0; i < kS; ++i) s[i] = x[i];
    return s;
  }
  static ActionOf<double> ToAction(const Eigen::VectorXd& u) {
    TADELL_CHECK_EQ(u.size(), kA);
    ActionOf<double> a;
    for (int j = 0; j < kA; ++j) a[j] = u[j];
    return a;
  }
  template <std::size_t N>
  static Eigen::VectorXd FromArray(const std::array<double, N>& v) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(N));
    for (std::size_t i = 0; i < N; ++i) x[static_cast<Eigen::Index>(i)] = v[i];
    return x;
  }

  // The episodes of a batch, W at a time in lock step (docs/method.md, sections 1-3):
  // per step, every live lane draws its action noise from its own stream,
  // then all lanes take one RK4 step together, element-wise, so the loop
  // over lanes is innermost and vectorised. An episode that fails is masked,
  // not branched on: at its failing step it earns r_fail and, at once, the
  // closed-form r_fail of all its remaining steps (what the one-episode loop
  // adds), then contributes nothing more; its state is frozen at the last
  // in-bounds one so its lanes stay finite. The group stops when every lane
  // has failed. Each lane does exactly the scalar operations of W = 1, so
  // every W gives the same bits (tests/domains/lockstep_test.cc). V is the
  // lane type: double, V2d, Q2d or V8d (Lanes<W>::V), or V4d (the avx2 kernel).
  template <class V>
  void LockStep(const Params& p, const Gain& gain, const RolloutOptions& o,
                const Eigen::VectorXd& x0, int episodes, std::uint64_t key, RolloutBatch* out,
                XxSums* xx_total) const {
    constexpr int W = kLaneCount<V>;
    using M = MaskOf<V>;
    const bool score = o.accumulate_score;
    const double inv_var = score ? 1.0 / (o.sigma * o.sigma) : 0.0;
    const double dt = spec_.dt;
    const double fail_reward = o.reward.fail_reward;
    for (int e0 = 0; e0 < episodes; e0 += W) {
      const int n = std::min(W, episodes - e0);
      std::array<std::optional<Rng>, W> rngs;
      std::array<bool, W> alive{};
      M live{};
      StateOf<V> x;
      StartGroup<V>(o, x0, key, e0, n, rngs, alive, live, x);
      std::array<V, kA * kS> psi{};         // score sums, action-major like theta
      std::array<V, kS*(kS + 1) / 2> xx{};  // sum_h x x', upper triangle
      V disc{}, sum{};
      double discount = 1.0;
      for (int h = 0; h < o.horizon && Any(live); ++h) {
        std::array<std::array<double, W>, kA> draws{};
        for (int j = 0; j < kA; ++j)
          for (int l = 0; l < W; ++l) draws[j][l] = alive[l] ? o.sigma * rngs[l]->Normal() : 0.0;
        ActionOf<V> noise;
        for (int j = 0; j < kA; ++j) noise[j] = LoadLanes<V>(draws[j].data());
        const ActionOf<V> a = Act<V>(gain, x, noise);
        const StateOf<V> next = Rk4<V>(p, x, a, dt);
        const M fail = And(live, IsFailure<V>(next));
        V r = Select(fail, Broadcast<V>(fail_reward), StepReward<V>(next, a, o.reward));
        r = Select(live, r, V{});
        if (score) {
          // grad log pi block j = (a_j - Theta_j x) x / sigma^2 (docs/method.md, section 3.1); idle
          // and failed lanes have zero noise, so add exactly zero.
          const double w = discount * inv_var;
          for (int j = 0; j < kA; ++j)
            for (int i = 0; i < kS; ++i) psi[j * kS + i] += (w * noise[j]) * x[i];
          if (o.accumulate_xx)
            for (int i = 0, k = 0; i < kS; ++i)
              for (int c = i; c < kS; ++c, ++k) xx[k] += Select(live, x[i] * x[c], V{});
        }
        disc += discount * r;
        sum += r;
        discount *= o.gamma;
        if (Any(fail)) {
          const int remaining = o.horizon - h - 1;
          // sum_{i<remaining} gamma^i = (1 - gamma^remaining) / (1 - gamma)
          const double geometric =
              o.gamma == 1.0 ? remaining : (1.0 - std::pow(o.gamma, remaining)) / (1.0 - o.gamma);
          for (int l = 0; l < W; ++l) {
            if (!Lane(fail, l)) continue;
            SetLane(disc, l, Lane(disc, l) + discount * geometric * fail_reward);
            SetLane(sum, l, Lane(sum, l) + remaining * fail_reward);
            alive[l] = false;
            ++out->failures;
          }
          live = AndNot(live, fail);
        }
        for (int i = 0; i < kS; ++i) x[i] = Select(live, next[i], x[i]);
      }
      for (int l = 0; l < n; ++l) {
        const int e = e0 + l;
        out->disc_return[e] = Lane(disc, l);
        out->reward_sum[e] = Lane(sum, l);
        if (!score) continue;
        for (int k = 0; k < kA * kS; ++k) out->psi(e, k) = Lane(psi[k], l);
        if (!o.accumulate_xx) continue;
        const double weight = -Lane(sum, l);
        for (int i = 0, k = 0; i < kS; ++i)
          for (int c = i; c < kS; ++c, ++k) {
            (*xx_total)(i, c) += weight * Lane(xx[k], l);
            if (c != i) (*xx_total)(c, i) = (*xx_total)(i, c);
          }
      }
    }
  }

  // The start of LockStep's group of episodes e0..e0+W-1, of which the first
  // n exist (n < W only in a batch's last group): lane l < n is alive, gets
  // its episode's own stream {key, e0 + l} (domain.h) and draws from it its
  // start state, uniform in o.start_box (docs/method.md, section 2.2) or
  // x0 + o.start_noise N(0, I); idle lanes are dead and hold x0, any finite
  // state.
  // Always inlined, and early: GCC lets a function grow by inlining only by
  // a share of its own size (--param large-function-growth), so inlined
  // late, like an ordinary inline function, StartGroup left LockStep too
  // small to take the domains' Derivative in some instantiations (up to 35%
  // fewer steps/s, bench/rollout_bench.cc). The end of the group stays in
  // LockStep: GCC inlines nothing early into an always-inline function
  // (Eigen's operator() on xx_total there), which tipped the inliner too (5%
  // on sm with 8 lanes). As it is, GCC 12 makes the inlining decisions it
  // made before the split (but for Rng::ForStream, once per episode, in two
  // instantiations) and the benchmarks do not move.
  template <class V>
  [[gnu::always_inline]] static void StartGroup(const RolloutOptions& o, const Eigen::VectorXd& x0,
                                                std::uint64_t key, int e0, int n,
                                                std::array<std::optional<Rng>, kLaneCount<V>>& rngs,
                                                std::array<bool, kLaneCount<V>>& alive,
                                                MaskOf<V>& live, StateOf<V>& x) {
    constexpr int W = kLaneCount<V>;
    const bool whole_box = !o.start_box.empty();
    std::array<std::array<double, W>, kS> start{};
    for (int l = 0; l < W; ++l) {
      alive[l] = l < n;
      SetLane(live, l, alive[l]);
      if (alive[l]) rngs[l].emplace(Rng::ForStream(key, {static_cast<std::uint64_t>(e0 + l)}));
      for (int i = 0; i < kS; ++i) {
        start[i][l] = x0[i];  // idle lanes: any finite state
        if (alive[l])
          start[i][l] = whole_box ? rngs[l]->Uniform(o.start_box[i].lo, o.start_box[i].hi)
                                  : x0[i] + o.start_noise * rngs[l]->Normal();
      }
    }
    for (int i = 0; i < kS; ++i) x[i] = LoadLanes<V>(start[i].data());
  }

  template <class ActFn>
  Trajectory Record(const Task& task, const Eigen::VectorXd& x0, int steps,
                    const RewardOptions& reward, ActFn&& act) const {
    TADELL_CHECK_GE(steps, 0);
    Trajectory t;
    t.states.resize(steps, kS);
    t.actions.resize(steps, kA);
    t.rewards.resize(steps);
    auto step = [&](int h, const StateOf<double>& x, const ActionOf<double>& a, double r) {
      for (int i = 0; i < kS; ++i) t.states(h, i) = x[i];
      for (int j = 0; j < kA; ++j) t.actions(h, j) = a[j];
      t.rewards[h] = r;
    };
    auto tail = [&](int h, const StateOf<double>& x, double r) {
      t.failed_at = h - 1;
      for (int i = h; i < steps; ++i) {
        for (int c = 0; c < kS; ++c) t.states(i, c) = x[c];
        t.actions.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
        t.rewards[i] = r;
      }
    };
    Episode(D::FromVector(task.params), ToState(x0), steps, reward, act, step, tail);
    return t;
  }

  DomainSpec spec_;
};

}  // namespace tadell
