"""Random calls of the module with bad inputs (run in a subprocess by test_errors.py).

Each call gets arguments drawn from a pool of wrong shapes, NaN and inf,
wrong types, out-of-range and unknown options, and tasks never seen. A call
may succeed or raise ValueError, KeyError or TypeError with a message; any
other exception fails, and a crash ends the process (the parent sees it).
Prints "fuzz_module: N calls, R raised" on success.
"""

import random
import sys

import numpy as np

import tadell

BAD = [None, "x", 3, -1, 0, 1.5, float("nan"), float("inf"), True, [], [1.0], [[1.0]],
       np.zeros(0), np.zeros(2), np.ones(3), np.full(2, np.nan), np.full(3, np.inf),
       np.zeros((2, 2)), np.eye(3), np.zeros((2, 2, 2)), {"a": 1}, object(), 2 ** 70,
       np.array(["a", "b"]), np.zeros(2, dtype=complex), np.zeros(2, dtype=np.int32)]


def bad(rng):
    return rng.choice(BAD)


def good_or_bad(rng, good):
    return good if rng.random() < 0.6 else bad(rng)


def options(rng):
    keys = ["k", "mu", "lambda", "init_scale", "rho", "rho_scale", "zero_shot_mu", "lasso",
            "nope", "tolerance", "max_iterations"]
    return {rng.choice(keys): bad(rng) for _ in range(rng.randint(0, 2))}


def calls(rng):
    """The call makers: each returns a thunk."""
    dom = tadell.Domain("sm")
    task = dom.task({"m": 1.0, "d": 0.1, "k": 2.0}, x0=[0.5, 0.0])
    learner = tadell.TaDeLL(2, 3, seed=1, k=2)
    learner.update(0, [0.5, -0.5], np.eye(2), [0.1, 0.2, 0.3])
    batch = tadell.GoMtl(2, k=2)
    g = lambda good: good_or_bad(rng, good)  # noqa: E731
    return [
        lambda: tadell.TaDeLL(g(2), g(3), seed=g(1), **options(rng)),
        lambda: tadell.PgElla(g(2), **options(rng)),
        lambda: tadell.TaDeMtl(g(2), g(3), **options(rng)),
        lambda: learner.update(g(1), g(np.ones(2)), g(np.eye(2)), g(np.ones(3))),
        lambda: learner.theta(g(0)),
        lambda: learner.zero_shot(g(np.ones(3))),
        lambda: batch.fit(g(np.ones((2, 2))), g(np.stack([np.eye(2)] * 2)), g(None)),
        lambda: tadell.lasso(g(np.eye(2)), g(np.ones(2)), g(0.1), **options(rng)),
        lambda: tadell.Domain(g("sm")),
        lambda: dom.task(g({"m": 1.0, "d": 0.1, "k": 2.0}), g([0.0, 0.0])),
        lambda: dom.step(g(task), g(np.zeros(2)), g(np.zeros(1))),
        lambda: dom.linearize(g(task)),
        lambda: dom.lqr_policy(g(task), g(0.1)),
        lambda: dom.simulate(g(task), g(np.zeros(2)), sigma=g(0.1), steps=g(10), seed=g(1)),
        lambda: dom.rollouts(g(task), g(np.zeros(2)), g(3), g(1), g((0, "x")),
                             **{rng.choice(["horizon", "sigma", "gamma", "bad"]): bad(rng)}),
        lambda: tadell.PolicyGradient(g(dom), g(task), **{rng.choice(
            ["learner", "sigma", "trajectories", "hessian", "horizon", "x"]): bad(rng)}),
        lambda: tadell.PolicyGradient(dom, task, trajectories=3, horizon=10).iterate(
            g(np.zeros(2)), g(1), g((0,))),
        lambda: tadell.enac(g(np.ones((4, 2))), g(np.ones(4))),
        lambda: tadell.reinforce(g(np.ones((4, 2))), g(np.ones(4))),
        lambda: tadell.hessian_gamma(g(np.eye(2)), g(4), g(0.5), g(1)),
        lambda: tadell.descriptor_map(g(dom), [g(task)], **{rng.choice(
            ["transform", "features", "constant", "x"]): bad(rng)}),
        lambda: tadell.learner_seed(g(1), g(0), "tadell"),
        lambda: tadell.lifelong_schedule(g(1), g(0), g(4)),
        lambda: tadell.results.load(g("/nonexistent")),
    ] + supervised_calls(rng, g)


