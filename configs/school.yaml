# London schools (data/README.md): exam scores of 15,362 students in 139
# schools, one regression task per school; the descriptor of a school is its
# school-level information (x22..x27, two one-hot groups of three) and its
# means of the school-by-year attributes x4 and x5. docs/supervised.md.
family: supervised
name: school
seed: 1
trials: 10
data:
  name: school
  source: csv
  csv:
    file: data/school.csv.gz
    problem: regression
    task: school
    # The attributes that vary within a school: the exam year (x1..x3) and
    # the student-level indicators (x6..x21). x4 and x5 are constant within
    # a school and year, so in a school of one year they duplicate the
    # intercept; their school means are in the descriptor instead.
    features: [x1..x3, x6..x21]
    target: score
    descriptor: [x22..x27, mean(x4), mean(x5)]
# Feature standardisation and target centring, fitted on each fit's training
# rows (docs/supervised.md, "Preprocessing"):
preprocess: {features: standardize, target: center}
split: {train: 0.5, tune: 0.2, samples: 0.5}
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest, descriptor_ridge,
  constant]
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
sample_efficiency: {n: [5, 10, 20, 40]}
tasks_seen: {fractions: [0.1, 0.25, 0.5, 1]}
# Chosen by `tadell tune configs/school.yaml` on the tuning tasks
# (docs/tuning/school_grid.csv, best first; docs/tuning.md, "Supervised runs"):
ella: {k: 4, mu: 1, lambda: 1e-04}
tadell: {k: 4, mu: 1, lambda: 1e-04, rho_scale: 1}
go_mtl: {k: 4, mu: 1, lambda: 1e-04}
tademtl: {k: 4, mu: 1, lambda: 1e-04, rho_scale: 1}
base: {beta: 0.1}
# descriptor_ridge's ridge and weighting, chosen second on the tuning tasks
# (docs/tuning/school_ridge_grid.csv; docs/tuning.md, "Supervised runs"):
descriptor_ridge: {ridge: 10, gamma_weighted: false}
# The grid of `tadell tune configs/school.yaml` (docs/tuning.md, "Supervised
# runs"); its table is docs/tuning/school_grid.csv.
tune:
  k: [1, 2, 4, 8]
  mu: [0.01, 0.1, 1, 10]
  lambda: [0.0001, 0.01, 1]
  methods: [ella, tadell, go_mtl, tademtl]
  rho_scale: [0.1, 1, 10]
  beta: [0.01, 0.1, 1]
