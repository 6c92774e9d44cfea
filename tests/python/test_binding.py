"""The binding itself: shapes and dtypes checked, errors that name the argument, pickling,
reprs, and the group and estimator properties seen from Python."""

import pickle
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc
from hypothesis import given, settings
from hypothesis import strategies as st


@pytest.mark.parametrize("call,exc,needle", [
    (lambda: uc.GeometricTracker().compute([0, 0, 0], 0.0, [0, 0], [1, 0]), ValueError, "position must have shape (2,)"),
    (lambda: uc.GeometricTracker().compute([0, 0], 0.0, [[0, 0]], [1, 0]), ValueError, "reference_position"),
    (lambda: uc.GeometricTracker().compute(["a", "b"], 0.0, [0, 0], [1, 0]), TypeError, "position"),
    (lambda: uc.GeometricTracker().compute([0, 0], 0.0, [0, 0], [1, 0], disturbance_estimate=[1j, 0]), TypeError, "disturbance_estimate"),
    (lambda: uc.TrackerGains(kp=[[1, 0.5], [0, 1]]), ValueError, "kp must be symmetric"),
    (lambda: uc.TrackerGains(kp=-1.0), ValueError, "kp must be positive definite"),
    (lambda: uc.TrackerGains(kp=np.eye(3)), ValueError, "kp must be a scalar or have shape (2, 2)"),
    (lambda: uc.TrackerGains(kr=0.0), ValueError, "kr must be > 0"),
    (lambda: uc.EstimatorGains(gamma1=[[1, 0], [0, -1]]), ValueError, "gamma1 must be positive definite"),
    (lambda: uc.EstimatorGains(gamma2=float("nan")), ValueError, "gamma2 must have only finite entries"),
    (lambda: uc.SampledIIEstimator(uc.EstimatorGains(), 0.0), ValueError, "period must be > 0"),
    (lambda: uc.SO2.from_matrix([[1, 0], [0, -1]]), ValueError, "determinant"),
    (lambda: uc.SO2.from_matrix([[2, 0], [0, 2]]), ValueError, "tolerance"),
    (lambda: uc.SO2(float("inf")), ValueError, "angle must be finite"),
    (lambda: uc.SimulationConfig(step=-0.1), ValueError, "step must be > 0"),
    (lambda: uc.SimulationConfig(duration=float("nan")), ValueError, "duration must be finite"),
    (lambda: uc.circle([0, 0], -1.0, 1.0), ValueError, "radius must be > 0"),
    (lambda: uc.from_samples([0, 1, 1], [[0, 0], [1, 0], [2, 0]]), ValueError, "times must be strictly increasing"),
    (lambda: uc.from_samples([0, 1, 2], [[0, 0], [1, 0]]), ValueError, "positions must have shape (3, 2)"),
    (lambda: uc.GeometricTracker().compute_batch(np.zeros((3, 2)), np.zeros(2), np.zeros((3, 2)), np.zeros((3, 2))), ValueError, "headings must have shape (3,)"),
    (lambda: uc.PiecewisePolynomial([0, 1], np.zeros((1, 3, 2))), ValueError, "coefficients must have shape (1, 2, k)"),
])
def test_bad_input_raises_naming_the_argument(call, exc, needle):
    with pytest.raises(exc) as info:
        call()
    assert needle in str(info.value)


def test_rejected_reset_keeps_estimator_state():
    est = uc.IIEstimator()
    est.reset([1.0, 2.0], [0.1, -0.1])
    before = est.state.copy()
    with pytest.raises(ValueError):
        est.reset([np.nan, 0.0])
    np.testing.assert_array_equal(est.state, before)


@pytest.mark.parametrize("obj", [
    uc.SO2(0.3), uc.TrackerGains(np.array([[1.0, 0.2], [0.2, 0.8]]), 3.0), uc.EstimatorGains(0.4, 0.05),
    uc.Disturbance.paper(), uc.Disturbance.constant([0.1, 0.2]), uc.Disturbance.rotating_drift([0.1, 0.2], -0.05),
    uc.Pose([1.0, 2.0], 0.5),
    uc.square(), uc.parabola(), uc.circle([1.0, 0.0], 2.0, 0.1, 0.3), uc.GeometricTracker(),
    uc.SimulationConfig.paper(120.0),
])
def test_pickle_round_trip_and_repr(obj):
    copy = pickle.loads(pickle.dumps(obj))
    assert repr(copy) == repr(obj)
    assert type(obj).__name__ in repr(obj)


