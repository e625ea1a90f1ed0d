# The ablation of docs/reproduction.md, run by scripts/ablation.sh:
#   tadell sweep configs/cartpole.yaml --grid configs/ablation/cartpole.yaml \
#     'methods=[pg, tadell, sinapov]' 'experiments=[learning, zero_shot]'
# Each variant is a set of overrides of the shipped configs/cartpole.yaml; all
# share the seed, so the tasks and random streams are the same.
variants:
  # the first reproduction's PG settings and k, mu, lambda, no constant, rho_scale 1, Gamma by cost
  literal: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # stage 1's base learner
  literal+pg: {tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # stage 2's k, mu, lambda
  literal+kml: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # the constant feature 30
  literal+constant: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # rho_scale 900
  literal+rho: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, descriptor.constant: 0, pg.gamma_weight: cost}
  # Gamma normalised
  literal+normalized: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, descriptor.constant: 0, tadell.rho_scale: 1}
  # the authors' 5-step Gamma batch
  literal+hessian5: {pg.theta_init: [0, 0, 10, 2], pg.sigma: 1, pg.learning_rate: 1, tadell.k: 3, tadell.mu: 100, tadell.lambda: 100, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost, pg.hessian_horizon: 5}
  # every stage-1 and stage-2 pick
  shipped: {}
  # the shipped settings with the authors' 5-step Gamma batch
  shipped+hessian5: {pg.hessian_horizon: 5}
  # the shipped settings with the zero-shot guard chosen on the tuning tasks (docs/tuning.md,
  # version 0.4.0; docs/tuning/0.4.0/cartpole_zero_shot_guard.csv): the better of clip and shrink
  shipped+guard: {tadell.zero_shot_guard: clip}
