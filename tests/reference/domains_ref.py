"""Independent reference implementation of SPEC section 2 for `sm` and `cartpole`.

Written from the SPEC text (not from the C++), in plain Python 3 with the
standard library only, so that `tadell simulate` can be checked against a
second implementation of the same maths:

* classic RK4 at step dt with the action held constant over the step
  (zero-order hold);
* reward after applying a_h in x_h: r_h = -||x_{h+1}||_2 - c_u ||a_h||_2;
* failure: when x_{h+1} leaves the domain's bounds or is not finite, step h
  and every later step of the horizon earn r_fail.

The trajectory layout is the one `tadell simulate` prints (lib/domains/domain.h,
Trajectory; lib/experiment/simulate.h): row h holds t = h * dt, x_h, a_h, r_h;
after a failure at step f, rows f+1.. hold the first out-of-bounds state
x_{f+1}, a NaN action (none was applied) and r_fail.
"""

import math

G = 9.81  # SPEC section 2, cart-pole


def _sm_derivative(par, x, u):
    # SPEC 2: pdot = v, vdot = (F - k p - d v) / m.
    p, v = x
    (force,) = u
    return [v, (force - par["k"] * p - par["d"] * v) / par["m"]]


def _sm_failed(x):
    return abs(x[0]) > 20.0


def _cartpole_derivative(par, x, u):
    # SPEC 2: the two equations of motion, solved for (xdd, thdd) by Cramer's
    # rule. I = m_p l^2 / 3 is the pole's inertia about its centre.
    _, xdot, th, thdot = x
    (force,) = u
    m_c, m_p, l, d = par["m_c"], par["m_p"], par["l"], par["d"]
    inertia = m_p * l * l / 3.0
    # [a11 a12; a21 a22] [xdd; thdd] = [b1; b2]
    a11 = m_c + m_p
    a12 = m_p * l * math.cos(th)
    a21 = m_p * l * math.cos(th)
    a22 = inertia + m_p * l * l
    b1 = force - d * xdot + m_p * l * thdot * thdot * math.sin(th)
    b2 = m_p * G * l * math.sin(th)
    det = a11 * a22 - a12 * a21
    xdd = (b1 * a22 - a12 * b2) / det
    thdd = (a11 * b2 - a21 * b1) / det
    return [xdot, xdd, thdot, thdd]


def _cartpole_failed(x):
    return abs(x[0]) > 5.0 or abs(x[2]) > math.pi / 2


DOMAINS = {
    "sm": {
        "state_names": ["p", "v"],
        "action_names": ["F"],
        "params": [("m", 0.5, 5.0), ("d", 0.01, 0.2), ("k", 1.0, 10.0)],
        "dt": 0.05,
        "start_box": [(0.0, 2.0)] * 2,
        "derivative": _sm_derivative,
        "out_of_bounds": _sm_failed,
    },
    "cartpole": {
        "state_names": ["x", "xdot", "th", "thdot"],
        "action_names": ["F"],
        "params": [("m_c", 0.5, 1.5), ("m_p", 0.1, 0.2), ("l", 0.2, 0.8), ("d", 0.01, 0.09)],
        "dt": 0.05,
        "start_box": [(0.0, math.pi / 6)] * 4,
        "derivative": _cartpole_derivative,
        "out_of_bounds": _cartpole_failed,
    },
}


def _axpy(a, x, y):
    """y + a x for lists."""
    return [yi + a * xi for xi, yi in zip(x, y)]


def rk4_step(domain, par, x, u):
    """One classic RK4 step of length dt with u held constant."""
    f = DOMAINS[domain]["derivative"]
    dt = DOMAINS[domain]["dt"]
    k1 = f(par, x, u)
    k2 = f(par, _axpy(dt / 2, k1, x), u)
    k3 = f(par, _axpy(dt / 2, k2, x), u)
    k4 = f(par, _axpy(dt, k3, x), u)
    return [xi + dt / 6 * (a + 2 * b + 2 * c + e) for xi, a, b, c, e in zip(x, k1, k2, k3, k4)]


