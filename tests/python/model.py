"""An independent NumPy implementation of the controller, written from the specification's
equations (rotation matrices, traces and vee maps as printed), not from the C++."""

from __future__ import annotations

import numpy as np

E1 = np.array([1.0, 0.0])
E2 = np.array([0.0, 1.0])
J = np.array([[0.0, -1.0], [1.0, 0.0]])  # hat(1)


def rot(theta: float) -> np.ndarray:
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


def vee(m: np.ndarray) -> float:
    """Inverse of hat on so(2): the (1, 0) entry of a skew-symmetric matrix."""
    assert abs(m[0, 0]) + abs(m[1, 1]) + abs(m[0, 1] + m[1, 0]) < 1e-9 * (1 + abs(m).max()), "not skew"
    return m[1, 0]


def tracker(X, R, Xd, Xd_dot, Xd_ddot, delta_hat, delta_rate_hat, KP, kr):
    """Eqs. (3), (8), (9)-(11). Returns a dict with v, r, u, u_dot, e_R, tr, r_d."""
    u = -KP @ (X - Xd) - delta_hat + Xd_dot                      # (8)
    v = u @ (R @ E1)                                             # (3)
    norm = np.linalg.norm(u)
    Rd = np.column_stack([u, J @ u]) / norm                      # (3)
    Rt = Rd.T @ R
    e_R = vee(0.5 * (Rt - Rt.T))                                 # (9)
    tr = np.trace(Rt)
    u_dot = -KP @ (v * (R @ E1) + delta_hat - Xd_dot) - delta_rate_hat + Xd_ddot
    # r_d = (R_dᵀ Ṙ_d)^∨ with Ṙ_d differentiated from R_d = [u, Ju]/‖u‖.
    norm_dot = u @ u_dot / norm
    Rd_dot = np.column_stack([u_dot, J @ u_dot]) / norm - Rd * norm_dot / norm
    r_d = vee(Rd.T @ Rd_dot)
    r = r_d - kr / 2 * tr / (1 + tr**2) * e_R                    # (11)
    return {"v": v, "r": r, "u": u, "u_dot": u_dot, "e_R": e_R, "tr": tr, "r_d": r_d}


def one_way_tracker(X, R, Xd, Xd_dot, Xd_ddot, delta_hat, delta_rate_hat, KP, kr):
    """The forward-only law, characterised without its closed form: v = max(0, uᵀ R e1), and
    the heading feedback the running maximum of the paper's, sign(θ̃) max over 0 ≤ φ ≤ |θ̃| of
    k_r cos φ sin φ / (1 + 4 cos² φ) (found numerically), so that it never falls as |θ̃| grows.
    Returns a dict with v, r, r_d, feedback."""
    from scipy.optimize import minimize_scalar

    u = -KP @ (X - Xd) - delta_hat + Xd_dot
    v = max(0.0, u @ (R @ E1))
    u_dot = -KP @ (v * (R @ E1) + delta_hat - Xd_dot) - delta_rate_hat + Xd_ddot
    r_d = (u[0] * u_dot[1] - u[1] * u_dot[0]) / (u @ u)
    Rd = np.column_stack([u, J @ u]) / np.linalg.norm(u)
    Rt = Rd.T @ R
    error = np.arctan2(vee(0.5 * (Rt - Rt.T)), np.trace(Rt) / 2)  # θ̃ in (−π, π]

    def paper(phi):
        return kr * np.cos(phi) * np.sin(phi) / (1 + 4 * np.cos(phi) ** 2)

    size = abs(error)
    best = paper(size)
    if size > 0:
        inner = minimize_scalar(lambda phi: -paper(phi), bounds=(0.0, size), method="bounded",
                                options={"xatol": 1e-12})
        best = max(best, -inner.fun)
    feedback = best if error >= 0 else -best
    return {"v": v, "r": r_d - feedback, "r_d": r_d, "feedback": feedback}


def estimator_rates(eta, X, commanded_velocity, G1, G2):
    """η̇ of eq. (6) with β1 = −Γ1 X, β2 = −Γ2 X (∂β/∂X = −Γ)."""
    eta1, eta2 = eta[:2], eta[2:]
    beta1, beta2 = -G1 @ X, -G2 @ X
    eta1_dot = eta2 - beta2 + (-G1) @ (commanded_velocity + eta1 - beta1)
    eta2_dot = (-G2) @ (commanded_velocity + eta1 - beta1)
    return np.concatenate([eta1_dot, eta2_dot])


def slip(v, R, dx=0.1, dy=0.1):
    """The paper's δ = |v| diag(δx, δy) R e2."""
    return abs(v) * np.diag([dx, dy]) @ (R @ E2)


