# Synthetic regression tasks with a known truth (docs/supervised.md,
# "Synthetic data"): theta(t) = L* s(t), phi(t) = D* s(t) + noise, so every
# model's error against the true theta(t) is reported (metric theta_error).
family: supervised
name: synthetic_regression
seed: 1
trials: 10
data:
  name: synthetic_regression
  source: synthetic
  synthetic:
    problem: regression
    tasks: 100
    samples: 60
    features: 10
    k: 4
    descriptor_dim: 8
    nonzeros: 2
    noise: 0.5
    descriptor_noise: 0.1
split: {train: 0.5, tune: 0.2, samples: 0.5}
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest, descriptor_ridge,
  constant]
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
sample_efficiency: {n: [5, 10, 20, 30]}
tasks_seen: {fractions: [0.1, 0.25, 0.5, 1]}
# Chosen by `tadell tune configs/synthetic_regression.yaml` on the tuning tasks
# (docs/tuning/synthetic_regression_grid.csv, best first; docs/tuning.md, "Supervised runs"):
ella: {k: 8, mu: 1, lambda: 1e-04}
tadell: {k: 8, mu: 1, lambda: 1e-04, rho_scale: 10}
go_mtl: {k: 8, mu: 1, lambda: 1e-04}
tademtl: {k: 8, mu: 1, lambda: 1e-04, rho_scale: 10}
# descriptor_ridge's ridge and weighting, chosen second on the tuning tasks
# (docs/tuning/synthetic_regression_ridge_grid.csv; docs/tuning.md, "Supervised runs"):
descriptor_ridge: {ridge: 0.01, gamma_weighted: true}
tune:
  k: [2, 4, 8]
  mu: [0.001, 0.01, 0.1, 1]
  lambda: [0.0001, 0.01, 1]
  methods: [ella, tadell, go_mtl, tademtl]
  rho_scale: [0.1, 1, 10]
