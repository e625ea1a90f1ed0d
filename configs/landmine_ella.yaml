# Our ELLA on the protocol of the public ELLA implementation's landmine
# example (Ruvolo & Eaton 2013; its ELLA.ipynb), so that the two can be
# compared (docs/supervised.md, "ELLA against the public implementation";
# scripts/ella_reference.py re-implements that code's algorithm and runs it
# on these very splits):
#   - k = 1 latent component, every field a training task, one pass over
#     the fields in their order (fields 1..29);
#   - logistic regression with C = 1 on the raw features (preprocess: none)
#     with a constant feature appended (ours always appends it), the penalty
#     on all of theta, the intercept's entry included (base.penalize_intercept);
#   - each field's samples split 50/50 into training and evaluation parts
#     (stratified by class here; the example's split is not), 10 trials;
#   - its mu = 1 and lam = 1e-5 on our scaling: its L update is ours
#     (lambda = lam = 1e-5); its sparse coding is scikit-learn's
#     Lasso(alpha = mu / (2 n_t)) on the d = 10 rows of D_t^(1/2) L, i.e.
#     ||theta_t - L s||^2_(D_t) + (d mu / n_t) ||s||_1, so our mu is
#     d mu / n_t = 10 / 255.5 = 0.0391 at the mean training part
#     n_t = 14820 / 29 / 2 = 255.5 (it varies from 222 to 345 over the
#     fields; one mu cannot match every field). Its D_t is our Gamma(t) but
#     for the penalty's part, I / (2 C) there and I / (2 C n_t) here.
family: supervised
name: landmine_ella
seed: 1
trials: 10
data:
  name: landmine
  source: csv
  csv:
    file: data/landmine.csv.gz
    problem: classification
    task: field
    features: [x1..x9]
    target: mine
    descriptor_file: data/landmine_tasks.csv
    descriptor_columns: [foliated]
split: {train: 1.0, tune: 0, samples: 0.5}
preprocess: {features: none, target: none}
base: {c: 1, penalize_intercept: true}
stream_order: data
passes: 1
ella: {k: 1, mu: 0.0391, lambda: 0.00001}
methods: [single_task, ella]
experiments: [learning]
