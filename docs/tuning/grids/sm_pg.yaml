# Tuning stage 1 (docs/tuning.md): the base learner, scored by single-task PG.
#   tadell tune configs/sm.yaml --grid docs/tuning/grids/sm_pg.yaml tune.score=pg \
#     'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
pg.sigma: [0.125, 0.25, 0.5, 1]
pg.learning_rate: [0.25, 0.5, 1, 2, 4]
