# Cart-pole (SPEC section 2), the paper's protocol at full scale.
#
# Cart-pole is the hard domain: from theta = 0 the pole falls in about half a
# second and single-task eNAC stalls in a local optimum (cart damped, pole
# falling): -9.1 -> -8.6 in 30 iterations at sigma 1, eta 1. The PG settings
# below were chosen by the sweep in docs/results.md ("Tuning the PG
# defaults"): a weak, non-balancing initial gain on the pole angle and its
# rate, theta_init = [0, 0, 10, 2] (average reward -7.9, close to the zero
# policy's -9.1), shared by every method, is enough for PG to find balancing
# controllers within 30 iterations on most tasks. The physics are SPEC's.
name: cartpole
seed: 1
trials: 7
domain:
  name: cartpole
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: enac
  sigma: 1.0
  learning_rate: 1.0
  trajectories: 20
  theta_init: [0, 0, 10, 2]   # action-major (F on x, xdot, th, thdot)
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda chosen on the tuning tasks by a grid search (docs/results.md,
# docs/tuning/cartpole_grid.csv).
pg_ella: {k: 3, mu: 100, lambda: 100}
tadell: {k: 3, mu: 100, lambda: 100}
# The batch learners use the same values (tuned for the online learners).
go_mtl: {k: 3, mu: 100, lambda: 100}
tademtl: {k: 3, mu: 100, lambda: 100}
sinapov: {pg_iterations: 10}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov]
experiments: [learning, zero_shot, warm_start, train_tasks, policies]
# The grid `tadell tune configs/cartpole.yaml` searches (docs/tuning.md); the values
# above are its best point (docs/tuning/cartpole_grid.csv).
tune:
  k: [1, 2, 3, 4]
  mu: [1, 100, 1000]
  lambda: [0.1, 10, 100]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
