family: supervised
name: landmine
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
    descriptor: []
    descriptor_file: data/landmine_tasks.csv
    descriptor_columns: [foliated]
    standardize: true
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
