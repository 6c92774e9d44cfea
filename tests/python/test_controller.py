"""Limits, sampled-data control, stop and go, forward-only mode and bad input, from Python."""

import math

import numpy as np
import pytest
import unicycle as uc
from hypothesis import given, settings
from hypothesis import strategies as st

LIMITS = uc.CommandLimits(max_speed=0.25, max_yaw_rate=0.8, max_wheel_speed=6.0, track_width=0.3,
                          wheel_radius=0.05, max_acceleration=0.5, max_yaw_acceleration=3.0)


def test_limits_keep_curvature_and_bounds():
    limiter = uc.CommandLimiter(LIMITS)
    out = limiter.apply(uc.Command(1.0, 2.0))
    assert out.saturated and out.curvature_preserved
    assert out.command.yaw_rate / out.command.speed == pytest.approx(2.0, rel=1e-12)
    assert abs(out.command.speed) <= 0.25 + 1e-12 and abs(out.command.yaw_rate) <= 0.8 + 1e-12
    assert np.max(np.abs(limiter.wheel_speeds(out.command))) <= 6.0 + 1e-12
    ramp = limiter.apply(uc.Command(0.25, 0.0), uc.Command(0.0, 0.0), 0.01)
    assert ramp.command.speed == pytest.approx(0.005)  # 0.5 m/s² × 10 ms


def test_estimator_is_fed_the_applied_command(claims):
    """With the limits through the square's corners the estimate still follows the slip."""
    cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(limits=LIMITS), disturbance=uc.Disturbance.paper(),
                                     initial_heading=np.pi / 3, duration=120.0)
    r = uc.simulate(cfg, uc.square())
    assert r.saturated.sum() > 50
    side = np.mod(r.t, 30.0)
    mask = (side >= 20.0) & (r.t < 120.0)
    assert np.max(np.linalg.norm(r.delta - r.delta_hat, axis=1)[mask]) < claims["square.settled_estimate_max"]


def test_stop_and_go(claims):
    ref = uc.rest_to_rest([[0, 0], [2, 0], [2, 1.5], [0.5, 1.5]], [20, 15, 16], dwell=4.0)
    for mode in (uc.HeadingMode.BIDIRECTIONAL, uc.HeadingMode.FORWARD_ONLY):
        cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(limits=LIMITS, mode=mode),
                                         disturbance=uc.Disturbance.paper(), duration=70.0)
        r = uc.simulate(cfg, ref)
        limiter = uc.CommandLimiter(LIMITS)
        assert np.all(np.isfinite(r.v)) and np.all(np.isfinite(r.r))
        assert all(limiter.within_limits(uc.Command(v, w)) for v, w in zip(r.v, r.r))
        if mode == uc.HeadingMode.FORWARD_ONLY:
            assert r.v.min() >= 0.0
        assert np.linalg.norm(r.error[-1]) < claims["stop_and_go.final_position_max"]
        rest = r.t >= r.t[-1] - 2.0
        assert np.max(np.abs(r.v[rest])) < claims["stop_and_go.rest_speed_max"]
        assert np.max(np.abs(r.r[rest])) < claims["stop_and_go.rest_yaw_rate_max"]
        after = r.t >= 59.0
        turn = np.abs(np.angle(np.exp(1j * (r.theta[after] - r.theta[after][0]))))
        assert turn.max() < claims["stop_and_go.hold_turn_max"]
        assert r.status[-1] == int(uc.Status.STOPPED)


@pytest.mark.parametrize("theta0", np.linspace(-np.pi, np.pi, 13)[1:])  # (−π, π]
def test_forward_only_from_every_heading(theta0):
    ref = uc.circle([0.0, 0.0], 2.0, 0.1)
    cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(limits=LIMITS, mode=uc.HeadingMode.FORWARD_ONLY),
                                     disturbance=uc.Disturbance.paper(), initial_position=[2.0, 0.0],
                                     initial_heading=float(theta0), duration=80.0)
    r = uc.simulate(cfg, ref)
    assert r.v.min() >= 0.0
    vel = ref.evaluate(r.t[-1]).velocity
    heading_gap = abs(np.angle(np.exp(1j * (r.theta[-1] - np.arctan2(vel[1], vel[0])))))
    assert r.v[-1] > 0.15
    assert heading_gap < np.arctan(0.1) + 0.02  # crabbing into the slip
    assert np.linalg.norm(r.error[-1]) < 1e-2


def test_fault_leaves_the_estimator_bit_for_bit():
    c = uc.Controller(uc.ControllerConfig(limits=LIMITS), uc.circle([0.0, 0.0], 1.0, 0.2))
    c.reset([0.0, 0.0], 0.3)
    for k in range(50):
        c.step(0.01 * k, [0.01 * k, 0.0], 0.3)
    before = [a.copy() for a in c.estimator_state]
    for bad in ([np.nan, 0.0], [0.0, np.inf]):
        out = c.step(0.5, bad, 0.3)
        assert out.status == uc.Status.NON_FINITE_INPUT
        assert out.speed == 0.0 and out.yaw_rate == 0.0
    out = c.step(0.5, [0.5, 0.0], np.array([[1.0, 0.0], [0.0, -1.0]]))
    assert out.status == uc.Status.INVALID_HEADING
    out = c.step(float("nan"), [0.5, 0.0], 0.3)
    assert out.status == uc.Status.NON_FINITE_INPUT
    after = c.estimator_state
    for a, b in zip(before, after):
        assert a.tobytes() == b.tobytes()


