# Spring-mass-damper (SPEC section 2), the paper's protocol at full scale.
# The base learner's sigma and learning rate were chosen on the tuning tasks
# for single-task PG (issue 13 stage 1, docs/tuning.md; grid docs/tuning/0.3.0/sm_pg.csv).
name: sm
seed: 1
trials: 7
domain:
  name: sm
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: enac
  sigma: 0.25          # issue 13 stage 1 (was 0.5)
  learning_rate: 2      # issue 13 stage 1 (was 0.5)
  trajectories: 20
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda chosen on the tuning tasks by a grid search (docs/results.md,
# docs/tuning/sm_grid.csv).
pg_ella: {k: 1, mu: 0.1, lambda: 0.001}
tadell: {k: 1, mu: 0.1, lambda: 0.001}
# The batch learners use the same values (tuned for the online learners).
go_mtl: {k: 1, mu: 0.1, lambda: 0.001}
tademtl: {k: 1, mu: 0.1, lambda: 0.001}
sinapov: {pg_iterations: 10}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov]
experiments: [learning, zero_shot, warm_start, feature_subsets, train_tasks, policies]
# The grid `tadell tune configs/sm.yaml` searches (docs/tuning.md); the values
# above are its best point (docs/tuning/sm_grid.csv).
tune:
  k: [1, 2, 3, 4]
  mu: [0.1, 1, 10, 100, 1000]
  lambda: [0.001, 0.1, 10]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 0
