# Cart-pole (docs/method.md, section 2.4), the paper's protocol at full scale.
#
# Cart-pole is the hard domain: from theta = 0 the pole falls in about half a
# second and single-task eNAC stalls in a local optimum (cart damped, pole
# falling): -9.1 -> -8.6 in 30 iterations at sigma 1, eta 1. The first
# reproduction used theta_init = [0, 0, 10, 2], eta 1 (docs/results.md,
# "Tuning the PG defaults"), with which 36% of tasks balance after 30
# iterations. theta_init, sigma and the learning rate are now chosen on the
# tuning tasks for single-task PG (docs/tuning.md, stage 1; grid
# docs/tuning/0.3.0/cartpole_pg.csv): theta_init = [0, 0, 30, 6] (a gain that
# does not balance on its own), sigma 1, eta 4, shared by every method. The
# physics are those of docs/method.md, section 2.4.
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
  learning_rate: 4      # tuning stage 1 (was 1)
  trajectories: 20
  gamma_weight: normalized  # tuning stage 2 (was cost)
  theta_init: [0, 0, 30, 6]   # action-major (F on x, xdot, th, thdot); tuning stage 1 (was [0, 0, 10, 2])
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda, the descriptor constant, TaDeLL's and TaDeMTL's rho_scale and
# the Gamma weighting chosen on the tuning tasks (stage 2 of
# docs/tuning.md; grid docs/tuning/0.3.0/cartpole_learners.csv). The first
# reproduction had k = 3, mu = 100, lambda = 100, no constant, rho_scale 1 and
# Gamma weighted by cost.
descriptor: {constant: 30}
pg_ella: {k: 5, mu: 1, lambda: 0.001}
tadell: {k: 5, mu: 1, lambda: 0.001, rho_scale: 900}
# The batch learners use the same values.
go_mtl: {k: 5, mu: 1, lambda: 0.001}
tademtl: {k: 5, mu: 1, lambda: 0.001, rho_scale: 900}
sinapov: {pg_iterations: 10}
# The direct regression from descriptors to policies (docs/method.md, section 4.9):
# ridge and Gamma weighting chosen on the tuning tasks (docs/tuning.md, version 0.4.0;
# grid docs/tuning/0.4.0/cartpole_descriptor_ridge.csv).
descriptor_ridge: {ridge: 0.0001, gamma_weighted: true}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov, descriptor_ridge]
experiments: [learning, zero_shot, warm_start, train_tasks, policies]
# The grid of tuning stage 2 (docs/tuning.md): `tadell tune configs/cartpole.yaml
# --grid docs/tuning/grids/cartpole_learners.yaml` searches these k, mu, lambda
# together with the grid file's descriptor.constant, rho_scale and gamma_weight;
# the values above are its best point (docs/tuning/0.3.0/cartpole_learners.csv).
tune:
  k: [3, 5]
  mu: [100, 1]
  lambda: [100, 0.001]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
