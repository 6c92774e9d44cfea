"""Nothing a user passes crashes the interpreter, yields a non-finite command with status OK, or
makes the command line print a traceback. Each test names the failure it guards against."""

import math
import pickle
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest
import unicycle as uc
from command_line import run_cli
from hypothesis import given
from hypothesis import strategies as st

FAULTS = {uc.Status.NON_FINITE_INPUT, uc.Status.INVALID_HEADING, uc.Status.OUT_OF_RANGE,
          uc.Status.TIME_NOT_INCREASING}


def run_in_subprocess(code, timeout=60):
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout)


# --- A missing reference used to dereference an empty optional (signal 11) ------------------

def test_a_missing_reference_is_a_type_error_naming_it():
    base = uc.SampledSimulationConfig(duration=1.0)
    with pytest.raises(TypeError, match="reference must be a PiecewisePolynomial or a Circle, got None"):
        uc.batch_simulate(base, None, seeds=[1])
    with pytest.raises(TypeError, match="reference"):
        uc.SampledSimulation(base).run(None)
    with pytest.raises(TypeError, match="reference must be"):
        uc.simulate(uc.SampledSimulationConfig(), None)
    with pytest.raises(TypeError, match="config must be"):
        uc.simulate(None, uc.square())
    with pytest.raises(TypeError, match="reference must be .* got str"):
        uc.batch_simulate(base, "square", seeds=[1])


# --- Finite but huge inputs used to give NaN commands with status OK ------------------------

def test_huge_finite_inputs_give_a_zero_command_and_leave_the_estimator_alone():
    ctl = uc.Controller(uc.ControllerConfig(limits=uc.CommandLimits(max_yaw_rate=1.0)), uc.square())
    ctl.reset([0.0, 0.0], 1.0)
    for k in range(50):
        ctl.step(0.01 * k, [0.0015 * k, 0.0], 1.0)
    before = [a.tobytes() for a in ctl.estimator_state]
    outs = [ctl.step(0.5, [1e160, 0.0], 1.0),
            ctl.step_with([0.075, 0.0], 1.0, [0.075, 0.0], [1.26e154, 0.0]),
            ctl.step(1e200, [0.075, 0.0], 1.0)]  # the square extrapolated far beyond its end
    for out in outs:
        assert out.status == uc.Status.OUT_OF_RANGE
        assert (out.speed, out.yaw_rate) == (0.0, 0.0)
    assert [a.tobytes() for a in ctl.estimator_state] == before
    good = ctl.step(0.51, [0.0765, 0.0], 1.0)
    assert good.status == uc.Status.OK and math.isfinite(good.speed) and math.isfinite(good.yaw_rate)
    with pytest.raises(uc.InvalidArgument, match="kp must have its largest eigenvalue ≤ 1000000"):
        uc.TrackerGains(1e154, 2.5)
    with pytest.raises(uc.InvalidArgument, match="gamma2"):
        uc.EstimatorGains(0.5, 1e154)


def test_time_that_does_not_increase_is_its_own_fault():
    ctl = uc.Controller(uc.ControllerConfig(), uc.square())
    ctl.reset([0.0, 0.0], 0.2)
    assert ctl.step(0.0, [0.0, 0.0], 0.2).status == uc.Status.OK
    assert ctl.step(0.01, [0.001, 0.0], 0.2).status == uc.Status.OK
    before = [a.tobytes() for a in ctl.estimator_state]
    for t in (0.01, 0.0, -5.0):
        out = ctl.step(t, [0.002, 0.0], 0.2)
        assert out.status == uc.Status.TIME_NOT_INCREASING and (out.speed, out.yaw_rate) == (0.0, 0.0)
        v, r, status = ctl.command(t, 0.002, 0.0, 0.2)
        assert status == int(uc.Status.TIME_NOT_INCREASING) and (v, r) == (0.0, 0.0)
    assert [a.tobytes() for a in ctl.estimator_state] == before


# --- Threads, pickling, counts ----------------------------------------------------------------

