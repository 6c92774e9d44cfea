"""The compiled module against the independent NumPy model, at random states and references."""

import numpy as np
import pytest
import unicycle as uc
from conftest import random_spd
from model import estimator_rates, one_way_tracker, rot, tracker

N = 10_000


def rel(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return np.max(np.abs(a - b) / (1.0 + np.abs(b)))


def random_states(rng, n):
    """n random poses, references (position, velocity, acceleration) and estimates (δ̂, δ̂')."""
    X = rng.uniform(-5, 5, (n, 2))
    return (X, rng.uniform(-np.pi, np.pi, n), X + rng.uniform(-2, 2, (n, 2)), rng.uniform(-1, 1, (n, 2)),
            rng.uniform(-0.5, 0.5, (n, 2)), rng.uniform(-0.3, 0.3, (n, 2)), rng.uniform(-0.1, 0.1, (n, 2)))


@pytest.mark.parametrize("gains_seed", range(4))
def test_tracker_matches_model_at_random_states(rng, gains_seed):
    kp = random_spd(rng, 0.2, 2.0) if gains_seed else np.eye(2) * 0.7
    kr = rng.uniform(0.5, 5.0) if gains_seed else 2.5
    tr = uc.GeometricTracker(uc.TrackerGains(kp, kr))
    X, theta, Xd, Xd_dot, Xd_ddot, dh, dr = random_states(rng, N)
    out = tr.compute_batch(X, theta, Xd, Xd_dot, Xd_ddot, dh, dr)
    keep = np.linalg.norm(out["u"], axis=1) > 0.05  # away from the undefined ‖u‖ = 0
    assert keep.sum() > 0.95 * N
    worst = {k: 0.0 for k in ("v", "r", "u", "e_R", "r_d")}
    for i in np.flatnonzero(keep):
        m = tracker(X[i], rot(theta[i]), Xd[i], Xd_dot[i], Xd_ddot[i], dh[i], dr[i], kp, kr)
        worst["v"] = max(worst["v"], rel(out["speed"][i], m["v"]))
        worst["r"] = max(worst["r"], rel(out["yaw_rate"][i], m["r"]))
        worst["u"] = max(worst["u"], rel(out["u"][i], m["u"]))
        worst["e_R"] = max(worst["e_R"], rel(out["attitude_error"][i], m["e_R"]))
        worst["r_d"] = max(worst["r_d"], rel(out["desired_yaw_rate"][i], m["r_d"]))
    for key, value in worst.items():
        assert value < 1e-10, (key, value)
    assert np.all(np.abs(out["attitude_error"]) <= 1.0)


@pytest.mark.parametrize("gains_seed", range(2))
def test_forward_only_tracker_matches_model_at_random_states(rng, gains_seed):
    """The forward-only law's closed form (the paper's feedback up to its peak at 65.9°, then the
    peak) against its definition in the model: the running maximum of the paper's feedback."""
    kp = random_spd(rng, 0.2, 2.0) if gains_seed else np.eye(2) * 0.7
    kr = rng.uniform(0.5, 15.0) if gains_seed else 2.5
    tr = uc.GeometricTracker(uc.TrackerGains(kp, kr), mode=uc.HeadingMode.FORWARD_ONLY)
    n = 2000
    X, theta, Xd, Xd_dot, Xd_ddot, dh, dr = random_states(rng, n)
    out = tr.compute_batch(X, theta, Xd, Xd_dot, Xd_ddot, dh, dr)
    keep = np.linalg.norm(out["u"], axis=1) > 0.05
    assert keep.sum() > 0.95 * n
    worst = {"v": 0.0, "r": 0.0, "r_d": 0.0}
    beyond = 0
    for i in np.flatnonzero(keep):
        m = one_way_tracker(X[i], rot(theta[i]), Xd[i], Xd_dot[i], Xd_ddot[i], dh[i], dr[i], kp, kr)
        worst["v"] = max(worst["v"], rel(out["speed"][i], m["v"]))
        worst["r"] = max(worst["r"], rel(out["yaw_rate"][i], m["r"]))
        worst["r_d"] = max(worst["r_d"], rel(out["desired_yaw_rate"][i], m["r_d"]))
        beyond += abs(out["attitude_error"][i]) > np.sin(np.arccos(1 / np.sqrt(6))) or out["trace"][i] < 0
    for key, value in worst.items():
        assert value < 1e-10, (key, value)
    assert beyond > 0.4 * keep.sum()  # the states beyond the peak, where it is not the paper's law


def test_estimator_rates_match_model(rng):
    worst = 0.0
    for _ in range(N):
        g1, g2 = random_spd(rng, 0.1, 2.0), random_spd(rng, 0.01, 1.0)
        est = uc.IIEstimator(uc.EstimatorGains(g1, g2))
        eta = rng.uniform(-1, 1, 4)
        est.state = eta
        X = rng.uniform(-5, 5, 2)
        vel = rng.uniform(-1, 1, 2)
        worst = max(worst, rel(est.derivative(X, vel), estimator_rates(eta, X, vel, g1, g2)))
        np.testing.assert_allclose(est.disturbance(X), eta[:2] + g1 @ X, rtol=1e-12, atol=1e-12)
    assert worst < 1e-10


def test_tracker_single_call_matches_batch(rng):
    tr = uc.GeometricTracker()
    out = tr.compute([0.1, 0.2], 0.4, [1.0, 0.0], [0.3, 0.1], [0.0, 0.01], [0.01, 0.0], [0.0, 0.0])
    b = tr.compute_batch([[0.1, 0.2]], [0.4], [[1.0, 0.0]], [[0.3, 0.1]], [[0.0, 0.01]], [[0.01, 0.0]], [[0.0, 0.0]])
    assert out.speed == b["speed"][0] and out.yaw_rate == b["yaw_rate"][0]
    assert out.status == uc.Status.OK
