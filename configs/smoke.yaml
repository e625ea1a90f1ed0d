# A tiny run of every method and experiment, for tests and CI (seconds).
name: smoke
seed: 7
trials: 2
domain:
  name: sm
  horizon: 50
tasks: {train: 4, tune: 2, test: 3}
pg:
  learner: enac
  sigma: 0.5
  learning_rate: 0.5
  trajectories: 10
session_iterations: 5
evaluation: {iterations: 5, episodes: 5}
methods: [pg, pg_ella, tadell, go_mtl, tademtl, sinapov, descriptor_ridge]
experiments: [learning, zero_shot, warm_start, runtime, feature_subsets, train_tasks, policies]
runtime: {tasks: [2, 4]}
studies: {train_tasks: [2, 4]}
warm_start: {iterations: 5}
