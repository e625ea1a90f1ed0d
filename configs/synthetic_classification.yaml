# Synthetic classification tasks with a known truth (docs/supervised.md,
# "Synthetic data"): labels from sigmoid(X theta(t)), theta(t) = L* s(t),
# phi(t) = D* s(t) + noise.
family: supervised
name: synthetic_classification
seed: 1
trials: 10
data:
  name: synthetic_classification
  source: synthetic
  synthetic:
    problem: classification
    tasks: 100
    samples: 200
    features: 10
    k: 4
    descriptor_dim: 8
    nonzeros: 2
    descriptor_noise: 0.1
split: {train: 0.5, tune: 0.2, samples: 0.5}
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest, descriptor_ridge,
  constant]
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
sample_efficiency: {n: [10, 20, 40, 100]}
tasks_seen: {fractions: [0.1, 0.25, 0.5, 1]}
# Chosen by `tadell tune configs/synthetic_classification.yaml` on the tuning tasks
# (docs/tuning/synthetic_classification_grid.csv, best first; docs/tuning.md, "Supervised runs"):
ella: {k: 8, mu: 0.1, lambda: 1e-04}
tadell: {k: 8, mu: 0.1, lambda: 1e-04, rho_scale: 1}
go_mtl: {k: 8, mu: 0.1, lambda: 1e-04}
tademtl: {k: 8, mu: 0.1, lambda: 1e-04, rho_scale: 1}
# descriptor_ridge's ridge and weighting, chosen second on the tuning tasks
# (docs/tuning/synthetic_classification_ridge_grid.csv; docs/tuning.md, "Supervised runs"):
descriptor_ridge: {ridge: 0.001, gamma_weighted: true}
tune:
  k: [2, 4, 8]
  mu: [0.0001, 0.001, 0.01, 0.1]
  lambda: [0.0001, 0.01, 1]
  methods: [ella, tadell, go_mtl, tademtl]
  rho_scale: [0.1, 1, 10]
