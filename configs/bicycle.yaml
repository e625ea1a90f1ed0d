# Bicycle (SPEC section 2), the paper's protocol at full scale.
#
# PG: eNAC, 20 trajectories of 100 steps (SPEC's starting point); sigma and
# the learning rate chosen on the tuning tasks for single-task PG (issue 13
# stage 1, docs/tuning.md; grid docs/tuning/0.3.0/bicycle_pg.csv; SPEC's
# sigma 0.5, eta 0.5 before). Every method is compared.
name: bicycle
seed: 1
trials: 7
domain:
  name: bicycle
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: enac
  sigma: 0.125         # issue 13 stage 1 (was 0.5)
  learning_rate: 0.5
  trajectories: 20
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 30}
# k, mu, lambda chosen on the tuning tasks by a grid search with trials=3
# (docs/results.md, docs/tuning/bicycle_grid.csv); the batch learners use the same.
pg_ella: {k: 1, mu: 1, lambda: 0.1}
tadell: {k: 1, mu: 1, lambda: 0.1}
go_mtl: {k: 1, mu: 1, lambda: 0.1}
tademtl: {k: 1, mu: 1, lambda: 0.1}
sinapov: {pg_iterations: 10}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov]
experiments: [learning, zero_shot, warm_start, train_tasks, policies]
# The grid `tadell tune configs/bicycle.yaml` searches (docs/tuning.md); the values
# above are its best point (docs/tuning/bicycle_grid.csv).
tune:
  k: [1, 2, 3]
  mu: [1, 100]
  lambda: [0.1, 10]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