def test_pickled_simulation_reproduces_the_run():
    sim = uc.ClosedLoopSimulation(uc.SimulationConfig.paper(30.0))
    again = pickle.loads(pickle.dumps(sim))
    a, b = sim.run(uc.square()), again.run(pickle.loads(pickle.dumps(uc.square())))
    np.testing.assert_array_equal(a.position, b.position)


def test_every_public_name_has_a_docstring():
    for name in uc.__all__:
        obj = getattr(uc, name)
        if isinstance(obj, type) or callable(obj):
            assert obj.__doc__, name


angles = st.floats(-50, 50, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(angles, angles)
def test_so2_log_exp_and_composition(a, b):
    r = uc.SO2(a) * uc.SO2(b)
    assert -np.pi < r.log() <= np.pi
    assert abs(np.angle(np.exp(1j * (a + b))) - r.log()) < 1e-9 or abs(abs(r.log()) - np.pi) < 1e-9
    m = r.matrix()
    np.testing.assert_allclose(m.T @ m, np.eye(2), atol=1e-14)
    np.testing.assert_allclose(r * np.array([1.0, 0.0]), m[:, 0], atol=1e-15)


def test_log_at_minus_pi_is_plus_pi():
    assert uc.SO2.from_cos_sin(-1.0, -0.0).log() == np.pi


def test_sampled_estimator_poles_are_exponentials():
    gains = uc.EstimatorGains(0.5, 0.0625)
    est = uc.SampledIIEstimator(gains, 0.05)
    poles = np.sort_complex(np.array(est.discrete_poles()))
    expected = np.exp(np.array(gains.poles()) * 0.05)
    np.testing.assert_allclose(np.abs(poles), np.abs(expected), atol=1e-6)
    from scipy.linalg import expm
    np.testing.assert_allclose(est.transition(), expm(gains.error_matrix() * 0.05), atol=1e-14)


def test_sampled_estimator_zero_steady_state_while_turning():
    """20 Hz, exact plant under zero-order hold, constant δ, on a circle (as in the C++ suite)."""
    h, delta = 0.05, np.array([0.12, -0.07])
    plant = uc.Unicycle(uc.Disturbance.constant(delta))
    tracker = uc.GeometricTracker()
    est = uc.SampledIIEstimator(uc.EstimatorGains.paper(), h)
    ref = uc.circle([0.0, 0.0], 1.5, 0.4)
    pose = uc.Pose([1.5, 0.0], 1.0)
    est.reset(pose.position, pose.heading)
    for k in range(4000):
        s = ref.evaluate(k * h)
        out = tracker.compute(pose.position, pose.heading, s.position, s.velocity, s.acceleration,
                              est.disturbance(), est.disturbance_rate())
        pose = plant.exact_step(pose, out.speed, out.yaw_rate, h)
        assert est.update(pose.position, pose.heading, out.speed, out.yaw_rate) == uc.Status.OK
    assert abs(out.yaw_rate) > 0.3
    assert np.linalg.norm(est.disturbance() - delta) < 1e-9


def test_rotating_drift_exact_step_matches_scipy():
    """δ(t) = exp(ωt) δ0 integrated by SciPy from an independent formula, against the exact step."""
    from scipy.integrate import solve_ivp

    d0, omega, v, r, t0, h = np.array([0.2, -0.1]), 0.3, 0.8, -1.3, 2.5, 0.7
    plant = uc.Unicycle(uc.Disturbance.rotating_drift(d0, omega))
    pose = uc.Pose([0.3, -0.4], 0.9)

    def rhs(t, y):
        c, s = np.cos(omega * t), np.sin(omega * t)
        drift = np.array([c * d0[0] - s * d0[1], s * d0[0] + c * d0[1]])
        return [v * np.cos(y[2]) + drift[0], v * np.sin(y[2]) + drift[1], r]

    sol = solve_ivp(rhs, (t0, t0 + h), [0.3, -0.4, 0.9], method="DOP853", rtol=1e-13, atol=1e-14)
    step = plant.exact_step(pose, v, r, h, t0)
    np.testing.assert_allclose(step.position, sol.y[:2, -1], atol=1e-12)
    assert abs(step.heading.log() - sol.y[2, -1]) < 1e-12


def test_sampled_estimator_lags_a_rotating_drift_as_predicted():
    """z1 obeys z̈1 + γ1 ż1 + γ2 z1 = δ̈ = −ω² δ: |z1| → ω²|δ0| / √((γ2 − ω²)² + ω²γ1²)."""
    omega, d0 = 0.1, np.array([0.03, 0.04])
    cfg = uc.SampledSimulationConfig(uc.ControllerConfig.paper(), uc.Disturbance.rotating_drift(d0, omega),
                                     [1.0, 0.0], np.pi / 2, duration=150.0)
    log = uc.SampledSimulation(cfg).run(uc.circle([0.0, 0.0], 1.0, 0.2))
    z = np.linalg.norm(np.asarray(log.disturbance) - np.asarray(log.estimate), axis=1)[np.asarray(log.time) > 110]
    expected = omega**2 * 0.05 / np.hypot(0.0625 - omega**2, omega * 0.5)
    np.testing.assert_allclose([z.min(), z.max()], expected, rtol=5e-3)


def test_stubs_list_every_name_of_the_module():
    import ast

    import unicycle._core as core

    stub = Path(uc.__file__).with_name("_core.pyi")
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(core) if not n.startswith("_")}
    assert public == declared
    assert (stub.parent / "py.typed").exists()