def supervised_calls(rng, g):
    """tadell.supervised: its functions and estimators (a fitted one reused)."""
    sup = tadell.supervised
    X, y, labels = np.eye(3), np.ones(3), np.array([0.0, 1.0, 1.0])
    online = sup.TaDeLLClassifier(k=2).partial_fit(np.ones((4, 2)), [0, 1, 0, 1], 0, [0.5])
    batch = sup.TaDeMtlRegressor(k=1).fit([np.ones((3, 2))] * 2, [np.ones(3)] * 2,
                                          descriptors=[[0.0], [1.0]])
    pre = sup.fit_preprocess([X], [y], "regression")
    layout = np.column_stack([[0, 0, 1, 1, 2, 2], [0.5, 0.5, 1.0, 1.0, 2.0, 2.0],
                              np.arange(6.0), np.arange(6.0) ** 2])
    y6, labels6 = np.arange(6.0), np.array([0, 1, 0, 1, 1, 0])
    fitted_layout = sup.TaDeLLRegressor(k=1, descriptor_columns=[1]).fit(layout, y6)
    keys = ["k", "mu", "lam", "rho", "zero_shot_mu", "C", "beta", "base_tol", "random_state",
            "descriptor_constant", "lasso", "tol", "preprocess_features", "penalize_intercept",
            "task_column", "descriptor_columns", "descriptor_transform"]
    params = lambda: {rng.choice(keys): bad(rng) for _ in range(rng.randint(0, 2))}  # noqa: E731
    problem = lambda: g(rng.choice(["regression", "classification"]))  # noqa: E731
    return [
        lambda: sup.base_fit(g(X), g(y), problem(), **{rng.choice(
            ["beta", "c", "tolerance", "max_iterations", "x"]): bad(rng)}),
        lambda: sup.predict(g(X), g(np.ones(3)), problem()),
        lambda: sup.evaluate(g(X), g(labels), g(np.ones(3)), problem()),
        lambda: rng.choice([sup.rmse, sup.explained_variance, sup.auc, sup.accuracy])(
            g(labels), g(np.ones(3))),
        lambda: sup.learner_seed(g(1), g(0), "tadell", g(3), g(None)),
        lambda: sup.descriptor_features(g(np.eye(2)), g(np.ones((1, 2))), **{rng.choice(
            ["transform", "constant", "x"]): bad(rng)}),
        lambda: sup.load_csv(**{rng.choice(["file", "task", "features", "target", "problem",
                                            "standardize", "x"]): bad(rng)}),
        lambda: sup.TaDeLLRegressor(**params()).partial_fit(g(X), g(y), g(0), g(np.ones(2))),
        lambda: sup.EllaClassifier(**params()).fit([g(X)], [g(labels)], g(None)),
        lambda: sup.GoMtlRegressor(**params()).fit(g([X, X]), g([y, y]), g(None)),
        lambda: online.partial_fit(g(np.ones((2, 2))), g([0, 1]), g(1), g([1.0])),
        lambda: online.predict_proba(g(np.ones((2, 2))), task=g(0)),
        lambda: online.score(g(np.ones((2, 2))), g([0, 1]), task=g(0)),
        lambda: online.zero_shot(g([1.0])).predict(g(np.ones((2, 2)))),
        lambda: batch.zero_shot(g([0.5])).score(g(np.ones((3, 2))), g(np.ones(3))),
        lambda: batch.predict(g(np.ones((3, 2))), task=g(1)),
        lambda: online.set_params(**params()),
        lambda: sup.fit_preprocess(g([X]), g([y]), problem(), **{rng.choice(
            ["features", "target", "x"]): bad(rng)}),
        lambda: sup.apply_preprocess(pre, g(X), g(y)),
        lambda: sup.raw_model(g(pre), g(np.ones(3))),
        lambda: sup.constant_model(g([X]), g([labels]), problem()),
        lambda: sup.TaDeLLRegressor(descriptor_columns=g([1]), **params()).fit(g(layout), g(y6)),
        lambda: sup.GoMtlClassifier(task_column=g(0), **params()).fit(g(layout), g(labels6)),
        lambda: fitted_layout.predict(g(layout)),
    ]


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    rng = random.Random(int(sys.argv[2]) if len(sys.argv) > 2 else 23)
    makers = calls(rng)
    raised = 0
    for i in range(n):
        call = rng.choice(makers)
        try:
            call()
        except (ValueError, KeyError, TypeError) as e:
            if not str(e).strip():
                sys.exit(f"fuzz_module: call {i} raised {type(e).__name__} without a message")
            raised += 1
        except Exception as e:  # noqa: BLE001
            sys.exit(f"fuzz_module: call {i} raised {type(e).__name__}: {e}")
    print(f"fuzz_module: {n} calls, {raised} raised")


if __name__ == "__main__":
    main()