def test_thread_count_is_bounded_and_a_refused_thread_does_not_abort():
    base = uc.SampledSimulationConfig(duration=2.0)
    with pytest.raises(uc.InvalidArgument, match=r"threads must be in \[0, 1024\]"):
        uc.batch_simulate(base, uc.square(), seeds=np.arange(4), threads=2000)
    # Under an address-space limit most of 256 threads cannot get a stack: the batch runs on
    # the threads it has (it used to end in "terminate called without an active exception").
    result = run_in_subprocess("""
        import resource, numpy as np, unicycle as uc
        base = uc.SampledSimulationConfig(duration=2.0)
        expected = uc.batch_simulate(base, uc.square(), seeds=np.arange(300), threads=1)["rms_position_error"]
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        used = int(open("/proc/self/statm").read().split()[0]) * resource.getpagesize()
        resource.setrlimit(resource.RLIMIT_AS, (used + 400 * 2**20, hard))
        got = uc.batch_simulate(base, uc.square(), seeds=np.arange(300), threads=1000)["rms_position_error"]
        print("same" if np.array_equal(got, expected) else "different")
    """)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "same"


def test_seeds_are_whole_numbers_in_range():
    base = uc.SampledSimulationConfig(duration=1.0)
    for bad in (np.nan, -1.0, 1e30, np.inf, 1.5):
        with pytest.raises(ValueError, match=r"seeds must be whole numbers in \[0, 2\^53\]"):
            uc.batch_simulate(base, uc.square(), seeds=[1.0, bad])


def test_durations_whose_sample_count_overflows_are_refused():
    with pytest.raises(uc.InvalidArgument, match="duration must be at most"):
        uc.SampledSimulationConfig(duration=1e17)
    with pytest.raises(uc.InvalidArgument, match="duration must be at most"):
        uc.SimulationConfig(duration=1e17)


def test_heading_tolerance_is_bounded_and_matrices_use_it():
    with pytest.raises(uc.InvalidArgument, match="heading_tolerance must be ≤ 0.5"):
        uc.ControllerConfig(heading_tolerance=2.0)
    ctl = uc.Controller(uc.ControllerConfig(heading_tolerance=1e-3), uc.square())
    ctl.reset([0.0, 0.0], 0.0)
    c, s = math.cos(0.3) * (1 + 1e-5), math.sin(0.3) * (1 + 1e-5)  # 1e-5 off: within 1e-3
    assert ctl.step(0.0, [0.0, 0.0], np.array([[c, -s], [s, c]])).status == uc.Status.OK
    assert ctl.step(0.01, [0.0, 0.0], np.array([[c, -s], [s, 0.5]])).status == uc.Status.INVALID_HEADING


def test_limiter_meets_the_yaw_acceleration_limit_when_a_wheel_limit_binds():
    limits = uc.CommandLimits(max_wheel_speed=0.3462 / 0.05, track_width=0.5, wheel_radius=0.05,
                              max_acceleration=1.0, max_yaw_acceleration=3.0)
    limiter = uc.CommandLimiter(limits)
    previous = uc.Command(0.2308, 0.4615)
    out = limiter.apply(uc.Command(1.0, 0.0), previous, 0.01).command
    assert abs(out.yaw_rate - previous.yaw_rate) <= 0.03 + 1e-12
    assert limiter.within_limits(out)


# --- The GIL, long runs, Ctrl-C and progress ------------------------------------------------

@pytest.mark.parametrize("call", ["evaluate_many", "compute_batch"])
def test_long_array_calls_release_the_gil(call):
    n = 3_000_000 if call == "evaluate_many" else 1_000_000
    square, tracker = uc.square(), uc.GeometricTracker()
    x, zeros, ones = np.random.default_rng(1).normal(size=(n, 2)), np.zeros(n), np.ones((n, 2))
    running = threading.Event()

    def work():
        running.set()
        if call == "evaluate_many":
            square.evaluate_many(np.linspace(0.0, 120.0, n))
        else:
            tracker.compute_batch(x, zeros, np.zeros((n, 2)), ones)
        running.clear()

    worker = threading.Thread(target=work)
    worker.start()
    running.wait()
    count = 0
    while running.is_set():
        count += 1
    worker.join()
    assert count > 1000  # this thread ran while the C++ loop did


def test_results_too_large_for_memory_are_a_memory_error_that_says_so():
    # 1e11 steps are within the sample-count bound but not within any machine's memory; the C++
    # vector's length_error / bad_alloc used to surface as "vector::_M_default_append".
    with pytest.raises(MemoryError, match="too large to hold in memory"):
        uc.ClosedLoopSimulation(uc.SimulationConfig(duration=1e9, step=0.01)).run(uc.square())
    with pytest.raises(MemoryError, match="too large to hold in memory"):
        uc.batch_simulate(uc.SampledSimulationConfig(duration=1e9), uc.square(), seeds=[1, 2], record_every=1)


