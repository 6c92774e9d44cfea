"""Disturbances beyond the paper's model, from Python: the law against the independent model, the
plant with the drive's errors against SciPy, the estimator against a batch least-squares fit,
the Controller's switches, and the scenario files' tables."""

import pickle

import numpy as np
import pytest
import scipy.integrate
import unicycle as uc
from conftest import estimating, study_row_rms
from model import E1, extended_tracker, rot
from unicycle import scenario_file


def test_extended_law_matches_the_model_at_random_states(rng):
    tracker = uc.GeometricTracker()
    checked = 0
    for _ in range(300):
        X, Xd = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, 2)
        theta = rng.uniform(-np.pi, np.pi)
        Xd_dot, Xd_ddot = rng.uniform(-0.5, 0.5, 2), rng.uniform(-0.3, 0.3, 2)
        drift, drift_rate = rng.uniform(-0.1, 0.1, 2), rng.uniform(-0.05, 0.05, 2)
        c = rng.uniform(-0.3, 0.3, 2)
        b0, b1, s = rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)
        k = rng.uniform(-0.2, 0.2) if rng.uniform() < 0.5 else 0.0  # the speed scale, in half the states
        estimate = uc.DisturbanceEstimate(drift, drift_rate, c, b0, b1, s, speed_scale=k)
        out = tracker.compute_extended(X, theta, Xd, Xd_dot, Xd_ddot, estimate)
        if np.linalg.norm(out.u) < 0.05 or abs(out.speed) < 0.02:
            continue  # away from ‖u‖ = 0 and from the kink of |v|
        m = extended_tracker(X, theta, Xd, Xd_dot, Xd_ddot, drift, drift_rate, c, b0, b1, s, k=k)
        assert out.speed == pytest.approx(m["v"], abs=1e-12)
        np.testing.assert_allclose(out.u, m["u"], atol=1e-12)
        np.testing.assert_allclose(out.u_dot, m["u_dot"], atol=1e-7)
        assert out.desired_yaw_rate == pytest.approx(m["r_d"], abs=1e-7)
        assert out.yaw_rate == pytest.approx(m["r"], abs=1e-7)
        checked += 1
    assert checked > 200


def _plant_rhs(drive: uc.ActuatorErrors, c, v_cmd, r_cmd):
    """The plant's ODE (x, y, θ, w_left, w_right) written from ActuatorErrors' documented model."""
    b = drive.track_width
    target = np.array([v_cmd - r_cmd * b / 2, v_cmd + r_cmd * b / 2])

    def rhs(t, s):
        w = s[3:] if drive.wheel_lag > 0 else target
        left, right = drive.left_radius_scale * w[0], drive.right_radius_scale * w[1]
        v = (right + left) / 2
        r = (right - left) / (drive.track_scale * b) + drive.yaw_bias
        R = rot(s[2])
        Xdot = v * (R @ E1) + abs(v) * (R @ c)
        wdot = (target - s[3:]) / drive.wheel_lag if drive.wheel_lag > 0 else np.zeros(2)
        return np.concatenate([Xdot, [r], wdot])

    return rhs


@pytest.mark.parametrize("lag", [0.0, 0.04])
def test_exact_step_with_the_drives_errors_agrees_with_scipy(lag):
    drive = uc.ActuatorErrors(track_width=0.35, left_radius_scale=0.98, right_radius_scale=1.03, track_scale=1.04,
                              wheel_lag=lag, yaw_bias=0.03)
    c = np.array([0.02, 0.1])
    plant = uc.Unicycle(uc.Disturbance.body_slip(c).with_actuators(drive))
    pose, wheels = uc.Pose([0.2, -0.1], 0.7), np.array([0.05, 0.4])
    state = np.array([0.2, -0.1, 0.7, 0.05, 0.4])
    for k in range(10):
        v, r = 0.4 * np.cos(0.5 * k), 0.9 * np.sin(0.3 * k)
        pose, wheels = plant.exact_step_with_wheels(pose, wheels, v, r, 0.05)
        sol = scipy.integrate.solve_ivp(_plant_rhs(drive, c, v, r), (0, 0.05), state, rtol=1e-12, atol=1e-14,
                                        method="DOP853")
        state = sol.y[:, -1]
        if lag == 0:
            state[3:] = drive.wheel_command(v, r)
    np.testing.assert_allclose(pose.position, state[:2], atol=1e-11)
    assert abs(np.angle(np.exp(1j * (pose.heading.angle() - state[2])))) < 1e-11
    if lag > 0:
        np.testing.assert_allclose(wheels, state[3:], atol=1e-11)


