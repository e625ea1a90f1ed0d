# Tuning stage 1 (docs/tuning.md): the base learner, scored by single-task PG.
#   tadell tune configs/cartpole.yaml --grid docs/tuning/grids/cartpole_pg.yaml tune.score=pg \
#     'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
pg.theta_init: [[0, 0, 10, 2], [0, 0, 30, 6]]
pg.sigma: [0.5, 1, 2]
pg.learning_rate: [0.5, 1, 2, 4]