def closed_loop_rhs(t, state, reference, KP, kr, G1, G2, disturbance):
    """State (x, y, θ, η1, η2). reference(t) -> (X_d, Ẋ_d, Ẍ_d)."""
    X, theta, eta = state[:2], state[2], state[3:]
    R = rot(theta)
    Xd, Xd_dot, Xd_ddot = reference(t)
    delta_hat = eta[:2] + G1 @ X
    delta_rate_hat = eta[2:] + G2 @ X
    out = tracker(X, R, Xd, Xd_dot, Xd_ddot, delta_hat, delta_rate_hat, KP, kr)
    v, r = out["v"], out["r"]
    commanded = v * (R @ E1)
    delta = disturbance(v, R)
    return np.concatenate([commanded + delta, [r], estimator_rates(eta, X, commanded, G1, G2)])


# The paper's references, from Tables 1 and 2, each as a list of (start, stop, f(t)).

def square_pieces(A=0.15):
    z = np.zeros(2)
    return [
        (0.0, 30.0, lambda t: (np.array([A * t, 0.0]), np.array([A, 0.0]), z)),
        (30.0, 60.0, lambda t: (np.array([30 * A, A * (t - 30)]), np.array([0.0, A]), z)),
        (60.0, 90.0, lambda t: (np.array([A * (90 - t), 30 * A]), np.array([-A, 0.0]), z)),
        (90.0, 120.0, lambda t: (np.array([0.0, A * (120 - t)]), np.array([0.0, -A]), z)),
    ]


def parabola_pieces(A=0.05, B=0.001):
    return [
        (0.0, 50.0, lambda t: (np.array([A * t, B * t * t]), np.array([A, 2 * B * t]), np.array([0.0, 2 * B]))),
        (50.0, 100.0, lambda t: (np.array([100 * A - A * t, B * (100 - t) ** 2]),
                                 np.array([-A, -2 * B * (100 - t)]), np.array([0.0, 2 * B]))),
    ]


def extended_u(X, theta, Xd, Xd_dot, drift, c, k=0.0):
    """u = u0 − |v| R c with (1 + k) v = uᵀ R e1 (the robot delivers (1 + k) v along its
    heading), solved by fixed-point iteration (it contracts for |c_x| < 1 + k), not by the C++'s
    closed form. Returns (u, v)."""
    R = rot(theta)
    u0 = -0.7 * (X - Xd) - drift + Xd_dot
    v = u0 @ (R @ E1) / (1 + k)
    for _ in range(200):
        v = (u0 - abs(v) * (R @ c)) @ (R @ E1) / (1 + k)
    return u0 - abs(v) * (R @ c), v


def extended_tracker(X, theta, Xd, Xd_dot, Xd_ddot, drift, drift_rate, c, b0, b1, s=0.0, kr=2.5, eps=1e-6, k=0.0):
    """The law beyond the paper's model (K_P = 0.7 I), with u̇ taken by central differences of
    extended_u along the predicted motion (Ẋ = (1 + k) v R e1 + δ_w + |v| R c, θ̇ = ρ, the reference and
    the drift moving), and the fixed point ρ = r_d(ρ) − feedback solved from two evaluations:
    r_d is affine in ρ. The command r turns the heading at ρ = (1 + s) r + b0 + b1 v."""
    u, v = extended_u(X, theta, Xd, Xd_dot, drift, c, k)
    R = rot(theta)
    velocity = (1 + k) * v * (R @ E1) + drift + abs(v) * (R @ c)

    def u_dot(rho):
        def at(dt):
            return extended_u(X + dt * velocity, theta + dt * rho, Xd + dt * Xd_dot, Xd_dot + dt * Xd_ddot,
                              drift + dt * drift_rate, c, k)[0]
        return (at(eps) - at(-eps)) / (2 * eps)

    def r_d(rho):
        ud = u_dot(rho)
        return (u[0] * ud[1] - u[1] * ud[0]) / (u @ u)

    Rd = np.column_stack([u, J @ u]) / np.linalg.norm(u)
    Rt = Rd.T @ R
    e_R, tr = vee(0.5 * (Rt - Rt.T)), np.trace(Rt)
    feedback = kr / 2 * tr / (1 + tr**2) * e_R
    a0, a1 = r_d(0.0), r_d(1.0) - r_d(0.0)
    rho = (a0 - feedback) / (1 - a1)          # ρ = a0 + a1 ρ − feedback
    return {"v": v, "r": (rho - b0 - b1 * v) / (1 + s), "u": u, "r_d": rho + feedback, "u_dot": u_dot(rho)}