def test_estimator_converges_to_the_batch_least_squares_fit(rng):
    """The estimator's ĉ and δ̂_w against an independent fit: NumPy least squares of every
    period's residual w̄ = δ_w + M c on the same run (exact data: both must find the truth)."""
    c, drift, h = np.array([0.03, 0.08]), np.array([0.02, -0.01]), 0.01
    plant = uc.Unicycle(uc.Disturbance.body_slip(c))
    est = uc.SampledExtendedEstimator(uc.EstimatorGains(), uc.EstimatorModel(body_slip=True), h)
    pose = uc.Pose([0.0, 0.0], 0.2)
    est.reset(pose.position, pose.heading)
    rows, rhs = [], []
    for k in range(30000):
        v, r = 0.3 + 0.1 * np.sin(0.05 * k * h), 0.3 * np.cos(0.11 * k * h)
        nxt = plant.exact_step(pose, v, r, h)
        nxt = uc.Pose(nxt.position + drift * h, nxt.heading)
        R, phi = rot(pose.heading.angle()), r * h
        along, across = np.sin(phi) / r, (1 - np.cos(phi)) / r
        f = R @ np.array([along, across])
        M = abs(v) * np.column_stack([f, np.array([-f[1], f[0]])]) / h
        rows.append(np.hstack([np.eye(2), M]))
        rhs.append((nxt.position - pose.position - v * f) / h)
        assert est.update(nxt.position, nxt.heading, v, r) == uc.Status.OK
        pose = nxt
    fit = np.linalg.lstsq(np.vstack(rows), np.concatenate(rhs), rcond=None)[0]
    np.testing.assert_allclose(fit, np.concatenate([drift, c]), atol=1e-9)
    np.testing.assert_allclose(est.estimate.body_slip, fit[2:], atol=1e-8)
    np.testing.assert_allclose(est.estimate.drift, fit[:2], atol=1e-8)


def _run(model, disturbance, noise=0.0, seed=1):
    controller = uc.ControllerConfig.paper()  # the paper's law and gains, with the estimator model given
    controller.estimator_model = model
    config = uc.SampledSimulationConfig(controller, disturbance, [1.0, -0.3], 0.5,
                                        duration=60.0, position_noise=noise, heading_noise=2 * noise, seed=seed)
    log = uc.SampledSimulation(config).run(uc.circle([0.0, 0.0], 1.5, 0.2))
    settled = log.time >= 30
    return float(np.sqrt(np.mean(np.sum((log.position - log.reference)[settled] ** 2, axis=1))))


def test_the_controller_removes_body_slip_and_radius_error_and_stays_quiet_under_noise():
    paper, extended = uc.EstimatorModel.paper(), uc.EstimatorModel.extended()
    assert _run(paper, uc.Disturbance.paper()) > 0.015
    assert _run(extended, uc.Disturbance.paper()) < 1e-4
    radius = uc.Disturbance.actuators_only(uc.ActuatorErrors(right_radius_scale=1.03))
    assert _run(paper, radius) > 0.02
    assert _run(extended, radius) < 5e-4
    # Under 5 mm / 0.01 rad noise and no disturbance the extra estimates cost at most 50 %.
    quiet = [_run(paper, uc.Disturbance.none(), 0.005, s) for s in (1, 2, 3)]
    extra = [_run(extended, uc.Disturbance.none(), 0.005, s) for s in (1, 2, 3)]
    assert np.mean(extra) < 1.5 * np.mean(quiet)


