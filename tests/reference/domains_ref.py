"""Independent reference implementation of docs/method.md, section 2, for all four domains:
`sm`, `cartpole`, `bicycle` and `quadrotor`.

Written from docs/method.md (not from the C++), in plain Python 3 with the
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

G = 9.81  # docs/method.md, sections 2.4-2.6: cart-pole, bicycle and quadrotor


def _sm_derivative(par, x, u):
    # docs/method.md, Eq. 13: pdot = v, vdot = (F - k p - d v) / m.
    p, v = x
    (force,) = u
    return [v, (force - par["k"] * p - par["d"] * v) / par["m"]]


def _sm_failed(x):
    return abs(x[0]) > 20.0


def _cartpole_derivative(par, x, u):
    # docs/method.md, Eq. 14: the two equations of motion, solved for (xdd, thdd) by Cramer's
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


def _bicycle_derivative(par, x, u):
    # docs/method.md, Eq. 16, the linear balance model: V = 20 m/s, Dm = m a h, J = m h^2,
    # Q = V^2 sin(lambda) - b g cos(lambda); lambda is given in degrees.
    phi, phidot = x
    torque, torque_rate = u
    m, a, h, b, c = par["m"], par["a"], par["h"], par["b"], par["c"]
    lam = math.radians(par["lambda"])
    v = 20.0
    dm = m * a * h
    j = m * h * h
    q = v * v * math.sin(lam) - b * G * math.cos(lam)
    a21 = -m * G * G * (b * h * math.cos(lam) - a * c * math.sin(lam)) / (j * q)
    a22 = -dm * v * G / (j * q)
    b21 = b * (v * v * h - a * c * G) / (j * a * c * q)
    b22 = dm * v * b / (j * a * c * m * q)
    return [phidot, a21 * phi + a22 * phidot + b21 * torque + b22 * torque_rate]


def _bicycle_failed(x):
    return abs(x[0]) > math.pi / 2


# docs/method.md, section 2.6: quadrotor constants.
QUAD_MASS = 0.65
QUAD_BT = 3.13e-5  # thrust factor b_t
QUAD_DT = 7.5e-7  # drag factor d_t
QUAD_JR = 6.5e-5  # rotor inertia Jr


def quadrotor_wr(u):
    """docs/method.md, Eq. 17: rotor speeds from the inverse mixing on top of hover thrust
    U1 = mass g, each W_i^2 clipped at 0; Wr = -W1 + W2 - W3 + W4."""
    u_roll, u_pitch, u_yaw = u
    u1 = QUAD_MASS * G
    sq = [
        u1 / (4 * QUAD_BT) + u_pitch / (2 * QUAD_BT) - u_yaw / (4 * QUAD_DT),
        u1 / (4 * QUAD_BT) - u_roll / (2 * QUAD_BT) + u_yaw / (4 * QUAD_DT),
        u1 / (4 * QUAD_BT) - u_pitch / (2 * QUAD_BT) - u_yaw / (4 * QUAD_DT),
        u1 / (4 * QUAD_BT) + u_roll / (2 * QUAD_BT) + u_yaw / (4 * QUAD_DT),
    ]
    w = [math.sqrt(v) if v > 0 else (v if math.isnan(v) else 0.0) for v in sq]
    return -w[0] + w[1] - w[2] + w[3]


def _quadrotor_derivative(par, x, u):
    # docs/method.md, Eq. 18 (Bouabdallah & Siegwart 2005); the angles' rates are the rates.
    _, _, _, rolld, pitchd, yawd = x
    u_roll, u_pitch, u_yaw = u
    ixx, iyy, izz, l = par["Ixx"], par["Iyy"], par["Izz"], par["l"]
    wr = quadrotor_wr(u)
    rolldd = pitchd * yawd * (iyy - izz) / ixx - (QUAD_JR / ixx) * pitchd * wr + (l / ixx) * u_roll
    pitchdd = rolld * yawd * (izz - ixx) / iyy + (QUAD_JR / iyy) * rolld * wr + (l / iyy) * u_pitch
    yawdd = rolld * pitchd * (ixx - iyy) / izz + u_yaw / izz
    return [rolld, pitchd, yawd, rolldd, pitchdd, yawdd]


def _quadrotor_failed(x):
    return abs(x[0]) > math.pi / 2 or abs(x[1]) > math.pi / 2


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
    "bicycle": {
        "state_names": ["phi", "phidot"],
        "action_names": ["T", "Tdot"],
        # lambda in degrees, as in the table of docs/method.md, section 2.5.
        "params": [("m", 10.0, 14.0), ("a", 0.2, 0.6), ("h", 0.4, 0.8), ("b", 1.0, 3.0),
                   ("c", 0.05, 0.1), ("lambda", 60.0, 80.0)],
        "dt": 0.01,
        "start_box": [(0.0, 1.0)] * 2,
        "derivative": _bicycle_derivative,
        "out_of_bounds": _bicycle_failed,
    },
    "quadrotor": {
        "state_names": ["roll", "pitch", "yaw", "rolldot", "pitchdot", "yawdot"],
        "action_names": ["u_roll", "u_pitch", "u_yaw"],
        "params": [("Ixx", 4.5e-3, 6.5e-3), ("Iyy", 4.2e-3, 5.2e-3), ("Izz", 1.5e-2, 2.1e-2),
                   ("l", 0.27, 0.30)],
        "dt": 0.01,
        "start_box": [(-0.5, 0.5)] * 3 + [(-1.0, 1.0)] * 3,
        "derivative": _quadrotor_derivative,
        "out_of_bounds": _quadrotor_failed,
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
    """docs/method.md, section 2.1: out of the domain's bounds, or not finite."""
    return not all(math.isfinite(v) for v in x) or DOMAINS[domain]["out_of_bounds"](x)


