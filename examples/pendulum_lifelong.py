#!/usr/bin/env python3
"""Lifelong learning on a simulator of your own: TaDeLL over a NumPy pendulum.

The pendulum is written here, in NumPy, not taken from tadell: a damped
pendulum of mass m and length l (both vary from task to task) driven by a
torque u,

    theta'' = -(g / l) sin(theta) - b theta' + u / (m l^2),

integrated with 4 semi-implicit Euler steps per control step dt. It fails
when |theta| > pi/2 or |theta'| > 10, and every step from then on gets
the reward FAIL. A policy is linear in the state
x = (theta, theta'), u ~ N(Theta x, sigma^2), and the reward is
-||x|| - c |u| per step, as in tadell's domains. Everything on the tadell side
goes through the module: eNAC's natural gradient (tadell.enac) and the
Hessian Gamma (tadell.hessian_gamma) from our episodes, then TaDeLL's update
with the task's descriptor phi = (m, l) scaled to [0, 1]. At the end, TaDeLL's
zero-shot policies for pendulums it has never seen are compared with the
initial policy.

    PYTHONPATH=build/python /usr/bin/python3 examples/pendulum_lifelong.py
"""

import argparse

import numpy as np

import tadell

G, DAMPING, DT, HORIZON, SIGMA, ACTION_COST, DISCOUNT = 9.81, 0.05, 0.05, 60, 0.5, 0.1, 0.99
FAIL, SUBSTEPS = -10.0, 4
RANGES = {"m": (0.5, 2.0), "l": (0.5, 1.5)}


def rollouts(m, l, theta, episodes, rng):
    """Episodes of the policy u ~ N(theta . x, SIGMA^2) from x0 = (1, 0) + noise.

    Returns the per-episode score psi (sum_h gamma^h grad log pi), the
    discounted returns, the undiscounted reward sums and sum_j (-R_j) sum_h x x'.
    """
    x = np.tile([1.0, 0.0], (episodes, 1)) + 0.05 * rng.standard_normal((episodes, 2))
    failed = np.zeros(episodes, dtype=bool)
    psi = np.zeros((episodes, 2))
    disc_return = np.zeros(episodes)
    reward_sum = np.zeros(episodes)
    xx = np.zeros((episodes, 2, 2))
    for h in range(HORIZON):
        noise = SIGMA * rng.standard_normal(episodes)
        u = x @ theta + noise
        psi += DISCOUNT ** h * (noise / SIGMA ** 2)[:, None] * x
        xx += x[:, :, None] * x[:, None, :]
        for _ in range(SUBSTEPS):
            acc = -(G / l) * np.sin(x[:, 0]) - DAMPING * x[:, 1] + u / (m * l * l)
            omega = x[:, 1] + DT / SUBSTEPS * acc
            x = np.where(failed[:, None], x,
                         np.column_stack([x[:, 0] + DT / SUBSTEPS * omega, omega]))
        failed |= (np.abs(x[:, 0]) > np.pi / 2) | (np.abs(x[:, 1]) > 10)
        r = np.where(failed, FAIL, -np.linalg.norm(x, axis=1) - ACTION_COST * np.abs(u))
        disc_return += DISCOUNT ** h * r
        reward_sum += r
    weighted_xx = np.einsum("j,jab->ab", -reward_sum, xx)
    return psi, disc_return, reward_sum, weighted_xx


def mean_reward(m, l, theta, rng, episodes=50):
    return rollouts(m, l, theta, episodes, rng)[2].mean() / HORIZON


def phi_of(m, l):
    """(m, l) scaled to [0, 1] by their ranges, and a constant feature 1."""
    return np.array([(m - RANGES["m"][0]) / np.ptp(RANGES["m"]),
                     (l - RANGES["l"][0]) / np.ptp(RANGES["l"]), 1.0])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--train", type=int, default=10, help="training pendulums")
    parser.add_argument("--test", type=int, default=10, help="new pendulums for zero-shot")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    draw = lambda: (rng.uniform(*RANGES["m"]), rng.uniform(*RANGES["l"]))  # noqa: E731
    train = [draw() for _ in range(args.train)]
    test = [draw() for _ in range(args.test)]

    learner = tadell.TaDeLL(policy_dim=2, descriptor_dim=3, constant_features=1,
                            seed=args.seed, k=2, mu=0.01)
    theta_init = np.zeros(2)
    alphas = {t: theta_init.copy() for t in range(len(train))}
    schedule = list(rng.permutation(len(train))) + list(rng.integers(0, len(train), len(train)))
    for t in schedule:  # the lifelong stream: tasks arrive, some come back
        m, l = train[t]
        for _ in range(10):  # a session of eNAC on the task
            psi, ret, _, _ = rollouts(m, l, alphas[t], 20, rng)
            step = tadell.enac(psi, ret)
            alphas[t] = alphas[t] + 0.3 * step / max(np.linalg.norm(step), 1e-12)
        _, _, reward_sum, wxx = rollouts(m, l, alphas[t], 20, rng)
        gamma = tadell.hessian_gamma(wxx, episodes=20, sigma=SIGMA, action_dim=1)
        learner.update(t, alphas[t], gamma, phi_of(m, l))

    print(f"TaDeLL after {len(schedule)} sessions on {len(train)} pendulums, k = 2")
    print(f"{'m':>6} {'l':>6} {'theta_init':>11} {'zero-shot':>10} {'jumpstart':>10}")
    jumpstarts = []
    for m, l in test:
        zero_shot = learner.zero_shot(phi_of(m, l))
        before = mean_reward(m, l, theta_init, np.random.default_rng(0))
        after = mean_reward(m, l, zero_shot, np.random.default_rng(0))  # same noise
        jumpstarts.append(after - before)
        print(f"{m:6.2f} {l:6.2f} {before:11.4f} {after:10.4f} {after - before:+10.4f}")
    print(f"mean jumpstart of the zero-shot policies on {len(test)} new pendulums: "
          f"{np.mean(jumpstarts):+.4f} (positive in {sum(j > 0 for j in jumpstarts)} of "
          f"{len(test)})")


if __name__ == "__main__":
    main()