def test_off_held_and_pickled_controllers():
    ref = uc.line([0.0, 0.0], [0.3, 0.0], 100.0)
    off = uc.Controller(uc.ControllerConfig(estimator_model=uc.EstimatorModel.off()), ref)
    off.reset([0.0, 0.0], 0.0)
    for k in range(1, 50):
        out = off.step(0.01 * k, [0.004 * k, 0.001 * k], 0.0)
        assert out.disturbance_estimate.tolist() == [0.0, 0.0]
    ctl = uc.Controller(uc.ControllerConfig(estimator_model=uc.EstimatorModel.extended()), ref)
    ctl.reset([0.0, 0.0], 0.0, [0.05, 0.0])
    ctl.hold_estimates(True)
    for k in range(1, 50):
        ctl.step(0.01 * k, [0.004 * k, 0.001 * k], 0.001 * k)
    assert ctl.estimate.drift.tolist() == [0.05, 0.0] and ctl.estimates_held
    ctl.hold_estimates(False)
    twin = pickle.loads(pickle.dumps(ctl))
    assert not twin.estimates_held
    for k in range(50, 120):
        a = ctl.step(0.01 * k, [0.004 * k, 0.001 * k], 0.001 * k)
        b = twin.step(0.01 * k, [0.004 * k, 0.001 * k], 0.001 * k)
        assert (a.speed, a.yaw_rate) == (b.speed, b.yaw_rate)
    assert ctl.estimate.body_slip.tobytes() == twin.estimate.body_slip.tobytes()


def _each_refused(*cases):
    """Each (field, build): build() raises InvalidArgument naming the field."""
    for field, build in cases:
        with pytest.raises(uc.InvalidArgument, match=field):
            build()


def _loaded(cls, state):
    """An object of `cls` unpickled from `state` (a tuple of its fields, perhaps an older one)."""
    obj = cls.__new__(cls)
    obj.__setstate__(state)
    return obj


def test_yaw_scale_is_estimated_and_pickles_from_older_states():
    """A track 5 % wider than the model's (θ̇ = r / 1.05): turning in place at two rates and
    driving straight, the estimator's ŝ reaches 1/1.05 − 1 and the heading's rate it predicts for
    a straight is zero. States pickled before the scale (a model of 9 fields, an estimate of 5,
    an estimator state of 10) still load, with the scale off and zero."""
    drive = uc.ActuatorErrors(track_scale=1.05)
    plant = uc.Unicycle(uc.Disturbance.actuators_only(drive))
    est = uc.SampledExtendedEstimator(uc.EstimatorGains.paper(), uc.EstimatorModel.extended(), 0.01)
    pose = uc.Pose([0.0, 0.0], 0.3)
    est.reset(pose.position, pose.heading)
    for k in range(60000):
        phase = (0.01 * k) % 20.0
        v, r = (0.0, 1.0) if phase < 5 else (0.0, -0.5) if phase < 10 else (0.3, 0.0)
        pose = plant.exact_step(pose, v, r, 0.01)
        assert est.update(pose.position, pose.heading, v, r) == uc.Status.OK
    e = est.estimate
    assert e.yaw_scale == pytest.approx(1 / 1.05 - 1, abs=1e-6)
    assert e.turn_rate(0.3, 0.0) == pytest.approx(0.0, abs=1e-6)
    assert e.yaw_rate_for(0.3, e.turn_rate(0.3, 0.7)) == pytest.approx(0.7, abs=1e-15)
    model = uc.EstimatorModel.extended()
    assert model.yaw_scale and pickle.loads(pickle.dumps(model)).yaw_scale
    old = _loaded(uc.EstimatorModel, model.__getstate__()[:9])
    assert not old.yaw_scale and old.yaw_bias
    with pytest.raises(ValueError, match="9 to 19 fields, got 8"):
        uc.EstimatorModel.__new__(uc.EstimatorModel).__setstate__(model.__getstate__()[:8])
    older = _loaded(uc.DisturbanceEstimate, e.__getstate__()[:5])
    assert older.yaw_scale == 0.0 and older.yaw_bias == e.yaw_bias
    state = est.__getstate__()
    assert pickle.loads(pickle.dumps(est)).estimate.yaw_scale == e.yaw_scale
    before = _loaded(uc.SampledExtendedEstimator, state[:3] + (state[3][:10],))
    assert before.estimate.yaw_scale == 0.0 and before.estimate.yaw_bias == e.yaw_bias
    _each_refused(("yaw_scale", lambda: uc.DisturbanceEstimate(yaw_scale=0.95)),
                  ("max_yaw_scale", lambda: uc.EstimatorModel(max_yaw_scale=1.0)))


