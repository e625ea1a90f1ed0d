"""TaDeLL on the London schools data, scored with scikit-learn's metrics.

Each school is a regression task (exam scores from student features); its
descriptor is the school-level information (data/README.md). A lifelong
stream over the training schools (half of each school's students train its
model, the other half score it), then zero-shot models for held-out schools
from their descriptors alone, against the pooled model (one ridge fit on
every training school's students) and each held-out school's own model.
The data options and the hyper-parameters (tadell: k, mu, lambda,
rho_scale; base: beta) are read from configs/school.yaml, and the
estimators follow the CLI's protocol: features standardised and the score
centred with the training schools' training rows, descriptors standardised
over the training schools.

It prints TaDeLL's mean r2 on the training schools beside each school's own
fit's, and the zero-shot scores against the pooled model's: on these data
the pooled model is the better zero-shot model for a new school, as in the
CLI's runs of configs/school.yaml.

    /usr/bin/python3 examples/school_tadell.py [--seed S] [--train N]

(with the package installed: docs/python.md, "Installing"; or with
PYTHONPATH=build/python from a build tree).
"""

import argparse
import os

import numpy as np
from sklearn.metrics import mean_squared_error, r2_score

from tadell import _tadell
from tadell import supervised as sup

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DATA = os.path.join(SOURCE, "data", "school.csv.gz")


def halves(rng, n):
    """A random half of n rows to train on and the rest to score on."""
    rows = rng.permutation(n)
    return np.sort(rows[: n // 2]), np.sort(rows[n // 2:])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--train", type=int, default=80, help="training schools (of 139)")
    args = parser.parse_args()

    # configs/school.yaml's data.csv section.
    data = sup.load_csv(file=DATA, problem="regression", task="school",
                        features=["x1..x3", "x6..x21"], target="score",
                        descriptor=["x22..x27", "mean(x4)", "mean(x5)"])
    rng = np.random.default_rng(args.seed)
    order = rng.permutation(len(data.tasks))
    train = [data.tasks[i] for i in order[: args.train]]
    test = [data.tasks[i] for i in order[args.train:]]
    rows = {t.name: halves(rng, len(t.y)) for t in data.tasks}

    # The lifelong stream: each training school once, in a random order; the
    # preprocessing comes from every training school's training half, the
    # descriptors' standardisation from the training schools (the CLI's).
    config = _tadell.load_yaml(os.path.join(SOURCE, "configs", "school.yaml"))
    o, beta = config["tadell"], config["base"]["beta"]
    tadell = sup.TaDeLLRegressor(k=o["k"], mu=o["mu"], lam=o["lambda"],
                                 rho_scale=o.get("rho_scale", 1.0), beta=beta,
                                 random_state=args.seed)
    tadell.fit([t.X[rows[t.name][0]] for t in train], [t.y[rows[t.name][0]] for t in train],
               tasks=[t.name for t in train], descriptors=[t.descriptor for t in train],
               stream=rng.permutation(args.train))

    learned, single = [], []
    for t in train:
        fit_rows, score_rows = rows[t.name]
        X, y = t.X[score_rows], t.y[score_rows]
        learned.append(r2_score(y, tadell.predict(X, task=t.name)))
        own = sup.SingleTaskRegressor(beta=beta).fit(t.X[fit_rows], t.y[fit_rows])
        single.append(r2_score(y, own.predict(X)))
        assert abs(learned[-1] - tadell.score(X, y, task=t.name)) < 1e-9  # score = r2_score
    print(f"TaDeLL on {len(train)} training schools ({tadell.L_.shape[1]} basis columns): "
          f"mean r2 {np.mean(learned):.3f} (each school alone: {np.mean(single):.3f})")

    pooled = sup.SingleTaskRegressor(beta=beta).fit(
        np.vstack([t.X[rows[t.name][0]] for t in train]),
        np.concatenate([t.y[rows[t.name][0]] for t in train]))
    print(f"\nzero-shot on {len(test)} held-out schools (scored on the same half of each):")
    print("  school  students   r2 TaDeLL  r2 pooled  r2 own model")
    scores = {"tadell": [], "pooled": [], "own": []}
    predictions = {"tadell": [], "pooled": []}
    truth = []
    for j, t in enumerate(test):
        fit_rows, score_rows = rows[t.name]
        X, y = t.X[score_rows], t.y[score_rows]
        zero_shot = tadell.zero_shot(t.descriptor)
        own = sup.SingleTaskRegressor(beta=beta).fit(t.X[fit_rows], t.y[fit_rows])
        for name, model in [("tadell", zero_shot), ("pooled", pooled), ("own", own)]:
            scores[name].append(r2_score(y, model.predict(X)))
        predictions["tadell"].append(zero_shot.predict(X))
        predictions["pooled"].append(pooled.predict(X))
        truth.append(y)
        if j < 8:
            print(f"  {t.name:>6}  {len(y):8d}  {scores['tadell'][-1]:10.3f}"
                  f"  {scores['pooled'][-1]:9.3f}  {scores['own'][-1]:12.3f}")
    y = np.concatenate(truth)
    mse = {name: mean_squared_error(y, np.concatenate(p)) for name, p in predictions.items()}
    for stat in (np.mean, np.median):
        print(f"  ... {stat.__name__} r2: TaDeLL {stat(scores['tadell']):.3f}, pooled "
              f"{stat(scores['pooled']):.3f}, own model {stat(scores['own']):.3f}")
    print(f"  MSE over all held-out students: TaDeLL {mse['tadell']:.2f}, pooled "
          f"{mse['pooled']:.2f}")


if __name__ == "__main__":
    main()
