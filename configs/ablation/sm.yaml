# The ablation of docs/reproduction.md, run by scripts/ablation.sh:
#   tadell sweep configs/sm.yaml --grid configs/ablation/sm.yaml \
#     'methods=[pg, tadell, sinapov]' 'experiments=[learning, zero_shot]'
# Each variant is a set of overrides of the shipped configs/sm.yaml; all
# share the seed, so the tasks and random streams are the same.
variants:
  # the first reproduction's PG settings and k, mu, lambda, no constant, rho_scale 1, Gamma by cost
  literal: {pg.sigma: 0.5, pg.learning_rate: 0.5, tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # stage 1's base learner
  literal+pg: {tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # the constant feature 30
  literal+constant: {pg.sigma: 0.5, pg.learning_rate: 0.5, tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, tadell.rho_scale: 1, pg.gamma_weight: cost}
  # rho_scale 900
  literal+rho: {pg.sigma: 0.5, pg.learning_rate: 0.5, tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, descriptor.constant: 0, pg.gamma_weight: cost}
  # Gamma normalised
  literal+normalized: {pg.sigma: 0.5, pg.learning_rate: 0.5, tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, descriptor.constant: 0, tadell.rho_scale: 1}
  # the authors' 5-step Gamma batch
  literal+hessian5: {pg.sigma: 0.5, pg.learning_rate: 0.5, tadell.k: 1, tadell.mu: 0.1, tadell.lambda: 0.001, descriptor.constant: 0, tadell.rho_scale: 1, pg.gamma_weight: cost, pg.hessian_horizon: 5}
  # every stage-1 and stage-2 pick
  shipped: {}
  # the shipped settings with the authors' 5-step Gamma batch
  shipped+hessian5: {pg.hessian_horizon: 5}
  # the shipped settings with the zero-shot guard chosen on the tuning tasks (docs/tuning.md,
  # version 0.4.0; docs/tuning/0.4.0/sm_zero_shot_guard.csv): the better of clip and shrink
  shipped+guard: {tadell.zero_shot_guard: clip}
