# Quadrotor attitude (SPEC section 2), the paper's protocol at full scale.
#
# PG: REINFORCE (as the paper uses for this domain), 20 trajectories of 100
# steps; sigma and the learning rate chosen on the tuning tasks for
# single-task PG (issue 13 stage 1, docs/tuning.md; grid
# docs/tuning/0.3.0/quadrotor_pg.csv; SPEC's sigma 0.1, eta 0.3 before).
# Every method is compared.
name: quadrotor
seed: 1
trials: 7
domain:
  name: quadrotor
  horizon: 100
tasks: {train: 40, tune: 20, test: 40}
pg:
  learner: reinforce
  sigma: 0.025         # issue 13 stage 1 (was 0.1)
  learning_rate: 0.075  # issue 13 stage 1 (was 0.3)
  trajectories: 20
session_iterations: 30
evaluation: {iterations: 30, episodes: 20}
warm_start: {iterations: 100}
# k, mu, lambda chosen on the tuning tasks by a grid search with trials=3
# (docs/results.md, docs/tuning/quadrotor_grid.csv); the batch learners use the same.
pg_ella: {k: 2, mu: 1, lambda: 10}
tadell: {k: 2, mu: 1, lambda: 10}
go_mtl: {k: 2, mu: 1, lambda: 10}
tademtl: {k: 2, mu: 1, lambda: 10}
sinapov: {pg_iterations: 10}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov]
experiments: [learning, zero_shot, warm_start, train_tasks, policies]
# The grid `tadell tune configs/quadrotor.yaml` searches (docs/tuning.md); the values
# above are its best point (docs/tuning/quadrotor_grid.csv).
tune:
  k: [2, 4, 6]
  mu: [1, 100]
  lambda: [0.1, 10]
  methods: [pg_ella, tadell, go_mtl, tademtl]
  trials: 3
