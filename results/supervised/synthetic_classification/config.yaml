family: "supervised"  # problem family: supervised (docs/supervised.md)
name: "synthetic_classification"  # run name; results go to results/<name>/ by default
seed: 1  # root random seed
trials: 10  # independent trials (task and sample splits, stream order)
tuning: false  # run on the tuning tasks only: the first half as training tasks, the second as test tasks
data:  # the tasks: their data and descriptors
  name: "synthetic_classification"  # the data set's name (summary.json's domain)
  source: "synthetic"  # synthetic: the generator of docs/supervised.md; csv: a CSV file
  synthetic:  # the synthetic generator (source: synthetic)
    problem: "classification"  # regression or classification
    tasks: 100  # number of tasks T
    samples: 200  # samples per task
    features: 10  # features d (plus the constant feature)
    k: 4  # columns of the true bases L* and D*
    descriptor_dim: 8  # descriptor entries dm
    nonzeros: 2  # nonzero entries of each true code s(t) (<= k)
    noise: 0.1  # std of the target noise (regression)
    descriptor_noise: 0.1  # std of the Gaussian noise on phi(t)
  csv:  # the CSV file (source: csv)
    file: ""  # the data file (.csv or .csv.gz), relative to the current directory
    problem: "regression"  # regression or classification (target 0/1)
    task: ""  # the column naming each row's task
    features: []  # feature columns; a1..a9 stands for a1, a2, ..., a9
    target: ""  # the target column
    descriptor: []  # descriptor entries: a column constant within each task, mean(c), std(c), min(c), max(c), or rows (the task's sample count)
    descriptor_file: ""  # optional CSV with one row per task, keyed by the column named as `task`; "" = none
    descriptor_columns: []  # descriptor columns of descriptor_file
    min_samples: 10  # fewest rows a task may have
split:  # task and sample splits of every trial
  train: 0.5  # share of the tasks that are training tasks
  tune: 0.2  # share of the tasks that are tuning tasks (the rest are test tasks)
  samples: 0.5  # share of each task's samples in its training part (stratified by class); the rest evaluates
descriptor:  # the descriptor features phi(m)
  transform: "standardize"  # standardize: (m - mean) / std over the trial's training tasks; raw: m
  constant: 1  # constant feature c appended to phi (an intercept for D); 0 = none
preprocess:  # feature and target transforms fitted on each fit's training rows (docs/supervised.md)
  features: "standardize"  # standardize: z-score each feature with the fit's training rows' mean and s.d.; none
  target: "center"  # regression target: center (minus the training rows' mean), standardize (also divided by their s.d.) or none
base:  # the single-task base learner (ridge or L2-logistic regression)
  beta: 0.001  # ridge weight of the regression base learner (mean-loss scale)
  c: 1  # inverse penalty C of the logistic base learner (as in scikit-learn)
  tolerance: 1e-10  # Newton's method stops at gradient norm <= tolerance
  max_iterations: 100  # Newton steps at most (logistic base learner)
  penalize_intercept: false  # penalise the intercept entry too (the public ELLA code's penalty); false: unpenalised
passes: 1  # presentations of each training task in the lifelong stream
stream_order: "random"  # random: each pass in a fresh random order; data: in the data's task order
ella:  # ELLA options (the online learner without descriptors)
  k: 8  # basis size (latent components)
  mu: 0.1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 1e-04  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
tadell:  # TaDeLL options
  k: 8  # basis size (latent components)
  mu: 0.1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 1e-04  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  rho: auto  # descriptor weight: auto = mean(diag(Gamma(t))), or a number
  rho_scale: 1  # multiplier on rho(t), auto or fixed: rho(t) = rho_scale * rho
  zero_shot_mu: auto  # mu of the zero-shot LASSO: auto = mu / mean(rho(t)), or a number
  zero_shot_guard: "none"  # keep the zero-shot code in the training codes' box: none (Alg. 2), clip, or shrink toward the nearest training code
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
go_mtl:  # GO-MTL options
  k: 8  # basis size (latent components)
  mu: 0.1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 1e-04  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
  tolerance: 1e-08  # stop when the objective's relative decrease is below this
  max_iterations: 100  # alternations (codes, then bases) at most
tademtl:  # TaDeMTL options
  k: 8  # basis size (latent components)
  mu: 0.1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 1e-04  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  rho: auto  # descriptor weight: auto = mean(diag(Gamma(t))), or a number
  rho_scale: 1  # multiplier on rho(t), auto or fixed: rho(t) = rho_scale * rho
  zero_shot_mu: auto  # mu of the zero-shot LASSO: auto = mu / mean(rho(t)), or a number
  zero_shot_guard: "none"  # keep the zero-shot code in the training codes' box: none (Alg. 2), clip, or shrink toward the nearest training code
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
  tolerance: 1e-08  # stop when the objective's relative decrease is below this
  max_iterations: 100  # alternations (codes, then bases) at most
descriptor_ridge:  # the direct descriptor-to-model ridge regression (zero-shot baseline)
  ridge: 0.001  # ridge weight on W (the intercept column is not penalised)
  gamma_weighted: true  # weight each task's residual by its Gamma(t) (false: unweighted least squares)
sample_efficiency:  # the sample_efficiency experiment
  n: [10, 20, 40, 100]  # training samples per task (whole numbers >= 2, increasing)
tasks_seen:  # the tasks_seen experiment
  fractions: [0.1, 0.25, 0.5, 1]  # shares of the training tasks seen (the first of the stream; at least 1 task)
tune:  # the k, mu, lambda grid of `tadell tune` (docs/tuning.md)
  k: [2, 4, 8]  # basis sizes k to try (whole numbers); [] = keep each method's k
  mu: [1e-04, 0.001, 0.01, 0.1]  # sparsity weights mu to try; [] = keep each method's mu
  lambda: [1e-04, 0.01, 1]  # ridge weights lambda to try; [] = keep each method's lambda
  methods: [ella, tadell, go_mtl, tademtl]  # methods whose k, mu, lambda every grid point sets
  beta: []  # base.beta values to try (regression); [] = keep the config's
  c: []  # base.c values to try (classification); [] = keep the config's
  rho_scale: [0.1, 1, 10]  # rho_scale values to try for tadell and tademtl (the descriptor coupling); [] = keep the config's
  trials: 0  # trials per grid point; 0 = the config's trials
methods: [single_task, ella, tadell, go_mtl, tademtl, pooled, mean, nearest, descriptor_ridge, constant]  # methods to compare
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]  # experiments to run
