family: supervised
name: school
trials: 10
data:
  name: school
  source: csv
  csv:
    file: data/school.csv.gz
    problem: regression
    task: school
    features: [x1..x21]
    target: score
    descriptor: [x22..x27, mean(x4), mean(x5)]
    standardize: true
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