@pytest.mark.parametrize("make,needle", [
    (lambda: uc.ControllerConfig(period=0.5), "period must be in [0.001, 0.1]"),
    (lambda: uc.ControllerConfig(period=0.0), "period must be in [0.001, 0.1]"),
    (lambda: uc.ControllerConfig(input_delay=-1), "input_delay must be in [0, 16]"),
    (lambda: uc.ControllerConfig(stop_speed=0.0), "stop_speed must be > 0"),
    (lambda: uc.CommandLimits(max_speed=0.0), "max_speed must be > 0"),
    (lambda: uc.CommandLimits(max_yaw_rate=-1.0), "max_yaw_rate must be > 0"),
    (lambda: uc.CommandLimits(max_acceleration=float("nan")), "max_acceleration must be > 0"),
    (lambda: uc.CommandLimits(max_wheel_speed=5.0), "track_width must be > 0"),
    (lambda: uc.SampledSimulationConfig(position_noise=-1.0), "position_noise must be ≥ 0"),
    (lambda: uc.rest_to_rest([[0, 0], [1, 0]], [0.0]), "durations must be > 0"),
    (lambda: uc.rest_to_rest([[0, 0], [1, 0]], [1.0, 2.0]), "durations must hold one time per move"),
    (lambda: uc.Controller(uc.ControllerConfig()).reset([0, 0], np.array([[1, 0], [0, -1]])), "determinant"),
    (lambda: uc.Controller(uc.ControllerConfig()).step(0.0, [0, 0], 0.0), "reference"),
])
def test_configuration_errors_name_parameter_and_bound(make, needle):
    with pytest.raises(ValueError) as info:
        make()
    assert needle in str(info.value)


def test_wrong_shapes_and_dtypes_through_the_controller():
    c = uc.Controller(uc.ControllerConfig(), uc.square())
    with pytest.raises(ValueError, match="position must have shape"):
        c.step(0.0, [0.0, 0.0, 0.0], 0.0)
    with pytest.raises(TypeError, match="position"):
        c.step(0.0, ["x", "y"], 0.0)
    with pytest.raises(ValueError, match="heading must be a scalar or have shape"):
        c.step(0.0, [0.0, 0.0], np.zeros(3))