def _instances():
    tracker_out = uc.GeometricTracker().compute([0.1, 0.0], 0.2, [0.0, 0.0], [0.3, 0.0])
    est = uc.SampledIIEstimator(uc.EstimatorGains(), 0.01)
    est.reset([0.0, 0.0], 0.1, [0.01, 0.0])
    est.update([0.003, 0.0001], 0.1, 0.3, 0.0)
    ctl = uc.Controller(uc.ControllerConfig(input_delay=2), uc.square())
    ctl.reset([0.0, 0.0], 0.5)
    ctl.step(0.0, [0.0, 0.0], 0.5)
    extended = uc.SampledExtendedEstimator(uc.EstimatorGains(), uc.EstimatorModel.extended(), 0.01)
    extended.reset([0.0, 0.0], 0.1, [0.01, 0.0])
    extended.update([0.003, 0.0001], 0.1002, 0.3, 0.0)
    return {
        "SampledExtendedEstimator": extended, "EstimatorModel": uc.EstimatorModel(body_slip=True, filter_time=2.0),
        "ActuatorErrors": uc.ActuatorErrors(right_radius_scale=1.03, wheel_lag=0.05),
        "DisturbanceEstimate": uc.DisturbanceEstimate([0.1, 0.0], [0.0, 0.01], [0.0, 0.1], 0.02, 0.05),
        "SampledIIEstimator": est, "TrackerOutput": tracker_out,
        "ReferenceState": uc.ReferenceState([1.0, 2.0], [0.1, 0.0], [0.0, 0.01], uc.Direction.BACKWARD),
        "SimulationLog": uc.ClosedLoopSimulation(uc.SimulationConfig(duration=0.1)).run(uc.square()),
        "Command": uc.Command(0.2, 0.1), "CommandLimits": uc.CommandLimits(max_speed=0.3),
        "ProgressRegulation": uc.ProgressRegulation(tolerance=0.03, stall_detection=True),
        "TractionMonitoring": uc.TractionMonitoring(speed_threshold=0.1, recovery_yaw_rate=0.5),
        "LimitedCommand": uc.CommandLimiter(uc.CommandLimits(max_speed=0.3)).apply(uc.Command(1.0, 1.0)),
        "CommandLimiter": uc.CommandLimiter(uc.CommandLimits(max_speed=0.3)),
        "ControllerConfig": uc.ControllerConfig(period=0.02), "ControlOutput": ctl.step(0.01, [0.001, 0.0], 0.5),
        "Controller": ctl, "ControllerBank": uc.ControllerBank(uc.ControllerConfig(), 3, uc.square()),
        "SampledSimulationConfig": uc.SampledSimulationConfig(duration=2.0),
        "SampledLog": uc.SampledSimulation(uc.SampledSimulationConfig(duration=0.1)).run(uc.square()),
        "SampledSimulation": uc.SampledSimulation(uc.SampledSimulationConfig(duration=0.1)),
        "IIEstimator": uc.IIEstimator(), "Unicycle": uc.Unicycle(uc.Disturbance.paper()),
        "ClosedLoopSimulation": uc.ClosedLoopSimulation(uc.SimulationConfig(duration=1.0)),
        "TrajectoryConstraints": uc.TrajectoryConstraints(max_speed=0.4, max_yaw_rate=1.0),
        "Trajectory": uc.Trajectory([[0.0, 0.0, 0.0], [1.0, 0.5, 0.3]], uc.TrajectoryConstraints(max_speed=0.4)),
        "Route": uc.Route([[0.0, 0.0, 0.0], [1.0, 0.5, 0.3], [1.0, 0.5, 2.0]], uc.TrajectoryConstraints(max_speed=0.4)),
        "LtvUnicycleTracker": uc.LtvUnicycleTracker((0.1, 0.2, 1.0), (0.5, 1.5), max_speed=1.0, period=0.01),
        "DifferentialDrive": uc.DifferentialDrive(0.3, 0.05, 0.051),
        "YawRateFilter": uc.YawRateFilter(0.1, 0.01),
    }


