"""Routes (unicycle.Route): a planner's poses turned into drives, reversals and turns in place.
The turn profile against an independent time-optimal profile written here, the law's
turn-in-place branch against its formula, and the closed loop through the Python API."""

import pickle

import numpy as np
import pytest
import unicycle as uc
from hypothesis import given, settings
from hypothesis import strategies as st

LIMITS = dict(max_speed=0.4, max_acceleration=0.4, max_deceleration=0.4, max_centripetal_acceleration=0.2,
              max_yaw_rate=1.0, max_yaw_acceleration=2.0)

# along x, a quarter turn in place, along y, half a turn, back down y, a quarter turn, and
# backwards along x: every kind of leg
POSES = np.array([[0, 0, 0], [1.5, 0, 0], [1.5, 0, np.pi / 2], [1.5, 1.5, np.pi / 2], [1.5, 1.5, -np.pi / 2],
                  [1.5, 0.5, -np.pi / 2], [1.5, 0.5, 0], [0.5, 0.5, 0]], float)


def wrap(a):
    return np.angle(np.exp(1j * np.asarray(a)))


def turn_profile(angle, rate, accel, tau):
    """The time-optimal rest-to-rest turn under |r| ≤ rate, |ṙ| ≤ accel (bang-coast-bang),
    written from its phases: the angle turned at tau and the total time."""
    a = abs(angle)
    peak = min(rate, np.sqrt(a * accel))
    ramp = peak / accel
    cruise = max(0.0, a / peak - ramp)
    total = 2 * ramp + cruise
    tau = np.clip(tau, 0, total)
    up = 0.5 * accel * np.minimum(tau, ramp) ** 2
    flat = peak * np.clip(tau - ramp, 0, cruise)
    down_t = np.clip(tau - ramp - cruise, 0, ramp)
    down = peak * down_t - 0.5 * accel * down_t**2
    return np.sign(angle) * (up + flat + down), total


def test_a_route_splits_poses_into_drives_turns_and_reversals():
    route = uc.Route(POSES, uc.TrajectoryConstraints(**LIMITS))
    legs = route.legs
    assert [leg["kind"] for leg in legs] == [uc.LegKind.DRIVE, uc.LegKind.TURN] * 3 + [uc.LegKind.DRIVE]
    assert [leg["direction"] for leg in legs if leg["kind"] == uc.LegKind.DRIVE] == [
        uc.Direction.FORWARD, uc.Direction.FORWARD, uc.Direction.FORWARD, uc.Direction.BACKWARD]
    np.testing.assert_allclose([leg["angle"] for leg in legs if leg["kind"] == uc.LegKind.TURN],
                               [np.pi / 2, np.pi, np.pi / 2], atol=1e-12)
    assert route.length == pytest.approx(1.5 + 1.5 + 1.0 + 1.0, rel=1e-3)
    assert route.duration == pytest.approx(sum(leg["duration"] for leg in legs))
    s = route.samples
    assert np.all(np.diff(s["t"]) > 0)
    back = s["leg"] == 6
    assert np.all(s["speed"][back] <= 0) and s["speed"][back].min() < -0.3  # driven backwards ...
    np.testing.assert_allclose(wrap(s["heading"][back]), 0, atol=1e-9)  # ... facing along +x
    turning = np.isin(s["leg"], [1, 3, 5])
    assert np.all(s["speed"][turning] == 0)
    assert np.abs(s["yaw_rate"]).max() <= LIMITS["max_yaw_rate"] * (1 + 1e-12)
    assert np.abs(s["speed"]).max() <= LIMITS["max_speed"] * (1 + 1e-12)


@settings(max_examples=60, deadline=None)
@given(angle=st.floats(-3.1, 3.1).filter(lambda a: abs(a) > 1e-3), rate=st.floats(0.2, 3), accel=st.floats(0.2, 5),
       width=st.floats(0.1, 0.6))