def failed(domain, x):
    """SPEC 2: out of the domain's bounds, or not finite."""
    return not all(math.isfinite(v) for v in x) or DOMAINS[domain]["out_of_bounds"](x)


def norm(v):
    return math.sqrt(sum(c * c for c in v))


def linear_policy(domain, theta):
    """a = Theta x with theta action-major: theta[j*ds + i] = Theta(j, i) (SPEC 1)."""
    ds = len(DOMAINS[domain]["state_names"])
    da = len(DOMAINS[domain]["action_names"])
    assert len(theta) == ds * da

    def act(_, x):
        return [sum(theta[j * ds + i] * x[i] for i in range(ds)) for j in range(da)]

    return act


def action_list_policy(actions):
    return lambda h, _: list(actions[h])


def simulate(domain, par, x0, policy, steps, action_cost=0.1, fail_reward=-10.0):
    """Rows (t, state, action, reward), exactly `steps` of them, and the failing
    step (or -1)."""
    spec = DOMAINS[domain]
    da = len(spec["action_names"])
    x = list(x0)
    rows = []
    fail_step = -1
    for h in range(steps):
        t = h * spec["dt"]
        if fail_step >= 0:
            rows.append((t, list(x), [math.nan] * da, fail_reward))
            continue
        a = policy(h, x)
        nxt = rk4_step(domain, par, x, a)
        if failed(domain, nxt):
            rows.append((t, list(x), list(a), fail_reward))
            fail_step = h
        else:
            rows.append((t, list(x), list(a), -norm(nxt) - action_cost * norm(a)))
        x = nxt  # after a failure: the first out-of-bounds state, kept
    return rows, fail_step


def step_jacobians(domain, par, h=1e-6):
    """Central differences of the RK4 step map at the origin: (A_d, B_d)."""
    spec = DOMAINS[domain]
    ds, da = len(spec["state_names"]), len(spec["action_names"])
    zx, zu = [0.0] * ds, [0.0] * da
    a = [[0.0] * ds for _ in range(ds)]
    b = [[0.0] * da for _ in range(ds)]
    for i in range(ds):
        e = [h if k == i else 0.0 for k in range(ds)]
        plus = rk4_step(domain, par, e, zu)
        minus = rk4_step(domain, par, [-c for c in e], zu)
        for r in range(ds):
            a[r][i] = (plus[r] - minus[r]) / (2 * h)
    for j in range(da):
        e = [h if k == j else 0.0 for k in range(da)]
        plus = rk4_step(domain, par, zx, e)
        minus = rk4_step(domain, par, zx, [-c for c in e])
        for r in range(ds):
            b[r][j] = (plus[r] - minus[r]) / (2 * h)
    return a, b


def _matmul(p, q):
    return [[sum(p[i][k] * q[k][j] for k in range(len(q))) for j in range(len(q[0]))] for i in range(len(p))]


def _transpose(p):
    return [list(r) for r in zip(*p)]


def lqr_theta(domain, par, action_cost=0.1, iterations=400):
    """A stabilising gain for single-input domains: the discrete LQR (state cost
    I, action cost c_u, SPEC section 7) of the step map's Jacobian, by Riccati
    iteration (400 iterations reach a fixed point on these domains).
    Returns theta = vec(-K), action-major."""
    a, b = step_jacobians(domain, par)
    ds = len(a)
    assert len(b[0]) == 1, "scalar-input LQR only"
    q = [[1.0 if i == j else 0.0 for j in range(ds)] for i in range(ds)]
    p = [row[:] for row in q]
    at, bt = _transpose(a), _transpose(b)
    k = [[0.0] * ds]
    for _ in range(iterations):
        pa = _matmul(p, a)
        s = action_cost + _matmul(bt, _matmul(p, b))[0][0]
        k = [[v / s for v in _matmul(bt, pa)[0]]]
        closed = [[a[i][j] - b[i][0] * k[0][j] for j in range(ds)] for i in range(ds)]
        p = _matmul(at, _matmul(p, closed))
        p = [[q[i][j] + 0.5 * (p[i][j] + p[j][i]) for j in range(ds)] for i in range(ds)]
    return [-v for v in k[0]]