def _lagging_drive_estimates(model, gains, lag, duration, yaw_rate):
    """The estimator of `model` on a drive whose wheels lag by `lag`, open loop under the speed
    0.3 + 0.2 sin(0.5 t) and the yaw rate `yaw_rate(t)`: (t, estimate) each period, and the
    estimator at the end."""
    plant = uc.Unicycle(uc.Disturbance.actuators_only(uc.ActuatorErrors(wheel_lag=lag)))
    est = uc.SampledExtendedEstimator(gains, model, 0.01)
    pose, wheels = uc.Pose([0.0, 0.0], 0.3), np.zeros(2)
    est.reset(pose.position, pose.heading)
    seen = []
    for k in range(int(round(duration / 0.01))):
        t = 0.01 * k
        v, r = 0.3 + 0.2 * np.sin(0.5 * t), yaw_rate(t)
        pose, wheels = plant.exact_step_with_wheels(pose, wheels, v, r, 0.01)
        assert est.update(pose.position, pose.heading, v, r) == uc.Status.OK
        seen.append((t, est.estimate))
    return seen, est


def test_actuator_lag_is_estimated_and_pickles_from_older_states():
    """The wheels' first-order lag (τ = 0.05 s) under a speed and a yaw rate that change all the
    time: with EstimatorModel.actuator_lag the estimator's τ̂ is within 5 % of τ from 40 s on,
    its body slip stays below 1e-3 (the lag is not read as a slip), and on the same drive without
    a lag τ̂ stays below 0.005 s. States pickled before the lag (a model of 12 fields, an estimate
    of 6, an estimator state of 12) still load, with the lag off and zero."""
    model = uc.EstimatorModel.extended()
    assert not model.actuator_lag  # switched on by hand
    model.actuator_lag = True
    for lag in (0.05, 0.0):
        seen, est = _lagging_drive_estimates(model, uc.EstimatorGains.paper(), lag, 100.0, lambda t: 0.3 * np.sin(0.2 * t))
        for t, e in seen:
            if t >= 40:
                if lag:
                    assert e.actuator_lag == pytest.approx(lag, rel=0.05), t
                else:
                    assert e.actuator_lag < 0.005, t
                assert np.linalg.norm(e.body_slip) < 1e-3, t
    assert pickle.loads(pickle.dumps(model)).actuator_lag
    old = _loaded(uc.EstimatorModel, model.__getstate__()[:12])
    assert not old.actuator_lag and old.yaw_scale
    e = est.estimate
    older = _loaded(uc.DisturbanceEstimate, e.__getstate__()[:6])
    assert older.actuator_lag == 0.0 and older.yaw_scale == e.yaw_scale
    state = est.__getstate__()
    assert len(state[3]) == 18
    assert pickle.loads(pickle.dumps(est)).estimate.actuator_lag == e.actuator_lag
    before = _loaded(uc.SampledExtendedEstimator, state[:3] + (state[3][:12],))
    assert before.estimate.actuator_lag == 0.0 and before.estimate.yaw_scale == e.yaw_scale
    _each_refused(("actuator_lag", lambda: uc.DisturbanceEstimate(actuator_lag=1.5)),
                  ("max_actuator_lag", lambda: uc.EstimatorModel(max_actuator_lag=2.0)),
                  ("actuator_lag_weight", lambda: uc.EstimatorModel(actuator_lag_weight=0.0)))


