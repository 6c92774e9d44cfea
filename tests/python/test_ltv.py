"""The LTV unicycle baseline against WPILib's own LTVUnicycleController (robotpy-wpimath, a test
extra), and the Riccati solver behind it against SciPy's."""

import math

import numpy as np
import pytest
import unicycle as uc

wpimath = pytest.importorskip("wpimath")
from wpimath.controller import LTVUnicycleController  # noqa: E402
from wpimath.geometry import Pose2d, Rotation2d  # noqa: E402


def _reference(theta_r, v_ref, omega_ref):
    """Ẋ_d and Ẍ_d of a reference posture (θ_r, v_r, ω_r): the robot faces θ_r and moves at v_r
    (backwards for v_r < 0, which the reference then says)."""
    c, s = math.cos(theta_r), math.sin(theta_r)
    velocity = [v_ref * c, v_ref * s]
    acceleration = [-v_ref * omega_ref * s, v_ref * omega_ref * c]
    direction = uc.Direction.BACKWARD if v_ref < 0 else uc.Direction.FORWARD
    return velocity, acceleration, direction


@pytest.mark.parametrize("period", [0.02, 0.01])
def test_the_ltv_baseline_is_wpilibs_controller_at_random_states(period):
    tolerance, effort = (0.0625, 0.125, 2.0), (1.0, 2.0)
    ours = uc.LtvUnicycleTracker(tolerance, effort, max_speed=9.0, period=period)
    theirs = LTVUnicycleController(tolerance, effort, period, 9.0)
    rng = np.random.default_rng(12)
    worst = 0.0
    for _ in range(2000):
        x, y, theta = rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi)
        xr, yr = x + rng.uniform(-0.5, 0.5), y + rng.uniform(-0.5, 0.5)
        theta_r = theta + rng.uniform(-1.5, 1.5)
        v_ref = rng.choice([-1, 1]) * rng.uniform(0.02, 3.0)
        omega_ref = rng.uniform(-1.5, 1.5)
        velocity, acceleration, direction = _reference(theta_r, v_ref, omega_ref)
        v, r, status = ours.compute([x, y], theta, [xr, yr], velocity, acceleration, direction)
        assert status == uc.Status.OK
        speeds = theirs.calculate(Pose2d(x, y, Rotation2d(theta)), Pose2d(xr, yr, Rotation2d(theta_r)), v_ref,
                                  omega_ref)
        worst = max(worst, abs(v - speeds.vx), abs(r - speeds.omega))
    # Both interpolate one gain table (0.01 m/s apart) linearly: they agree to the solvers' rounding.
    assert worst < 1e-9


def test_the_riccati_solver_agrees_with_scipy():
    scipy_linalg = pytest.importorskip("scipy.linalg")
    rng = np.random.default_rng(3)
    for _ in range(200):
        a = np.eye(3) + rng.uniform(-0.3, 0.3, (3, 3))
        b = rng.uniform(-1, 1, (3, 2))
        q = np.diag(rng.uniform(0.1, 10, 3))
        r = np.diag(rng.uniform(0.1, 10, 2))
        expected = scipy_linalg.solve_discrete_are(a, b, q, r)
        got = uc.solve_dare(a, b, q, r)
        assert np.allclose(got, expected, rtol=1e-8, atol=1e-10)


def test_the_ltv_controller_tracks_forwards_and_backwards_in_the_controller():
    line = uc.line([0.0, 0.0], [0.3, 0.0], 60.0)
    for heading, mode in ((0.3, uc.HeadingMode.FORWARD_ONLY), (math.pi + 0.3, uc.HeadingMode.BACKWARD_ONLY)):
        config = uc.SampledSimulationConfig(uc.ControllerConfig(law=uc.Law.LTV, mode=mode), uc.Disturbance.none(),
                                            [-0.2, 0.3], heading, duration=30.0)
        result = uc.simulate(config, line)
        assert np.linalg.norm(result.X[-1] - result.X_d[-1]) < 1e-3
        signed = result.v if mode == uc.HeadingMode.FORWARD_ONLY else -result.v
        assert signed.min() >= -1e-9
