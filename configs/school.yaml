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
    features: [x1..x21]   # student-level and school-by-year attributes
    target: score
    descriptor: [x22..x27, mean(x4), mean(x5)]
    standardize: true
split: {train: 0.5, tune: 0.2, samples: 0.5}
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest]
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
sample_efficiency: {n: [5, 10, 20, 40]}
tasks_seen: {fractions: [0.1, 0.25, 0.5, 1]}
# The grid of `tadell tune configs/school.yaml` (docs/tuning.md, "Supervised
# runs"); its table is docs/tuning/school_grid.csv.
tune:
  k: [1, 2, 4, 8]
  mu: [0.01, 0.1, 1, 10]
  lambda: [0.0001, 0.01, 1]
  methods: [ella, tadell, go_mtl, tademtl]
  beta: [0.01, 0.1, 1]