def test_the_lag_is_learned_from_the_heading_rate_and_pickles_from_older_states():
    """EstimatorModel.yaw_lag: the wheels' lag (τ = 0.05 s) read from the heading's rate alone,
    θ̇ = (1 + s) r + b0 + b1 v − τ ṙ, under a speed and a yaw rate that change all the time: τ̂
    within 3 % of τ from 100 s on, and at rounding (1e-12 s) without a lag. The drift and the slip
    take no part: the body slip stays below 1e-3. The default (EstimatorModel.robot()) learns it
    from both sources. A model pickled before it (16 fields) loads with it off, an estimator state
    of 16 fields with its regressor zero; a lag_evidence outside [0, max_actuator_lag] is
    refused, and the refused change not kept."""
    robot = uc.EstimatorModel.robot()
    assert robot.yaw_lag and robot.actuator_lag and robot.lag_evidence == 0.02
    assert uc.ControllerConfig().estimator_model.__getstate__() == robot.__getstate__()
    model = uc.EstimatorModel.extended()
    assert not model.yaw_lag and not model.actuator_lag
    model.yaw_lag = True
    for lag in (0.05, 0.0):
        seen, est = _lagging_drive_estimates(model, uc.EstimatorGains.robot(), lag, 150.0, lambda t: 0.5 * np.sin(t))
        for t, e in seen:
            if t >= 100:
                assert e.actuator_lag == pytest.approx(lag, rel=0.03, abs=1e-12), t
                assert np.linalg.norm(e.body_slip) < 1e-3, t
    restored = pickle.loads(pickle.dumps(model))
    assert restored.yaw_lag and restored.yaw_lag_acceleration == model.yaw_lag_acceleration
    assert not _loaded(uc.EstimatorModel, model.__getstate__()[:16]).yaw_lag
    state = est.__getstate__()
    before = _loaded(uc.SampledExtendedEstimator, state[:3] + (state[3][:16],))
    assert before.__getstate__()[3][16:] == (0.0, 0.0)
    assert _loaded(uc.EstimatorModel, robot.__getstate__()[:18]).lag_evidence == 0.02
    for evidence in (-0.01, 0.3):
        with pytest.raises(uc.InvalidArgument, match="estimator_model.lag_evidence"):
            robot.lag_evidence = evidence
        assert robot.lag_evidence == 0.02  # the refused change is not kept
    _each_refused(("yaw_lag_acceleration", lambda: uc.EstimatorModel(yaw_lag_acceleration=0.0)),
                  ("lag_evidence", lambda: uc.EstimatorModel(lag_evidence=-1.0)))


def test_the_default_wins_the_servo_pairs_rows_and_keeps_the_others():
    """The study's servo pair (a track 5 % wide, both wheels lagging by 50 ms), `ideal`: with the
    wheels' lag learned (EstimatorModel.robot()) the default beats the LTV controller on the
    figure-eight, the square as a path and stop and go (0.533, 0.29 and 0.121 mm against 0.983,
    0.503 and 0.255 mm measured), where without it it does not (1.82, 0.752 and 4.35 mm). Where
    nothing lags the heading's rate shows no lag, the translation learns none, and the rows with a
    slip or a drift are those without the lag estimate to the printed digits."""
    without_lag = estimating(yaw_lag=False, actuator_lag=False)
    for name in ("figure_eight", "square_path", "stop_and_go"):
        default = study_row_rms(name, "servo", "ideal", "default")
        without = study_row_rms(name, "servo", "ideal", "default", without_lag)
        ltv = study_row_rms(name, "servo", "ideal", "ltv")
        assert default < 0.8 * ltv < without, (name, default, ltv, without)
    from unicycle import study as cmp
    for name, disturbance in (("circle", "slip"), ("figure_eight", "constant"), ("square_path", "drift")):
        rows = [1e3 * study_row_rms(name, disturbance, "ideal", "default", adjust) for adjust in (None, without_lag)]
        assert cmp._fmt(rows[0]) == cmp._fmt(rows[1]), (name, rows)


def test_the_lag_estimate_takes_out_the_servo_pairs_lag():
    """The study's servo pair (a track 5 % wide, both wheels lagging by 50 ms), `ideal`: the
    default with the lag estimated keeps at most a tenth of the error it keeps without on stop
    and go and back and forth (4.35 → 0.141 and 2.9 → 0.287 mm measured), below the LTV
    controller's (0.255 and 16.5 mm)."""
    from unicycle import study as cmp

    for name in ("stop_and_go", "back_and_forth"):
        errors = {(law, lag): study_row_rms(name, "servo", "ideal", law, estimating(yaw_lag=False, actuator_lag=lag))
                  for law, lag in (("default", False), ("default", True), ("ltv", False))}
        assert errors[("default", True)] < errors[("default", False)] / 10, (name, errors)
        assert errors[("default", True)] < errors[("ltv", False)], (name, errors)
        if name == "stop_and_go":  # the figures docs/comparison.md and docs/disturbances.md print
            assert [cmp._fmt(1e3 * errors[k]) for k in (("default", False), ("default", True), ("ltv", False))] == \
                ["4.35", "0.141", "0.255"]


