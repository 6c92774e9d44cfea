"""Whole trajectories: the module's RK4 against SciPy's DOP853 on the same closed loop in NumPy,
and the paper's scenario claims (shared with the GoogleTest suite)."""

import numpy as np
import pytest
import unicycle as uc
from model import closed_loop_rhs, parabola_pieces, slip, square_pieces
from scipy.integrate import solve_ivp

KP, KR = 0.7 * np.eye(2), 2.5
G1, G2 = 0.5 * np.eye(2), 0.0625 * np.eye(2)


def scipy_run(pieces, t_eval):
    """DOP853 piece by piece, restarted at each corner with the reference of that piece."""
    th0 = np.arctan2(0.8660, 0.5)
    state = np.concatenate([[0.0, 0.0, th0], np.zeros(4)])  # X(0) = 0, so η(0) = 0
    out = np.empty((len(t_eval), 7))
    for k, (a, b, f) in enumerate(pieces):
        last = k == len(pieces) - 1
        sel = (t_eval >= a) & ((t_eval <= b) if last else (t_eval < b))
        times = t_eval[sel] if last else np.append(t_eval[sel], b)  # end at b to restart from it
        sol = solve_ivp(closed_loop_rhs, (a, b), state, method="DOP853", rtol=1e-12, atol=1e-12,
                        t_eval=times, args=(f, KP, KR, G1, G2, slip))
        assert sol.success, sol.message
        out[sel] = sol.y[:, : sel.sum()].T
        state = sol.y[:, -1]
    return out


@pytest.mark.parametrize("name,pieces", [("square", square_pieces()), ("parabola", parabola_pieces())])
def test_module_matches_scipy_dop853(name, pieces):
    result = uc.SCENARIOS[name].run()  # the module's default step, 0.01 s
    ref = scipy_run(pieces, result.t)
    position_gap = np.max(np.linalg.norm(result.X - ref[:, :2], axis=1))
    heading_gap = np.max(np.abs(np.angle(np.exp(1j * (result.theta - ref[:, 2])))))
    print(f"{name}: module RK4 vs DOP853: position {position_gap:.3e} m, heading {heading_gap:.3e} rad")
    assert position_gap <= 1e-6, position_gap
    assert heading_gap <= 1e-6, heading_gap


def window_max(result, values, start, stop):
    mask = result.window(start, stop)
    assert mask.any()
    return np.max(values[mask])


def test_square_claims(claims):
    r = uc.paper_square.run()
    err = np.linalg.norm(r.error, axis=1)
    est = np.linalg.norm(r.delta - r.delta_hat, axis=1)
    for side in range(4):
        s = 30.0 * side
        assert window_max(r, err, s + 20, s + 30) < claims["square.settled_position_max"], side
        assert window_max(r, np.abs(r.e_R), s + 20, s + 30) < claims["square.settled_attitude_max"], side
        assert window_max(r, est, s + 20, s + 30) < claims["square.settled_estimate_max"], side
        early = window_max(r, err, s + 5, s + 10)
        assert window_max(r, err, s + 20, s + 30) < early / claims["square.settled_vs_early_ratio"], side
    assert err[-1] < claims["square.final_position_max"]
    assert abs(r.e_R[-1]) < claims["square.final_attitude_max"]
    assert abs(np.linalg.norm(r.delta[-1]) - claims["square.final_disturbance_norm"]) < claims["square.final_disturbance_tolerance"]
    assert est[-1] < claims["square.final_estimate_max"]


def test_parabola_claims(claims):
    r = uc.paper_parabola.run()
    err = np.linalg.norm(r.error, axis=1)
    est = np.linalg.norm(r.delta - r.delta_hat, axis=1)
    for start in (0.0, 50.0):
        assert window_max(r, err, start + 40, start + 50) < claims["parabola.settled_position_max"]
        assert window_max(r, np.abs(r.e_R), start + 40, start + 50) < claims["parabola.settled_attitude_max"]
        assert window_max(r, est, start + 40, start + 50) < claims["parabola.settled_estimate_max"]
    assert err[-1] < claims["parabola.final_position_max"]
    assert est[-1] < claims["parabola.final_estimate_max"]


def test_constant_disturbance_error_is_matrix_exponential(rng):
    """z(t) = exp(A_Z t) z(0) for constant δ, as in the C++ suite (eigendecomposition here)."""
    delta = np.array([0.08, -0.05])
    cfg = uc.SimulationConfig(disturbance=uc.Disturbance.constant(delta), initial_heading=0.5, duration=40.0)
    r = uc.simulate(cfg, uc.circle([0.0, 0.0], 2.0, 0.2))
    A = cfg.estimator.error_matrix()
    z0 = np.concatenate([delta, [0.0, 0.0]])
    # exp(A t) by SciPy, independent of the Eigen code in the library.
    from scipy.linalg import expm
    for k in range(0, len(r.t), 211):
        z = expm(A * r.t[k]) @ z0
        np.testing.assert_allclose(r.delta[k] - r.delta_hat[k], z[:2], atol=1e-9 * np.linalg.norm(z0))


def test_sampled_reference_tracks_like_the_analytic_one():
    """A circle given as sampled arrays (interpolated in C++) gives the run of the exact circle."""
    c = uc.circle([0.0, 0.0], 1.5, 0.3)
    t = np.linspace(0.0, 30.0, 601)
    s = c.evaluate_many(t)
    sampled = uc.from_samples(t, s["position"], s["velocity"], s["acceleration"])
    cfg = uc.SimulationConfig(initial_position=[1.2, -0.3], initial_heading=2.0, duration=30.0,
                              disturbance=uc.Disturbance.paper())
    a, b = uc.simulate(cfg, c), uc.simulate(cfg, sampled)
    assert np.max(np.linalg.norm(a.X - b.X, axis=1)) < 1e-6