def norm(v):
    return math.sqrt(sum(c * c for c in v))


def linear_policy(domain, theta):
    """a = Theta x, theta action-major: theta[j*ds + i] = Theta(j, i) (docs/method.md, section 1)."""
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


def _solve(m, rhs):
    """m^-1 rhs for a small square m, by Gaussian elimination with partial pivoting."""
    n = len(m)
    aug = [list(m[i]) + list(rhs[i]) for i in range(n)]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(aug[r][col]))
        aug[col], aug[piv] = aug[piv], aug[col]
        for r in range(n):
            if r != col:
                f = aug[r][col] / aug[col][col]
                aug[r] = [vr - f * vc for vr, vc in zip(aug[r], aug[col])]
    return [[v / aug[i][i] for v in aug[i][n:]] for i in range(n)]


def lqr_theta(domain, par, action_cost=0.1, iterations=5000, tol=1e-12):
    """A stabilising gain: the discrete LQR (state cost I, action cost c_u I,
    docs/method.md, section 4.7) of the step map's Jacobian, by Riccati iteration until P
    stops changing (at most `iterations` times).
    Returns theta = vec(-K), action-major."""
    a, b = step_jacobians(domain, par)
    ds, da = len(a), len(b[0])
    q = [[1.0 if i == j else 0.0 for j in range(ds)] for i in range(ds)]
    p = [row[:] for row in q]
    at, bt = _transpose(a), _transpose(b)

    def gain(p):
        s = _matmul(bt, _matmul(p, b))
        s = [[s[i][j] + (action_cost if i == j else 0.0) for j in range(da)] for i in range(da)]
        return _solve(s, _matmul(bt, _matmul(p, a)))

    for _ in range(iterations):
        k = gain(p)
        closed = _matmul(b, k)
        closed = [[a[i][j] - closed[i][j] for j in range(ds)] for i in range(ds)]
        nxt = _matmul(at, _matmul(p, closed))
        nxt = [[q[i][j] + 0.5 * (nxt[i][j] + nxt[j][i]) for j in range(ds)] for i in range(ds)]
        change = max(abs(nxt[i][j] - p[i][j]) for i in range(ds) for j in range(ds))
        scale = max(abs(v) for row in p for v in row)
        p = nxt
        if change <= tol * scale:
            break
    k = gain(p)
    return [-k[j][i] for j in range(da) for i in range(ds)]