def test_a_track_error_is_taken_out_by_the_yaw_scale():
    """A track 5 % wider than the model's, no lag (the default controller, the study's scenarios
    at `ideal`): with the yaw-rate scale estimated the error on stop and go (turns in place
    before each move) is at most 0.6 times what the bias b0 + b1 v alone leaves (0.51 measured),
    on the figure-eight (a yaw rate that changes all the time) at most 0.75 times (0.68)."""
    track = scenario_file.build_disturbance({"type": "none", "actuators": {"track_scale": 1 / 0.95}})

    def estimates(scale):
        def adjust(config):
            config.estimator_model = uc.EstimatorModel(body_slip=True, yaw_bias=True, yaw_scale=scale)
        return adjust

    for name, factor in (("stop_and_go", 0.6), ("figure_eight", 0.75)):
        errors = [study_row_rms(name, track, "ideal", "default", estimates(scale)) for scale in (True, False)]
        assert errors[0] < factor * errors[1], (name, errors)


@pytest.mark.parametrize("field, value, bound", [
    ("body_slip_gain", 200.0, "times the period must be at most 1"), ("max_body_slip", 0.95, "0.9"),
    ("filter_time", 0.0, "filter_time"), ("yaw_bias_speed", -1.0, "yaw_bias_speed"),
    ("yaw_scale_rate", 0.0, "yaw_scale_rate"), ("max_yaw_scale", 0.95, "0.9")])
def test_estimator_model_errors_name_the_field(field, value, bound):
    model = uc.EstimatorModel.extended()
    before = pickle.dumps(model)
    with pytest.raises(uc.InvalidArgument, match=field):
        if field == "body_slip_gain":
            uc.ControllerConfig(estimator_model=uc.EstimatorModel(body_slip_gain=value), period=0.01)
        else:
            setattr(model, field, value)
    assert pickle.dumps(model) == before
    with pytest.raises(uc.InvalidArgument, match=bound.replace("(", r"\(")):
        if field == "body_slip_gain":
            uc.ControllerConfig(estimator_model=uc.EstimatorModel(body_slip_gain=value), period=0.01)
        else:
            setattr(model, field, value)


def test_scenario_tables_name_the_drive_and_the_body_slip():
    d = scenario_file.build_disturbance({"type": "body_slip", "c": [0.0, 0.1],
                                         "actuators": {"right_radius_scale": 1.03, "wheel_lag": 0.05}})
    assert d.kind == uc.DisturbanceKind.BODY_SLIP and d.parameters.tolist() == [0.0, 0.1]
    assert d.actuators.right_radius_scale == 1.03 and d.actuators.wheel_lag == 0.05
    with pytest.raises(scenario_file.ConfigError, match="unknown key 'radius'"):
        scenario_file.build_disturbance({"type": "none", "actuators": {"radius": 1.0}})
    with pytest.raises(scenario_file.ConfigError, match=r"actuators.left_radius_scale must be in \[0.5, 2\]"):
        scenario_file.build_disturbance({"type": "none", "actuators": {"left_radius_scale": 3.0}})
    with pytest.raises(scenario_file.ConfigError, match=r"missing key 'c' in \[disturbance\]"):
        scenario_file.build_disturbance({"type": "body_slip"})


