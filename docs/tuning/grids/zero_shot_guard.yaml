# The zero-shot guard of TaDeLL and TaDeMTL on the tuning tasks (docs/tuning.md, "Version 0.4.0"):
#   tadell tune configs/<domain>.yaml --grid docs/tuning/grids/zero_shot_guard.yaml \
#     'methods=[tadell, tademtl]' 'tune.k=[]' 'tune.mu=[]' 'tune.lambda=[]' tune.trials=0
tadell.zero_shot_guard,tademtl.zero_shot_guard: [none, clip, shrink]