def test_progress_is_reported_and_reaches_the_total():
    seen = []
    cfg = uc.SampledSimulationConfig(duration=100.0)
    log = uc.SampledSimulation(cfg).run(uc.square(), progress=lambda done, total: seen.append((done, total)))
    assert len(log) == 10001
    assert seen[-1] == (10001, 10001)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))


def test_ctrl_c_stops_a_long_batch_cleanly():
    proc = subprocess.Popen([sys.executable, "-c", textwrap.dedent("""
        import numpy as np, unicycle as uc
        print("start", flush=True)
        uc.batch_simulate(uc.SampledSimulationConfig(duration=1e5), uc.square(), seeds=np.arange(64), threads=1)
        print("finished")
    """)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout.readline().strip() == "start"
    time.sleep(1.0)
    proc.send_signal(signal.SIGINT)
    start = time.monotonic()
    out, err = proc.communicate(timeout=30)
    assert time.monotonic() - start < 10  # 64 runs of 1e7 samples would take minutes
    assert "KeyboardInterrupt" in err and "finished" not in out


# --- Property-based: every public entry point with generated extreme values ----------------

EXTREME = st.one_of(
    st.sampled_from([0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 1e300, -1e300,
                     1.7976931348623157e308, math.inf, -math.inf, math.nan, 1e154, 1.26e154, 1e9]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(-10, 10),
)
# Arguments that are not a number or an array of numbers at all.
JUNK = st.sampled_from([None, "x", [1.0], [[1.0, 2.0]], {"a": 1}, np.zeros(3), np.zeros((3, 3)),
                        np.array(["a", "b"]), np.zeros(2, dtype=complex), object()])
VECTOR = st.one_of(st.tuples(EXTREME, EXTREME).map(list), JUNK)
SCALAR = st.one_of(EXTREME, JUNK)
DOCUMENTED = (TypeError, ValueError)  # uc.InvalidArgument is a ValueError


def _finite_or_documented(fn, *args):
    try:
        return fn(*args)
    except DOCUMENTED:
        return None


@given(VECTOR, SCALAR, VECTOR, VECTOR, VECTOR, VECTOR, VECTOR, SCALAR)
def test_per_step_calls_give_finite_commands_or_documented_errors(x, h, rp, rv, ra, d, dr, t):
    cfg = uc.ControllerConfig(limits=uc.CommandLimits(max_speed=0.5, max_yaw_rate=2.0))
    ctl = uc.Controller(cfg, uc.square())
    ctl.reset([0.0, 0.0], 0.1)
    calls = [
        lambda: uc.GeometricTracker().compute(x, h, rp, rv, ra, d, dr),
        lambda: uc.GeometricTracker().compute_extended(x, h, rp, rv, ra, uc.DisturbanceEstimate(d, dr, d, 0.05, 0.1, 0.2)),
        lambda: uc.GeometricTracker().compute_extended(
            x, h, rp, rv, ra, uc.DisturbanceEstimate(d, dr, d, 0.05, 0.1, 0.2, speed_scale=-0.85)),
        lambda: uc.KanayamaTracker().compute(x, h, rp, rv, ra),
        lambda: uc.SamsonTracker().compute(x, h, rp, rv, ra),
        lambda: uc.OffsetPointTracker().compute(x, h, rp, rv, ra),
        lambda: ctl.step(t, x, h),
        lambda: ctl.step_with(x, h, rp, rv, ra),
        lambda: ctl.command(t, x[0], x[1], h) if isinstance(x, list) and len(x) == 2 else ctl.command(t, x, x, h),
    ]
    for call in calls:
        out = _finite_or_documented(call)
        if out is None:
            continue
        if isinstance(out, tuple):
            v, r, status = out[0], out[1], out[-1]
        else:
            v, r, status = out.speed, out.yaw_rate, out.status
        assert math.isfinite(v) and math.isfinite(r), (out, x, h, rp, rv, ra)
        if status in FAULTS or status in {int(f) for f in FAULTS}:
            assert (v, r) == (0.0, 0.0)
    # The controller is still usable and finite after whatever it was fed.
    out = ctl.step_with([0.0, 0.0], 0.1, [0.1, 0.0], [0.15, 0.0])
    assert math.isfinite(out.speed) and math.isfinite(out.yaw_rate)
    assert all(np.all(np.isfinite(a)) for a in ctl.estimator_state)


@given(SCALAR, SCALAR, SCALAR, SCALAR)
def test_constructors_and_configs_validate_or_raise_documented_errors(a, b, c, d):
    builders = [
        lambda: uc.SO2(a), lambda: uc.SO2.from_cos_sin(a, b), lambda: uc.SO2.exp(a),
        lambda: uc.TrackerGains(a, b), lambda: uc.EstimatorGains(a, b),
        lambda: uc.CommandLimits(max_speed=a, max_yaw_rate=b, max_acceleration=c, max_yaw_acceleration=d),
        lambda: uc.CommandLimits(max_wheel_speed=a, track_width=b, wheel_radius=c),
        lambda: uc.ControllerConfig(period=a, heading_tolerance=b, stop_speed=c, stop_tolerance=d),
        lambda: uc.SampledSimulationConfig(duration=a, start_time=b, position_noise=c, heading_noise=d),
        lambda: uc.SimulationConfig(duration=a, step=b),
        lambda: uc.SampledIIEstimator(uc.EstimatorGains(), a),
        lambda: uc.EstimatorModel(yaw_scale=True, yaw_scale_rate=a, max_yaw_scale=b, yaw_bias_gain=c, filter_time=d),
        lambda: uc.DisturbanceEstimate(yaw_bias=a, yaw_bias_per_speed=b, yaw_scale=c),
        lambda: uc.EstimatorModel(actuator_lag=True, max_actuator_lag=a, actuator_lag_weight=b, body_slip_gain=c),
        lambda: uc.DisturbanceEstimate(actuator_lag=a, yaw_scale=b),
        lambda: uc.DisturbanceEstimate(speed_scale=a, body_slip=[b, c]),
        lambda: uc.EstimatorModel(speed_scale=True, body_slip_gain=a, max_body_slip=b, body_slip_speed=c),
        lambda: uc.circle([a, b], c, d), lambda: uc.line([a, b], [c, d], 1.0), lambda: uc.square(a),
        lambda: uc.parabola(a, b), lambda: uc.Disturbance.constant([a, b]),
        lambda: uc.Disturbance.speed_proportional_slip(a, b), lambda: uc.Disturbance.rotating_drift([a, b], c),
        lambda: uc.rest_to_rest([[0.0, 0.0], [a, b]], [c], 0.0),
    ]
    for build in builders:
        obj = _finite_or_documented(build)
        if obj is None:
            continue
        for protocol in (0, 2, pickle.HIGHEST_PROTOCOL):  # every accepted object pickles back
            assert repr(pickle.loads(pickle.dumps(obj, protocol=protocol))) == repr(obj)


@given(SCALAR, VECTOR, SCALAR)
def test_references_evaluate_to_finite_states_or_out_of_range_commands(t, x, h):
    for ref in (uc.square(), uc.parabola(), uc.circle([0.0, 0.0], 2.0, 0.1)):
        state = _finite_or_documented(ref.evaluate, t)
        if state is not None:
            ctl = uc.Controller(uc.ControllerConfig(), ref)
            out = _finite_or_documented(ctl.step, t, x, h)
            assert out is None or (math.isfinite(out.speed) and math.isfinite(out.yaw_rate))


@given(st.one_of(st.none(), st.integers(-3, 3), st.floats(allow_nan=True), JUNK))
def test_batch_and_simulate_take_only_documented_errors(value):
    base = uc.SampledSimulationConfig(duration=0.5)
    for call in (lambda: uc.batch_simulate(base, uc.square(), seeds=value),
                 lambda: uc.batch_simulate(base, uc.square(), initial_headings=value),
                 lambda: uc.batch_simulate(base, uc.square(), kp=value),
                 lambda: uc.batch_simulate(base, value),
                 lambda: uc.simulate(base, value),
                 lambda: uc.batch_simulate(base, uc.square(), seeds=[1], threads=value)):
        out = _finite_or_documented(call)
        if isinstance(out, dict):
            assert all(np.all(np.isfinite(np.asarray(v, float))) for v in out.values())


def test_huge_arrays_and_wrong_dtypes_are_named():
    tracker = uc.GeometricTracker()
    n = 200_000
    out = tracker.compute_batch(np.full((n, 2), 1e300), np.zeros(n), np.zeros((n, 2)), np.ones((n, 2)))
    assert np.all(np.isfinite(out["speed"])) and np.all(out["status"] == int(uc.Status.OUT_OF_RANGE))
    with pytest.raises(TypeError, match="positions must hold real numbers"):
        tracker.compute_batch(np.zeros((2, 2), complex), np.zeros(2), np.zeros((2, 2)), np.ones((2, 2)))
    with pytest.raises(ValueError, match="headings must have shape"):
        tracker.compute_batch(np.zeros((2, 2)), np.zeros(3), np.zeros((2, 2)), np.ones((2, 2)))


# --- The command line: one line naming the key or the option, exit status 2 -----------------

cli = run_cli


def assert_one_line_error(result, *words):
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert "Traceback" not in result.stderr, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


GOOD = """
duration = 3.0
[reference]
type = "circle"
center = [0.0, 0.0]
radius = 2.0
angular_rate = 0.1
[gains]
kp = 0.7
kr = 2.5
[disturbance]
type = "slip"
delta_x = 0.1
delta_y = 0.1
[initial]
heading = 0.5
"""


@pytest.mark.parametrize("line, replacement, key", [
    ("duration = 3.0", "duration = [3]", "duration must be a number"),
    ("duration = 3.0", 'duration = "3"', "duration must be a number"),
    ("duration = 3.0", "duration = true", "duration must be a number"),
    ("duration = 3.0", "duration = 2026-12-14", "duration must be a number"),
    ("kr = 2.5", "kr = [2.5]", "gains.kr must be a number"),
    ("kp = 0.7", "kp = {a = 1}", "gains.kp must be a number or an array"),
    ("kp = 0.7", 'kp = "x"', "gains.kp must be a number or an array"),
    ("radius = 2.0", "radius = false", "reference.radius must be a number"),
    ("center = [0.0, 0.0]", 'center = ["a", 0.0]', "reference.center must be an array of numbers"),
    ("center = [0.0, 0.0]", "center = [[0.0], [0.0, 1.0]]", "reference.center must be"),
    ("delta_x = 0.1", "delta_x = [0.1]", "disturbance.delta_x must be a number"),
    ("heading = 0.5", "heading = true", "initial.heading must be a number"),
    ("duration = 3.0", "duration = 1e12", "duration must be at most"),
    ("duration = 3.0", "duration = 1e9", "GiB for the log"),
])
def test_simulate_refuses_values_of_the_wrong_type_naming_the_key(tmp_path, line, replacement, key):
    path = tmp_path / "s.toml"
    path.write_text(GOOD.replace(line, replacement, 1))
    assert_one_line_error(cli("simulate", str(path)), key)


def test_figure_eight_laps_must_be_a_whole_number(tmp_path):
    path = tmp_path / "f.toml"
    path.write_text('duration = 3.0\n[reference]\ntype = "figure_eight"\nlaps = true\n')
    assert_one_line_error(cli("simulate", str(path)), "reference.laps must be a whole number")


def test_paths_that_cannot_be_used_are_named_before_any_run(tmp_path):
    good = tmp_path / "s.toml"
    good.write_text(GOOD)
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    assert_one_line_error(cli("simulate", str(tmp_path)), "is a directory")
    assert_one_line_error(cli("simulate", str(good), "--out", str(a_file)), "--out", "is a file")
    assert_one_line_error(cli("simulate", str(good), "--out", str(a_file / "below")), "--out", "cannot write")
    assert_one_line_error(cli("simulate", str(good), "--out", str(tmp_path / ("n" * 300))), "--out", "cannot write")
    assert_one_line_error(cli("reproduce", "square", "--out", str(a_file)), "--out", "is a file")
    start = time.monotonic()
    assert_one_line_error(cli("compare", "--scenario", "circle", "--out", str(a_file)), "--out", "is a file")
    assert time.monotonic() - start < 20  # found before the study, not after it


def test_a_scenario_file_for_compare_is_type_checked(tmp_path):
    path = tmp_path / "mine.toml"
    path.write_text(GOOD.replace("duration = 3.0", "duration = true"))
    assert_one_line_error(cli("compare", "--scenario-file", str(path), "--no-plots", "--no-roa",
                              "--out", str(tmp_path / "out")), "duration must be a number")


def test_a_bug_still_shows_its_traceback(monkeypatch, tmp_path):
    from unicycle import cli as command_line

    def broken(*args, **kwargs):
        raise ValueError("a bug, not a user error")

    monkeypatch.setattr(command_line, "reproduce", broken)
    with pytest.raises(ValueError, match="a bug"):
        command_line.main(["reproduce", "square", "--out", str(tmp_path / "figures")])
