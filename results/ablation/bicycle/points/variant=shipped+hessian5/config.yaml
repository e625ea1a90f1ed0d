name: "bicycle"  # run name; results go to results/<name>/ by default
seed: 1  # root random seed
trials: 7  # independent trials (task draws and schedules)
tuning: false  # run the protocol on the tuning tasks only: the first half as training tasks, the second as test tasks (for choosing hyper-parameters without touching the test tasks)
domain:  # the control domain
  name: "bicycle"  # domain
  horizon: 100  # steps per episode (H)
  action_cost: 0.1  # c_u in r = -||x_{h+1}|| - c_u ||a_h||
  fail_reward: -10  # reward of the failing step and every later step
  start: "per_task"  # per_task: episodes start at the task's x0 plus noise; box: fresh draw
  start_noise: 0.01  # std of the per-episode perturbation of x0
  start_box: []  # start-state box [[lo, hi], ...] per state; [] = the domain's
tasks:  # task counts per trial
  train: 40  # training tasks per trial
  tune: 20  # tuning tasks per trial
  test: 40  # test tasks per trial (zero-shot)
pg:  # policy-gradient base learner
  learner: "enac"  # base policy-gradient learner
  sigma: 0.125  # policy noise standard deviation (fixed, not learned)
  learning_rate: 0.5  # step size eta
  normalize_step: true  # scale each step to unit length before eta
  trajectories: 20  # episodes per PG iteration (N)
  gamma: 0.99  # discount inside the estimators
  theta_init: []  # initial policy for every method, action-major; [] means zeros
  hessian: "full"  # Hessian Gamma: full matrix or its diagonal
  hessian_ridge: 1e-06  # ridge added to Gamma, times mean(diag(Gamma))
  gamma_weight: "normalized"  # task weighting of Gamma: cost = as estimated (scale -sum r); normalized = unit mean diagonal per task
  hessian_horizon: 5  # steps of each episode of the Gamma batch; 0 = domain.horizon
session_iterations: 30  # PG iterations per lifelong presentation
evaluation:  # learning-curve evaluation
  iterations: 30  # PG iterations of each learning curve
  episodes: 20  # fresh episodes per reward measurement
warm_start:  # warm starts from zero-shot policies on the test tasks
  iterations: 30  # PG iterations of each warm-start curve
descriptor:  # task descriptor features phi(m)
  transform: "range"  # feature transform of the task parameters
  features: []  # task parameters used as descriptor features; [] = all
  constant: 30  # constant feature c appended to phi (an intercept for D); 0 = none
runtime:  # the runtime experiment (Figure 2)
  tasks: [5, 10, 20, 30, 40]  # numbers of training tasks to time (each a whole number <= tasks.train)
pg_ella:  # PG-ELLA options
  k: 1  # basis size (latent components)
  mu: 1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 0.001  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
tadell:  # TaDeLL options
  k: 1  # basis size (latent components)
  mu: 1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 0.001  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  rho: auto  # descriptor weight: auto = mean(diag(Gamma(t))), or a number
  rho_scale: 1  # multiplier on rho(t), auto or fixed: rho(t) = rho_scale * rho
  zero_shot_mu: auto  # mu of the zero-shot LASSO: auto = mu / mean(rho(t)), or a number
  zero_shot_guard: "none"  # keep the zero-shot code in the training codes' box: none (Alg. 2), clip, or shrink toward the nearest training code
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
go_mtl:  # GO-MTL options
  k: 1  # basis size (latent components)
  mu: 1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 0.001  # ridge lambda on the bases
  init_scale: 1  # std of the random initial bases
  lasso:  # sparse-coding solver
    tolerance: 1e-12  # coordinate-descent tolerance (relative)
    max_iterations: 100000  # coordinate-descent sweeps at most
  tolerance: 1e-08  # stop when the objective's relative decrease is below this
  max_iterations: 100  # alternations (codes, then bases) at most
tademtl:  # TaDeMTL options
  k: 1  # basis size (latent components)
  mu: 1  # sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)
  lambda: 0.001  # ridge lambda on the bases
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
sinapov:  # Sinapov et al. options
  pg_iterations: 10  # PG iterations of each transferability probe
  ridge: 0.001  # ridge of the transferability regression
  holdout_fraction: 0.2  # fraction of pairs held out to report R^2
descriptor_ridge:  # the direct descriptor-to-policy ridge regression
  ridge: 10  # ridge weight on W (the intercept column is not penalised)
  gamma_weighted: false  # weight each task's residual by its Gamma(t) (false: unweighted least squares)
tune:  # the k, mu, lambda grid of `tadell tune` (docs/tuning.md)
  k: [1, 7]  # basis sizes k to try (whole numbers); [] = keep each method's k
  mu: [1]  # sparsity weights mu to try; [] = keep each method's mu
  lambda: [0.1, 0.001]  # ridge weights lambda to try; [] = keep each method's lambda
  methods: [pg_ella, tadell, go_mtl, tademtl]  # methods whose k, mu, lambda every grid point sets
  trials: 3  # trials per grid point; 0 = the config's trials
  score: "combined"  # combined: the mean of every method's learning, zero-shot and warm-start numbers; pg: single-task PG's mean learning curve (tuning the base learner)
methods: [pg, tadell, sinapov]  # methods to compare
lqr: true  # also evaluate the discrete LQR controller of each task's linearisation (method lqr: iteration 0 rows of curves.csv, zero_shot.csv rows; a reference, not a learner)
studies:  # the appendix studies (experiments feature_subsets, train_tasks)
  methods: [tadell, tademtl]  # zero-shot learners of the appendix studies
  train_tasks: [10, 20, 30, 40]  # numbers of training tasks of the train_tasks study (whole numbers <= tasks.train)
  subset_k: "auto"  # basis size k of each feature_subsets learner: auto = |subset| + 1, keep = the method's k
experiments: [learning, zero_shot]  # experiments to run
