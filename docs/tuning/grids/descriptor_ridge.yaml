# descriptor_ridge on the tuning tasks (docs/tuning.md, "Version 0.4.0"):
#   tadell tune configs/<domain>.yaml --grid docs/tuning/grids/descriptor_ridge.yaml \
#     'methods=[descriptor_ridge]' 'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
descriptor_ridge.ridge: [0, 0.0001, 0.001, 0.01, 0.1, 1, 10]
descriptor_ridge.gamma_weighted: [false, true]
