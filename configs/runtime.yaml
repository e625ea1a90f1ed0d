# The runtime study (docs/method.md, section 6.7; Figure 2) on the spring-mass-damper:
# per-task CPU time of TaDeLL (sessions plus updates) and of Sinapov et al.
# (pairwise transferability plus regression) for 5..40 tasks, on one thread
# (whatever --threads says: measurements side by side disturb each other
# through the shared caches), timed with that thread's CPU clock.
# The committed results are in results/runtime/ (docs/results.md).
name: runtime
seed: 1
trials: 7
domain: {name: sm, horizon: 100}
tasks: {train: 40, tune: 20, test: 40}
pg: {learner: enac, sigma: 0.25, learning_rate: 2, trajectories: 20}  # configs/sm.yaml's (tuning stage 1)
session_iterations: 30
tadell: {k: 1, mu: 0.1, lambda: 0.001}
sinapov: {pg_iterations: 10}
runtime: {tasks: [5, 10, 20, 30, 40]}
methods: [pg]
experiments: [runtime]
