# Tuning stage 1 (docs/tuning.md): the base learner, scored by single-task PG.
#   tadell tune configs/quadrotor.yaml --grid docs/tuning/grids/quadrotor_pg.yaml tune.score=pg \
#     'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
pg.sigma: [0.0125, 0.025, 0.05, 0.1, 0.2]
pg.learning_rate: [0.0375, 0.075, 0.15, 0.3, 0.6]