def test_every_class_pickles():
    import unicycle._core as core

    instances = _all_instances()
    classes = [n for n in dir(core) if isinstance(getattr(core, n), type) and not issubclass(getattr(core, n), int)
               and not issubclass(getattr(core, n), BaseException) and not hasattr(getattr(core, n), "__members__")]
    covered = set(instances)
    assert set(classes) <= covered, set(classes) - covered
    for name, obj in instances.items():
        # Every protocol: 0 and 1 reduce through copyreg, which once aborted the interpreter.
        for protocol in range(pickle.HIGHEST_PROTOCOL + 1):
            copy = pickle.loads(pickle.dumps(obj, protocol=protocol))
            assert repr(copy) == repr(obj), (name, protocol)


def _all_instances():
    """One instance of every class of the module: _instances() and the ones test_baselines and the
    round-trip test pickle with other values."""
    return {**_instances(), "SO2": uc.SO2(0.3), "TrackerGains": uc.TrackerGains(), "EstimatorGains": uc.EstimatorGains(),
            "Disturbance": uc.Disturbance.paper(), "Pose": uc.Pose([1.0, 2.0], 0.5), "PiecewisePolynomial": uc.square(),
            "Circle": uc.circle([1.0, 0.0], 2.0, 0.1, 0.3), "SimulationConfig": uc.SimulationConfig.paper(120.0),
            "GeometricTracker": uc.GeometricTracker(), "KanayamaTracker": uc.KanayamaTracker(),
            "SamsonTracker": uc.SamsonTracker(), "OffsetPointTracker": uc.OffsetPointTracker(),
            "DynamicFeedbackLinearization": uc.DynamicFeedbackLinearization()}


def _stored_pickles():
    """Controllers pickled mid-run by the 0.1.0 release (data/make_controller_pickles.py), with
    the commands each gave over its next 50 steps."""
    with open(Path(__file__).parent / "data" / "controller_pickles_v1.pkl", "rb") as f:
        return pickle.load(f)["cases"]


def _unpickled(obj, state):
    fresh = type(obj).__new__(type(obj))
    fresh.__setstate__(state)
    return fresh


def test_a_pickled_state_of_a_length_no_version_wrote_is_refused():
    """Every class refuses a state one field longer than it writes and the empty state with a
    ValueError that names it and says how many fields it takes, instead of reading what is there and dropping
    the rest (a longer state) or failing with an IndexError (a shorter one). The versioned states
    load at every length a version wrote and at no length between: a Controller state of 16
    fields (the 15 of the version with the extended estimator and one of the three the next
    version added together) is refused."""
    import re

    for name, obj in _all_instances().items():
        state = obj.__getstate__()
        for bad in (state + (0.0,), ()):
            with pytest.raises(ValueError, match=f"pickled {name} state must have .* fields, got {len(bad)}$"):
                _unpickled(obj, bad)
            assert type(_unpickled(obj, state)) is type(obj), name
    controller = _instances()["Controller"]
    # The tuples of version 1 (the releases before the named state) load at every length one of
    # them wrote and at no length between.
    state = _stored_pickles()["default"]["state"]
    for size in (12, 13, 15, 18, 19, 21, 22, 24):
        assert type(_unpickled(controller, state[:size])) is uc.Controller
    for size in (14, 16, 17, 20, 23):
        with pytest.raises(ValueError, match=re.escape("Controller state must have 12, 13, 15, 18, 19, 21, 22 or "
                                                       f"24 fields, got {size}")):
            _unpickled(controller, state[:size])
    config = uc.ControllerConfig()
    for size in (16, 17, 19, 20):
        with pytest.raises(ValueError, match="ControllerConfig state must have 14, 15, 18, 21, 22, 23, 24 or 25 fields"):
            _unpickled(config, config.__getstate__()[:size])
    extended = _instances()["SampledExtendedEstimator"].__getstate__()
    with pytest.raises(ValueError, match="extended estimator state must have 10, 12, 16 or 18 fields, got 13"):
        _unpickled(_instances()["SampledExtendedEstimator"], extended[:3] + (extended[3][:13],))