finite = st.floats(-1e3, 1e3, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(
    kp=st.floats(0.05, 10), kr=st.floats(0.05, 20), g1=st.floats(0.01, 5), g2=st.floats(0.001, 2),
    vmax=st.floats(0.01, 3), rmax=st.floats(0.01, 6), period=st.floats(0.001, 0.1),
    forward=st.booleans(), states=st.lists(st.tuples(finite, finite, finite, finite, finite, finite, finite),
                                           min_size=1, max_size=20),
)
def test_commands_always_finite_and_within_limits(kp, kr, g1, g2, vmax, rmax, period, forward, states):
    limits = uc.CommandLimits(max_speed=vmax, max_yaw_rate=rmax, max_acceleration=1.0)
    mode = uc.HeadingMode.FORWARD_ONLY if forward else uc.HeadingMode.BIDIRECTIONAL
    c = uc.Controller(uc.ControllerConfig(uc.TrackerGains(kp, kr), uc.EstimatorGains(g1, g2), limits, period, mode=mode))
    limiter = uc.CommandLimiter(limits)
    c.reset([0.0, 0.0], 0.0)
    for x, y, th, xd, yd, vx, vy in states:
        out = c.step_with([x, y], th, [xd, yd], [vx * 1e-3, vy * 1e-3])
        assert np.isfinite(out.speed) and np.isfinite(out.yaw_rate)
        assert limiter.within_limits(out.command)
        assert abs(out.tracker.attitude_error) <= 1.0
        assert abs(c.held_heading.norm_error()) < 1e-12
        if forward:
            assert out.speed >= 0.0


def _study_run(case, disturbance, condition, controller="default", **settings):
    """One run of the study with the controller's configuration changed by `settings`: the
    settled RMS error and the RMS change of r between samples."""
    from unicycle.study import suite

    config = suite.run_config(suite.SUITE[case], suite.DISTURBANCES[disturbance](), condition,
                              suite.CONTROLLERS[controller])
    for name, value in settings.items():
        setattr(config.controller, name, value)
    log = uc.SampledSimulation(config).run(suite.SUITE[case].reference())
    t = np.asarray(log.time)
    settled = t >= suite.SUITE[case].settle_after
    error = np.linalg.norm(np.asarray(log.position) - np.asarray(log.reference), axis=1)[settled]
    return float(np.sqrt(np.mean(error**2))), float(np.sqrt(np.mean(np.diff(np.asarray(log.yaw_rate)[settled]) ** 2)))


def test_the_yaw_rate_filter_costs_nothing_against_a_constant_drift_and_cuts_the_noise():
    # Its feedforward is the rate of Ẋ_d − δ̂_w, so the drift's share of the turns is not lagged:
    # on the figure-eight, whose curvature changes all the time, the filtered error is the
    # unfiltered one (with the reference's own ω_r as the feedforward it was 26 times larger).
    filtered, _ = _study_run("figure_eight", "constant", "ideal", yaw_rate_filter_time=0.1)
    unfiltered, _ = _study_run("figure_eight", "constant", "ideal", yaw_rate_filter_time=0.0)
    assert filtered == pytest.approx(unfiltered, rel=0.05)
    assert unfiltered < 2e-5
    # and under the study's noise it cuts the change of r between samples twentyfold (its two
    # stages: one stage of the same lag cut it twelvefold)
    _, noisy = _study_run("circle", "none", "noisy", yaw_rate_filter_time=0.0)
    _, quiet = _study_run("circle", "none", "noisy", yaw_rate_filter_time=0.1)
    assert quiet < noisy / 20
    # under `real` (noise, limits, delay) it lowers the position error: noise in r turns the robot
    filtered_real, _ = _study_run("circle", "none", "real", yaw_rate_filter_time=0.1)
    unfiltered_real, _ = _study_run("circle", "none", "real", yaw_rate_filter_time=0.0)
    assert filtered_real < 0.95 * unfiltered_real


def test_the_yaw_rate_filter_is_two_first_order_stages_in_series():
    # The C++ filter, stepped from Python as the Controller steps it (its output is the next
    # step's `last`), against SciPy's lfilter of two first-order sections in series.
    from scipy.signal import lfilter

    f = uc.YawRateFilter(0.1, 0.01, band=math.inf)  # the linear filter: no band
    g = -math.expm1(-2 * 0.01 / 0.1)
    assert f.enabled and f.gain == pytest.approx(g, rel=1e-15)
    x = np.random.default_rng(3).normal(size=400)
    y, last, stage = [], 0.0, 0.0
    for feedback in x:
        last, stage = f.apply(feedback, last, stage)
        y.append(last)
    section = ([g], [1.0, -(1.0 - g)])
    np.testing.assert_allclose(y, lfilter(*section, lfilter(*section, x)), rtol=0, atol=1e-12)
    # one section alone is not it
    assert np.abs(np.asarray(y) - lfilter(*section, x)).max() > 0.1
    off = uc.YawRateFilter(0.0, 0.01)
    assert not off.enabled and off.apply(0.7, -0.2, 0.1)[0] == 0.7
    with pytest.raises(uc.InvalidArgument, match="yaw_rate_filter_time"):
        uc.YawRateFilter(1.5, 0.01)


def test_the_yaw_rate_filters_band_against_an_independent_model():
    # Both stages clipped to within B of the input, written out in NumPy, against the C++ filter
    # on inputs that step by up to 6 rad/s: the same outputs; never more than B from the input;
    # and on the same input the linear filter (B = inf) is more than B from it.
    f = uc.YawRateFilter(0.1, 0.01, band=0.8)
    assert f.band == 0.8 and uc.YawRateFilter().band == uc.ControllerConfig().yaw_rate_filter_band == 1.0
    g = f.gain
    rng = np.random.default_rng(11)
    x = np.repeat(rng.uniform(-3.0, 3.0, size=40), 25) + rng.normal(scale=0.1, size=1000)
    y, last, stage = [], 0.0, 0.0
    model, model_stage = [], 0.0
    m_last = 0.0
    for feedback in x:
        last, stage = f.apply(feedback, last, stage)
        y.append(last)
        model_stage = min(max(model_stage + g * (feedback - model_stage), feedback - 0.8), feedback + 0.8)
        m_last = min(max(m_last + g * (model_stage - m_last), feedback - 0.8), feedback + 0.8)
        model.append(m_last)
    np.testing.assert_allclose(y, model, rtol=0, atol=1e-12)
    assert np.abs(np.asarray(y) - x).max() <= 0.8 * (1 + 1e-15)
    linear, last, stage = [], 0.0, 0.0
    for feedback in x:
        last, stage = uc.YawRateFilter(0.1, 0.01, band=math.inf).apply(feedback, last, stage)
        linear.append(last)
    assert np.abs(np.asarray(linear) - x).max() > 2.0
    for bad in (0.0, -1.0, math.nan):
        with pytest.raises(uc.InvalidArgument, match="yaw_rate_filter_band"):
            uc.ControllerConfig(yaw_rate_filter_band=bad)


def test_the_law_where_its_command_acts_is_second_order_in_the_period():
    # The figure-eight without disturbance (settled after 40 s): the law at the middle of its
    # hold (predict_hold) keeps an error of order h², at the measured pose of order h.
    def rms(period, predict):
        return _study_run("figure_eight", "none", "ideal", "geometric", period=period, predict_hold=predict)[0]

    assert 3.5 < rms(0.02, True) / rms(0.01, True) < 4.5
    assert 1.8 < rms(0.02, False) / rms(0.01, False) < 2.2
    assert rms(0.01, True) < rms(0.01, False) / 50
