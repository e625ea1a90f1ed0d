# The runtime study with long probes (docs/reproduction.md, "Runtime"):
# configs/runtime.yaml with Sinapov et al.'s per-task PG probes at 78
# iterations instead of 10. Per task, Sinapov's cost over TaDeLL's is about
# (probe iterations x T) / (session iterations + 1) (docs/method.md, Eq. 33):
# 10 x 40 / 31 = 13 with 10-iteration probes, 78 x 40 / 31 = 101 with these,
# the paper's "two orders of magnitude". 5 and 40 tasks, 3 trials, one thread.
name: runtime_long
seed: 1
trials: 3
domain: {name: sm, horizon: 100}
tasks: {train: 40, tune: 20, test: 40}
pg: {learner: enac, sigma: 0.25, learning_rate: 2, trajectories: 20}  # configs/sm.yaml's
session_iterations: 30
tadell: {k: 1, mu: 0.1, lambda: 0.001}
sinapov: {pg_iterations: 78}
runtime: {tasks: [5, 40]}
methods: [pg]
experiments: [runtime]
