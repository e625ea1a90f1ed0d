# Tuning stage 2 (docs/tuning.md): the lifelong and batch learners, scored by every method.
#   tadell tune configs/quadrotor.yaml --grid docs/tuning/grids/quadrotor_learners.yaml tune.trials=3 \
#     'tune.k=[2, 5]' 'tune.mu=[1]' 'tune.lambda=[10, 0.001]'
# (k: the config's and dm + 1; mu: the config's and 1; lambda: the config's and 0.001.)
descriptor.constant: [0, 30]
tadell.rho_scale,tademtl.rho_scale: [1, 30, 900]
pg.gamma_weight: [cost, normalized]