def test_a_pickled_state_that_breaks_an_invariant_is_refused():
    """A state edited by hand cannot make what the constructors refuse: an SO2 that is not a
    rotation, a log whose columns have different lengths."""
    with pytest.raises(ValueError, match="SO2 state must be"):
        _unpickled(uc.SO2(0.0), (2.0, 0.0))
    with pytest.raises(ValueError, match="SO2 state must be"):
        _unpickled(uc.SO2(0.0), (float("nan"), 0.0))
    assert _unpickled(uc.SO2(0.3), uc.SO2(0.3).__getstate__()).angle() == uc.SO2(0.3).angle()
    log = _instances()["SimulationLog"]
    state = list(log.__getstate__())
    state[5] = state[5][:-1]
    with pytest.raises(ValueError, match="SimulationLog state: speed has"):
        _unpickled(log, tuple(state))
    sampled = _instances()["SampledLog"]
    state = list(sampled.__getstate__())
    state[2] = state[2][:-1]
    with pytest.raises(ValueError, match="SampledLog state: requested_yaw_rate has"):
        _unpickled(sampled, tuple(state))


def test_unpickled_controller_continues_identically():
    ctl = _instances()["Controller"]
    twin = pickle.loads(pickle.dumps(ctl))
    for k in range(2, 40):
        a = ctl.step(0.01 * k, [0.0015 * k, 0.0001 * k], 0.5 - 0.001 * k)
        b = twin.step(0.01 * k, [0.0015 * k, 0.0001 * k], 0.5 - 0.001 * k)
        assert (a.speed, a.yaw_rate) == (b.speed, b.yaw_rate)
    for x, y in zip(ctl.estimator_state, twin.estimator_state):
        assert x.tobytes() == y.tobytes()


def test_pickles_of_the_earlier_release_load_and_continue_as_they_did():
    """Every stored Controller (the default, the paper's, a delay line, LTV, the dynamic
    linearisation, the lag estimate) continues from its pickle with the commands the release that
    pickled it gave, bit for bit; the stored configuration loads as it was."""
    cases = _stored_pickles()
    for name, case in cases.items():
        if name == "config":
            assert repr(pickle.loads(case["pickle"])) == case["repr"]
            continue
        controller = pickle.loads(case["pickle"])
        for k, expected in zip(range(120, 170), case["steps"]):
            out = controller.step(0.01 * k, [0.05 + 0.0011 * k, -0.1 + 0.0007 * k], 0.3 + 0.002 * k)
            assert (out.speed, out.yaw_rate, int(out.status)) == tuple(expected), (name, k)
        assert len({s[:2] for s in case["steps"]}) > 10, name  # the run moves: not one repeated command


def test_the_controllers_state_is_written_by_field_name_with_a_version():
    """(version, {field: value}): every field by the name ControllerState gives it; a field missing
    or unknown, or a newer version, is refused naming it; a state that loads continues identically."""
    controller = _instances()["Controller"]
    version, fields = controller.__getstate__()
    assert version == 4
    assert {"config", "reference", "estimator", "extended", "pipeline", "head", "held", "stopped", "travel",
            "yaw_filter_stage", "reference_rate", "last_time", "progress_time", "paused", "traction_lost",
            "traction_residual"} <= set(fields)
    twin = _unpickled(controller, (version, dict(fields)))
    assert twin.__getstate__()[1].keys() == fields.keys()
    with pytest.raises(ValueError, match="lacks the field yaw_lead"):
        _unpickled(controller, (version, {k: v for k, v in fields.items() if k != "yaw_lead"}))
    with pytest.raises(ValueError, match="does not know: spin"):
        _unpickled(controller, (version, {**fields, "spin": 1.0}))
    with pytest.raises(ValueError, match="has version 5; this release reads versions 1 to 4"):
        _unpickled(controller, (5, dict(fields)))
    # version 3 (before traction monitoring) loads with the monitor at rest
    older = _unpickled(controller, (3, {k: v for k, v in fields.items() if not k.startswith("traction_")}))
    assert older.__getstate__()[1]["traction_lost"] is False
    with pytest.raises(ValueError, match="head must be in"):
        _unpickled(controller, (version, {**fields, "head": 40}))
