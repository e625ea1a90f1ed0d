# descriptor_ridge, the edge rule of docs/tuning.md ("Version 0.4.0"): the
# grid of descriptor_ridge.yaml with ridge 100 and 1000 added, for a domain
# whose best ridge was 10 (the bicycle):
#   tadell tune configs/bicycle.yaml --grid docs/tuning/grids/descriptor_ridge_round2.yaml \
#     'methods=[descriptor_ridge]' 'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
descriptor_ridge.ridge: [0, 0.0001, 0.001, 0.01, 0.1, 1, 10, 100, 1000]
descriptor_ridge.gamma_weighted: [false, true]