def test_what_the_estimate_costs_under_noise():
    """docs/real-robots.md, "What the disturbance estimate costs under noise": under `real` on
    the circle without a disturbance the estimate about doubles the error at equal bandwidth
    (the position's noise through Γ1), less at the robot's gains; with a constant drift it is
    what keeps the error at a millimetre."""
    from unicycle import study as cmp

    def off(config):
        config.estimator_model = uc.EstimatorModel.off()

    gains = {"equal": cmp.EQUAL_BANDWIDTH, "own": None}
    rows = {(d, g, est): 1e3 * study_row_rms("circle", d, "real", "default", None if est else off, bandwidth=gains[g])
            for d in ("none", "constant") for g in gains for est in (True, False)}
    dfl = 1e3 * study_row_rms("circle", "none", "real", "dfl", bandwidth=gains["equal"])
    table = {("none", "equal", True): 1.1, ("none", "equal", False): 0.526, ("none", "own", True): 0.872,
             ("constant", "equal", True): 1.12, ("constant", "own", True): 0.872, ("constant", "equal", False): 42.6}
    for key, printed in table.items():
        assert rows[key] == pytest.approx(printed, rel=0.01), key
    assert dfl == pytest.approx(0.61, rel=0.01)
    assert 1.8 < rows["none", "equal", True] / rows["none", "equal", False] < 2.4
    assert rows["none", "own", True] < rows["none", "equal", True]  # Γ1 = 0.35 I passes less
    assert dfl < rows["none", "equal", True]
    for g in gains:
        assert rows["constant", g, False] > 30 * rows["constant", g, True]
    line = {(d, est): 1e3 * study_row_rms("heading_+179", d, "real", "default", None if est else off,
                                          bandwidth=gains["equal"]) for d in ("none", "constant") for est in (True, False)}
    for key, printed in {("none", True): 1.01, ("none", False): 0.59, ("constant", True): 1.01,
                         ("constant", False): 41.8}.items():
        assert line[key] == pytest.approx(printed, rel=0.01), key
    assert 1e3 * study_row_rms("heading_+179", "none", "real", "dfl", bandwidth=gains["equal"]) == pytest.approx(0.509, rel=0.01)


def test_the_speed_scale_holds_a_radius_error_through_reversals():
    """docs/disturbances.md, "The speed scale": one wheel 3 % large on back and forth (the study's
    row, `ideal`) 2.56 → 0.587 mm with EstimatorModel.speed_scale at the default's own gains, 0.994 →
    0.479 mm at equal bandwidth; a reference that does not reverse is unchanged."""
    from unicycle import study as cmp

    on = estimating(speed_scale=True)
    for bw, before, after in ((None, 2.56, 0.587), (cmp.EQUAL_BANDWIDTH, 0.994, 0.479)):
        assert 1e3 * study_row_rms("back_and_forth", "wheel_radius", "ideal", "default", bandwidth=bw) == \
            pytest.approx(before, rel=0.01)
        assert 1e3 * study_row_rms("back_and_forth", "wheel_radius", "ideal", "default", on, bandwidth=bw) == \
            pytest.approx(after, rel=0.01)
    for d in ("wheel_radius", "slip"):
        assert study_row_rms("circle", d, "ideal", "default", on) == \
            pytest.approx(study_row_rms("circle", d, "ideal", "default"), rel=1e-3)  # to the printed digits
    assert uc.EstimatorModel(speed_scale=True).beyond_paper and not uc.EstimatorModel.extended().speed_scale
    assert pickle.loads(pickle.dumps(uc.EstimatorModel(speed_scale=True))).speed_scale
    assert pickle.loads(pickle.dumps(uc.DisturbanceEstimate(speed_scale=0.2))).speed_scale == 0.2
    with pytest.raises(ValueError, match="speed_scale"):
        uc.DisturbanceEstimate(speed_scale=0.95)


def test_the_lags_cost_is_the_drift_observers_transient():
    """docs/disturbances.md, the wheels' lag: on rows with a constant drift the lag estimate costs
    what the drift observer's transient from its zero prior lets it read as a lag; from the true
    drift as the prior it costs nothing."""
    def rms(scenario, lag, prior):
        return 1e3 * study_row_rms(scenario, "constant", "ideal", "default", estimating(yaw_lag=False, actuator_lag=lag),
                                   disturbance_prior=[0.03, -0.02] if prior else None)  # the study's drift

    table = {"stop_and_go": (1.03, 3.31, 1.32, 1.32), "figure_eight": (0.00652, 0.0568, 0.00159, 0.00161),
             "back_and_forth": (1.25, 1.83, 1.22, 1.22)}
    for scenario, printed in table.items():
        got = (rms(scenario, False, False), rms(scenario, True, False), rms(scenario, False, True), rms(scenario, True, True))
        for value, expected in zip(got, printed):
            assert value == pytest.approx(expected, rel=0.01), (scenario, got)
        assert got[1] > 1.4 * got[0] and got[3] < 1.02 * got[2], (scenario, got)