def test_a_turn_in_place_is_the_time_optimal_profile_of_its_wheel_limits(angle, rate, accel, width):
    """The turn's limits are the constraints' own (max_yaw_rate, max_yaw_acceleration) within the
    wheels' (each wheel no faster than max_speed, no harder than max_acceleration): the profile
    equals the bang-coast-bang one written here at every sample."""
    c = uc.TrajectoryConstraints(max_speed=0.5, max_acceleration=0.5, max_deceleration=0.7, max_yaw_rate=rate,
                                 max_yaw_acceleration=accel, track_width=width)
    route = uc.Route(np.array([[1, 2, 0.3], [1, 2, 0.3 + angle]]), c)
    w = min(rate, 0.5 / (width / 2))
    a = min(accel, 0.5 / (width / 2))
    leg = route.legs[0]
    assert leg["kind"] == uc.LegKind.TURN
    s = route.samples
    phi, total = turn_profile(angle, w, a, s["t"])
    assert route.duration == pytest.approx(total, rel=1e-12)
    np.testing.assert_allclose(wrap(s["heading"] - 0.3 - phi), 0, atol=1e-9)
    for t in np.linspace(0, total, 17):
        state = route.evaluate(t)
        assert state.has_heading and np.all(state.velocity == 0)
        assert wrap(state.heading - 0.3 - turn_profile(angle, w, a, t)[0]) == pytest.approx(0, abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(error=st.floats(-1.5, 1.5), yaw_rate=st.floats(-2, 2), heading=st.floats(-3, 3),
       mode=st.sampled_from([uc.HeadingMode.FORWARD_ONLY, uc.HeadingMode.BIDIRECTIONAL]))
def test_the_law_in_a_turn_in_place_is_its_feedback_on_the_reference_heading(error, yaw_rate, heading, mode):
    """At the reference's point (u = 0) the law holds the reference's heading and rate:
    r = r_d − (k_r/2) tr/(1 + tr²) e_R (the paper's; the one-way law's up to its peak at
    tr = 2/√6, then k_r √5/10 sign(e_R)), v = 0."""
    gains = uc.TrackerGains(kp=1.0, kr=10.0)
    tracker = uc.GeometricTracker(gains, mode=mode)
    out = tracker.compute([0.2, -0.1], heading + error, [0.2, -0.1], [0, 0], [0, 0], [0, 0], [0, 0],
                          reference_heading=heading, reference_yaw_rate=yaw_rate)
    tr = 2 * np.cos(error)
    if mode == uc.HeadingMode.FORWARD_ONLY and tr < 2 / np.sqrt(6):
        expected = yaw_rate - 10.0 * np.sqrt(5) / 10 * (1 if np.sin(error) >= 0 else -1)
    else:
        expected = yaw_rate - 10.0 / 2 * tr / (1 + tr**2) * np.sin(error)
    assert out.yaw_rate == pytest.approx(expected, abs=1e-12)
    assert out.speed == pytest.approx(0, abs=1e-15)
    assert out.status == uc.Status.DEGENERATE_REFERENCE


def test_the_controller_follows_a_route_through_the_simulation():
    """The default controller, 100 Hz on the exact plant: forwards on the forward legs, backwards
    on the reversed one, within 0.3° of the reference's heading at the end of every turn in place
    (the zero-order hold's lag α h / (2 k_r/5) = 0.29°), and at the last pose within 2 mm (the
    100 Hz loop's own first-order error) and 0.1°."""
    route = uc.Route(POSES, uc.TrajectoryConstraints(**LIMITS))
    run = uc.simulate(uc.SampledSimulationConfig(duration=route.duration + 3), route.reference())
    states = [route.evaluate(t, uc.Side.RIGHT) for t in run.t]
    direction = np.array([int(s.direction) for s in states])
    # in a turn in place (a stop) the position is held both ways, at most stop_speed
    stop_speed = uc.ControllerConfig().stop_speed
    slack = np.where([np.linalg.norm(s.velocity) < stop_speed for s in states], stop_speed, 0.0)
    assert (run.v + slack)[direction == int(uc.Direction.FORWARD)].min() >= 0
    assert (run.v - slack)[direction == int(uc.Direction.BACKWARD)].max() <= 0
    for leg in route.legs:
        if leg["kind"] == uc.LegKind.TURN:
            end = leg["start"] + leg["duration"]
            k = int(np.searchsorted(run.t, end))
            assert abs(wrap(run.theta[k] - route.evaluate(run.t[k]).heading)) < np.radians(0.3), leg
    assert np.linalg.norm(run.X[-1] - POSES[-1, :2]) < 2e-3
    assert abs(wrap(run.theta[-1] - POSES[-1, 2])) < np.radians(0.1)


def test_routes_and_their_references_pickle_with_their_headings():
    route = uc.Route(POSES, uc.TrajectoryConstraints(**LIMITS))
    again = pickle.loads(pickle.dumps(route))
    assert again.duration == route.duration
    ref = route.reference()
    assert ref.has_heading
    copy = pickle.loads(pickle.dumps(ref))
    for t in np.linspace(0, route.duration, 101):
        a, b = ref.evaluate(t), copy.evaluate(t)
        assert (a.has_heading, a.direction) == (b.has_heading, b.direction)
        np.testing.assert_array_equal(a.position, b.position)
        if a.has_heading:  # headings pickle as angles: to the last bit of the angle
            assert a.heading == pytest.approx(b.heading, abs=1e-15)
            assert a.yaw_rate == b.yaw_rate
    state = route.evaluate(route.legs[1]["start"] + 0.3)
    back = pickle.loads(pickle.dumps(state))
    assert (back.has_heading, back.yaw_rate) == (True, state.yaw_rate)
    assert back.heading == pytest.approx(state.heading, abs=1e-15)


@pytest.mark.parametrize("make,needle", [
    (lambda: uc.Route(POSES, uc.TrajectoryConstraints(reversed=True)), "reversed"),
    (lambda: uc.Route(np.array([[0, 0, 0], [0, 0, 0]])), "poses"),
    (lambda: uc.ReferenceState([0, 0], [0, 0], yaw_rate=1.0), "yaw_rate needs a heading"),
    (lambda: uc.ReferenceState([0, 0], [0, 0], heading=np.inf), "heading must be finite"),
    (lambda: uc.PiecewisePolynomial([0, 1], np.zeros((1, 2, 1)), headings=[0.0, 1.0]), "headings must hold one"),
    (lambda: uc.TrajectoryConstraints(max_yaw_acceleration=0), "max_yaw_acceleration"),
])
def test_bad_route_input_names_the_argument(make, needle):
    with pytest.raises(uc.InvalidArgument, match=needle):
        make()


def test_the_plan_command_plans_a_route_and_its_csv_reads_back_as_the_same_reference(tmp_path):
    """`unicycle plan` on the robot's poses with a turn in place and a reversal: a CSV (no WPILib
    JSON: it has no turn in place) whose reference has the route's positions, its directions leg by
    leg and its heading through each turn."""
    from command_line import run_cli
    from unicycle import paths

    f = tmp_path / "poses.csv"
    f.write_text("x,y,heading\n" + "\n".join(",".join(f"{v:.17g}" for v in row) for row in POSES) + "\n")
    out = tmp_path / "out"
    options = ["--max-speed", "0.4", "--max-acceleration", "0.4", "--max-centripetal-acceleration", "0.2",
               "--max-yaw-rate", "1.0", "--max-yaw-acceleration", "2.0"]
    proc = run_cli("plan", str(f), *options, "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "3 turns in place: no WPILib JSON" in proc.stdout
    assert not (out / "trajectory.json").exists() and (out / "figures" / "trajectory.png").stat().st_size > 10_000
    route = uc.Route(POSES, uc.TrajectoryConstraints(**LIMITS))
    assert f"in {route.duration:.3f} s" in proc.stdout
    written = paths.read_trajectory_csv(out / "trajectory.csv")
    expected = route.reference()
    for leg in route.legs:
        for t in leg["start"] + leg["duration"] * np.array([0.1, 0.37, 0.5, 0.81]):
            a, b = written.evaluate(t), expected.evaluate(t)
            np.testing.assert_allclose(a.position, b.position, atol=1e-5)
            assert a.direction == b.direction or leg["kind"] == uc.LegKind.TURN, (leg, t)
            if leg["kind"] == uc.LegKind.TURN:
                assert a.has_heading and abs(wrap(a.heading - b.heading)) < 1e-4, (leg, t)
                assert a.yaw_rate == pytest.approx(b.yaw_rate, abs=1e-3)
    with pytest.raises(uc.InvalidArgument, match="no turn in place"):
        paths.to_wpilib_json(route)
    # a route without turns keeps its WPILib JSON, reversals written as WPILib writes them
    straight = uc.Route(np.array([[0, 0, 0], [1, 0, 0], [0.5, 0, 0]]), uc.TrajectoryConstraints(max_speed=0.4))
    states = paths.to_wpilib_json(straight)
    v = np.array([s["velocity"] for s in states])
    assert v.max() > 0.3 and v.min() < -0.3  # forwards, then backwards facing the same way
    assert {round(s["pose"]["rotation"]["radians"], 12) for s in states} == {0.0}


def test_unicycle_simulate_runs_what_unicycle_plan_wrote(tmp_path):
    """[reference] type = "trajectory", file = "...": the plan's CSV (a route with its turns and
    reversal) run by `unicycle simulate`, the file found beside the scenario file; a missing file
    or another suffix is named."""
    from command_line import run_cli

    f = tmp_path / "poses.csv"
    f.write_text("x,y,heading\n" + "\n".join(",".join(f"{v:.17g}" for v in row) for row in POSES) + "\n")
    plan = run_cli("plan", str(f), "--max-speed", "0.4", "--max-acceleration", "0.4", "--max-yaw-rate", "1.0",
                   "--out", str(tmp_path / "plan"))
    assert plan.returncode == 0, plan.stderr
    route = uc.Route(POSES, uc.TrajectoryConstraints(max_speed=0.4, max_acceleration=0.4, max_deceleration=0.4,
                                                     max_yaw_rate=1.0))
    scenario = tmp_path / "route.toml"
    scenario.write_text(f'duration = {route.duration + 3:.3f}\n[reference]\ntype = "trajectory"\n'
                        'file = "plan/trajectory.csv"\n')
    run = run_cli("simulate", str(scenario), "--out", str(tmp_path / "run"))
    assert run.returncode == 0, run.stderr
    # the run's reference is the file's, and the file's is the route's
    table = np.genfromtxt(tmp_path / "run" / "route.csv", delimiter=",", names=True)
    from unicycle import paths

    written = paths.read_trajectory_csv(tmp_path / "plan" / "trajectory.csv")
    for k in range(0, len(table), 97):
        t = table["t"][k]
        np.testing.assert_allclose([table["x_d"][k], table["y_d"][k]], written.evaluate(t).position, atol=1e-12)
    s = route.samples
    for k in range(0, len(s["t"]) - 1, 53):  # through every sample of the route
        np.testing.assert_allclose(written.evaluate(s["t"][k], uc.Side.RIGHT).position, [s["x"][k], s["y"][k]],
                                   atol=1e-9)
    for text, needle in (('file = "nowhere.csv"', "no such file"), ('file = "route.toml"', ".csv or WPILib .json")):
        scenario.write_text(f'duration = 10\n[reference]\ntype = "trajectory"\n{text}\n')
        bad = run_cli("simulate", str(scenario))
        assert bad.returncode == 2 and needle in bad.stderr and "Traceback" not in bad.stderr


@st.composite
def planner_poses(draw):
    """Poses as a planner may give them: moves forwards and backwards, repeated points with new
    headings (turns in place), repeated poses, and now and then a value no robot has."""
    n = draw(st.integers(2, 7))
    p, heading, rows = np.zeros(2), draw(st.floats(-3.1, 3.1)), []
    for _ in range(n):
        rows.append([p[0], p[1], heading])
        kind = draw(st.sampled_from(["forward", "backward", "turn", "same"]))
        if kind == "turn":
            heading += draw(st.floats(-3.2, 3.2))
        elif kind in ("forward", "backward"):
            sign = 1 if kind == "forward" else -1
            turn = draw(st.floats(-0.8, 0.8))
            p = p + sign * draw(st.floats(0.05, 2.0)) * np.array([np.cos(heading + turn / 2), np.sin(heading + turn / 2)])
            heading += turn
    poses = np.array(rows)
    if draw(st.integers(0, 9)) == 0:
        poses[draw(st.integers(0, n - 1)), draw(st.integers(0, 2))] = draw(st.sampled_from([np.nan, np.inf, 1e300]))
    return poses


@settings(max_examples=150, deadline=None)
@given(poses=planner_poses(), speed=st.floats(0.1, 2.0), rate=st.one_of(st.none(), st.floats(0.2, 4.0)))
def test_any_planner_path_is_a_route_within_its_limits_or_a_named_error(poses, speed, rate):
    """Whatever the poses, a Route is built and keeps its limits at every sample (the speed, the
    yaw rate in its turns, the direction its legs say), or the error is an InvalidArgument that
    names the poses."""
    c = uc.TrajectoryConstraints(max_speed=speed, max_acceleration=0.5, max_deceleration=0.5, max_yaw_rate=rate,
                                 max_centripetal_acceleration=0.5)
    try:
        route = uc.Route(poses, c)
    except uc.InvalidArgument as e:
        assert "poses" in str(e)
        return
    s = route.samples
    assert np.all(np.isfinite(np.column_stack([s[k] for k in ("t", "x", "y", "heading", "speed", "yaw_rate")])))
    assert np.all(np.diff(s["t"]) > 0)
    assert np.abs(s["speed"]).max() <= speed * (1 + 1e-9)
    if rate is not None:
        assert np.abs(s["yaw_rate"]).max() <= rate * (1 + 1e-9)
    for i, leg in enumerate(route.legs):
        mine = s["speed"][s["leg"] == i]
        if leg["kind"] == uc.LegKind.TURN:
            assert np.all(mine == 0)
        elif leg["direction"] == uc.Direction.BACKWARD:
            assert np.all(mine <= 0)
        else:
            assert np.all(mine >= 0)
    end = route.evaluate(route.duration + 1.0)
    np.testing.assert_allclose(end.position, poses[-1, :2], atol=1e-9)
