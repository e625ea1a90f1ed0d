# Spring-mass-damper (docs/method.md, section 2.3), the paper's protocol at full scale.
# The base learner's sigma and learning rate were chosen on the tuning tasks
# for single-task PG (docs/tuning.md, stage 1; grid docs/tuning/0.3.0/sm_pg.csv).
name: sm
seed: 1
trials: 7
domain:
  name: sm
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: enac
  sigma: 0.25          # tuning stage 1 (was 0.5)
  learning_rate: 2      # tuning stage 1 (was 0.5)
  trajectories: 20
  gamma_weight: normalized  # tuning stage 2 (was cost)
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda, the descriptor constant, TaDeLL's and TaDeMTL's rho_scale and
# the Gamma weighting chosen on the tuning tasks (stage 2 of
# docs/tuning.md; grid docs/tuning/0.3.0/sm_learners.csv). The first
# reproduction had k = 1, mu = 0.1, lambda = 0.001, no constant, rho_scale 1 and
# Gamma weighted by cost.
descriptor: {constant: 30}
pg_ella: {k: 1, mu: 0.1, lambda: 0.001}
tadell: {k: 1, mu: 0.1, lambda: 0.001, rho_scale: 900}
# The batch learners use the same values.
go_mtl: {k: 1, mu: 0.1, lambda: 0.001}
tademtl: {k: 1, mu: 0.1, lambda: 0.001, rho_scale: 900}
sinapov: {pg_iterations: 10}
# The direct regression from descriptors to policies (docs/method.md, section 4.9):
# ridge and Gamma weighting chosen on the tuning tasks (docs/tuning.md, version 0.4.0;
# grid docs/tuning/0.4.0/sm_descriptor_ridge.csv).
descriptor_ridge: {ridge: 0.1, gamma_weighted: false}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov, descriptor_ridge]
experiments: [learning, zero_shot, warm_start, feature_subsets, train_tasks, policies]
# The grid of tuning stage 2 (docs/tuning.md): `tadell tune configs/sm.yaml
# --grid docs/tuning/grids/sm_learners.yaml` searches these k, mu, lambda
# together with the grid file's descriptor.constant, rho_scale and gamma_weight;
# the values above are its best point (docs/tuning/0.3.0/sm_learners.csv).
tune:
  k: [1, 4]
  mu: [0.1, 1]
  lambda: [0.001]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
