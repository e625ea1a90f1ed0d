# Landmine detection (data/README.md): 14,820 radar image regions of 29
# fields, one classification task per field (mine or clutter); the
# descriptor of a field is its terrain type (data/landmine_tasks.csv: fields
# 1-15 highly foliated, 16-29 bare earth or desert). docs/supervised.md.
family: supervised
name: landmine
seed: 1
trials: 10
data:
  name: landmine
  source: csv
  csv:
    file: data/landmine.csv.gz
    problem: classification
    task: field
    features: [x1..x9]
    target: mine
    descriptor_file: data/landmine_tasks.csv
    descriptor_columns: [foliated]
# Feature standardisation and target centring, fitted on each fit's training
# rows (docs/supervised.md, "Preprocessing"):
preprocess: {features: standardize, target: center}
split: {train: 0.5, tune: 0.3, samples: 0.5}
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest, descriptor_ridge,
  constant]
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
sample_efficiency: {n: [10, 20, 40, 80]}
tasks_seen: {fractions: [0.25, 0.5, 0.75, 1]}
# Chosen by `tadell tune configs/landmine.yaml` on the tuning tasks
# (docs/tuning/landmine_grid.csv, best first; docs/tuning.md, "Supervised runs"):
ella: {k: 2, mu: 0.01, lambda: 1e-04}
tadell: {k: 2, mu: 0.01, lambda: 1e-04, rho_scale: 1}
go_mtl: {k: 2, mu: 0.01, lambda: 1e-04}
tademtl: {k: 2, mu: 0.01, lambda: 1e-04, rho_scale: 1}
base: {c: 0.1}
# descriptor_ridge's ridge and weighting, chosen second on the tuning tasks
# (docs/tuning/landmine_ridge_grid.csv; docs/tuning.md, "Supervised runs"):
descriptor_ridge: {ridge: 0.0001, gamma_weighted: true}
# The grid of `tadell tune configs/landmine.yaml` (docs/tuning.md,
# "Supervised runs"); its table is docs/tuning/landmine_grid.csv.
tune:
  k: [1, 2, 4]
  mu: [0.0001, 0.001, 0.01, 0.1]
  lambda: [0.0001, 0.01, 1]
  methods: [ella, tadell, go_mtl, tademtl]
  rho_scale: [0.1, 1, 10]
  c: [0.1, 1, 10]
