# Bicycle (docs/method.md, section 2.5), the paper's protocol at full scale.
#
# PG: eNAC, 20 trajectories of 100 steps (as in the first reproduction); sigma and
# the learning rate chosen on the tuning tasks for single-task PG (docs/tuning.md,
# stage 1; grid docs/tuning/0.3.0/bicycle_pg.csv; the first
# reproduction's sigma 0.5, eta 0.5 before). Every method is compared.
name: bicycle
seed: 1
trials: 7
domain:
  name: bicycle
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: enac
  sigma: 0.125         # tuning stage 1 (was 0.5)
  learning_rate: 0.5
  trajectories: 20
  gamma_weight: normalized  # tuning stage 2 (was cost)
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda, the descriptor constant, TaDeLL's and TaDeMTL's rho_scale and
# the Gamma weighting chosen on the tuning tasks (stage 2 of
# docs/tuning.md; grid docs/tuning/0.3.0/bicycle_learners.csv). The first
# reproduction had k = 1, mu = 1, lambda = 0.1, no constant, rho_scale 1 and
# Gamma weighted by cost.
descriptor: {constant: 30}
pg_ella: {k: 1, mu: 1, lambda: 0.001}
tadell: {k: 1, mu: 1, lambda: 0.001, rho_scale: 1}
# The batch learners use the same values.
go_mtl: {k: 1, mu: 1, lambda: 0.001}
tademtl: {k: 1, mu: 1, lambda: 0.001, rho_scale: 1}
sinapov: {pg_iterations: 10}
# The direct regression from descriptors to policies (docs/method.md, section 4.9):
# ridge and Gamma weighting chosen on the tuning tasks (docs/tuning.md, version 0.4.0;
# grid docs/tuning/0.4.0/bicycle_descriptor_ridge.csv).
descriptor_ridge: {ridge: 10, gamma_weighted: false}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov, descriptor_ridge]
experiments: [learning, zero_shot, warm_start, train_tasks, policies]
# The grid of tuning stage 2 (docs/tuning.md): `tadell tune configs/bicycle.yaml
# --grid docs/tuning/grids/bicycle_learners.yaml` searches these k, mu, lambda
# together with the grid file's descriptor.constant, rho_scale and gamma_weight;
# the values above are its best point (docs/tuning/0.3.0/bicycle_learners.csv).
tune:
  k: [1, 7]
  mu: [1]
  lambda: [0.1, 0.001]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
