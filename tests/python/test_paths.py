"""Paths and trajectories in files (unicycle.paths): poses from CSV with or without headings, a
trajectory written and read back as CSV and as WPILib's JSON giving the same reference, and every
field error named with its file, row and column."""

import json

import numpy as np
import pytest
import unicycle as uc
from unicycle import paths

SQUARE = np.array([[0, 0, 0], [1.5, 0, np.pi / 2], [1.5, 1.5, np.pi], [0, 1.5, -np.pi / 2], [0, 0, 0]], float)


def trajectory():
    return uc.Trajectory(SQUARE, uc.TrajectoryConstraints(max_speed=0.3, max_acceleration=0.3, max_deceleration=0.3,
                                                          max_centripetal_acceleration=0.2))


def test_poses_from_csv_with_headings_in_radians_or_degrees(tmp_path):
    a = tmp_path / "rad.csv"
    a.write_text("x,y,heading\n" + "\n".join(",".join(repr(float(v)) for v in row) for row in SQUARE))
    np.testing.assert_array_equal(paths.read_poses(a), SQUARE)
    b = tmp_path / "deg.csv"
    b.write_text("# a comment\nheading_deg, x, y\n0, 0, 0\n90, 1, 0\n")
    np.testing.assert_allclose(paths.read_poses(b), [[0, 0, 0], [1, 0, np.pi / 2]])


def test_headings_chosen_for_you_point_along_the_path(tmp_path):
    f = tmp_path / "points.csv"
    f.write_text("x,y\n0,0\n1,0\n1,1\n0,1\n")
    poses = paths.read_poses(f)
    # first and last legs at the ends; the inner ones left for the trajectory, which takes the
    # tangents of WPILib's spline through the points (symmetric here: π/4 and 3π/4 tilted alike)
    np.testing.assert_allclose(poses[[0, 3], 2], [0, np.pi])
    assert np.isnan(poses[1:3, 2]).all()
    tr = uc.Trajectory(poses)
    inner = tr.poses[1:3, 2]
    assert 0 < inner[0] < np.pi / 2 < inner[1] < np.pi
    assert inner[0] + inner[1] == pytest.approx(np.pi, abs=1e-12)
    assert tr.samples["heading"][0] == pytest.approx(0, abs=1e-12)


def test_a_trajectory_round_trips_through_csv_and_wpilib_json(tmp_path):
    tr = trajectory()
    direct = tr.reference()
    via_csv = paths.read_trajectory_csv(paths.write_trajectory_csv(tr, tmp_path / "t.csv"))
    via_json = paths.read_wpilib_json(paths.write_wpilib_json(tr, tmp_path / "t.json"))
    states = json.loads((tmp_path / "t.json").read_text())
    assert set(states[0]) == {"time", "velocity", "acceleration", "curvature", "pose"}
    assert set(states[0]["pose"]) == {"translation", "rotation"}
    times = np.linspace(0, tr.duration, 501)
    for ref in (via_csv, via_json):
        for t in times:
            a, b = direct.evaluate(t), ref.evaluate(t)
            np.testing.assert_allclose(a.position, b.position, rtol=0, atol=1e-9)
            np.testing.assert_allclose(a.velocity, b.velocity, rtol=0, atol=1e-9)
            np.testing.assert_allclose(a.acceleration, b.acceleration, rtol=0, atol=1e-6)
    header = (tmp_path / "t.csv").read_text().splitlines()[0]
    assert header == "t,x,y,heading,v,yaw_rate,curvature,acceleration"


@pytest.mark.parametrize("text,needle", [
    ("", "is empty"),
    ("x,z\n0,0\n", "no column y"),
    ("x,y\n0,0\n", "at least 2 poses"),
    ("x,y\n0,0\n1,abc\n", "row 3, column y: 'abc' is not a number"),
    ("x,y\n0,0\n1,nan\n", "row 3, column y: must be finite"),
    ("x,y\n0,0\n1\n", "row 3: has 1 fields"),
    ("x,y\n0,0\n0,0\n", "closer than 1e-6 m"),
])
def test_bad_pose_files_name_the_row_and_column(tmp_path, text, needle):
    f = tmp_path / "bad.csv"
    f.write_text(text)
    with pytest.raises(uc.InvalidArgument, match=needle.replace("(", r"\(")):
        paths.read_poses(f)


def test_bad_trajectory_files_name_the_state_and_field(tmp_path):
    states = paths.to_wpilib_json(trajectory())
    broken = [dict(states[0]), dict(states[1])]
    del broken[1]["curvature"]
    f = tmp_path / "a.json"
    f.write_text(json.dumps(broken))
    with pytest.raises(uc.InvalidArgument, match="state 1: has no field 'curvature'"):
        paths.read_wpilib_json(f)
    broken = [dict(states[0]), dict(states[1], velocity="fast")]
    f.write_text(json.dumps(broken))
    with pytest.raises(uc.InvalidArgument, match="state 1, field velocity: must be a finite number"):
        paths.read_wpilib_json(f)
    f.write_text(json.dumps([states[1], states[0]]))
    with pytest.raises(uc.InvalidArgument, match="times must increase"):
        paths.read_wpilib_json(f)
    f.write_text("{not json")
    with pytest.raises(uc.InvalidArgument, match="is not JSON"):
        paths.read_wpilib_json(f)
    with pytest.raises(uc.InvalidArgument, match="cannot be read"):
        paths.read_trajectory_csv(tmp_path / "missing.csv")


def test_the_plan_command_writes_the_trajectory_and_its_figure(tmp_path):
    from command_line import run_cli

    f = tmp_path / "poses.csv"
    f.write_text("x,y\n0,0\n2,0\n2,2\n0,2\n")
    out = tmp_path / "out"
    proc = run_cli("plan", str(f), "--max-speed", "0.5", "--max-centripetal-acceleration", "0.3", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "4 poses" in proc.stdout and "written:" in proc.stdout
    written = paths.read_trajectory_csv(out / "trajectory.csv")
    same = uc.Trajectory(paths.read_poses(f), uc.TrajectoryConstraints(max_speed=0.5, max_acceleration=1.0,
                                                                       max_deceleration=1.0,
                                                                       max_centripetal_acceleration=0.3))
    t = same.duration / 3
    np.testing.assert_allclose(written.evaluate(t).position, same.reference().evaluate(t).position, atol=1e-9)
    assert f"in {same.duration:.3f} s" in proc.stdout
    assert (out / "trajectory.json").exists() and (out / "figures" / "trajectory.png").stat().st_size > 10_000
    bad = run_cli("plan", str(f), "--max-speed", "-1", "--out", str(tmp_path / "o2"))
    assert bad.returncode == 2 and "max_speed" in bad.stderr and "Traceback" not in bad.stderr


def test_a_path_reference_in_a_scenario_file_is_the_planned_trajectory(tmp_path):
    """[reference] type = "path": the trajectory `unicycle plan` makes from the same poses and
    limits, and `unicycle simulate` runs it; its errors name the key."""
    from unicycle import scenario_file

    table = {"type": "path", "poses": [[0.0, 0.0, 0.0], [2.0, 1.0, 90.0], [0.0, 2.0, 180.0]], "heading_deg": True,
             "max_speed": 0.4, "max_acceleration": 0.5, "max_centripetal_acceleration": 0.3}
    reference = scenario_file.build_reference(table)
    poses = np.array([[0.0, 0.0, 0.0], [2.0, 1.0, np.pi / 2], [0.0, 2.0, np.pi]])
    planned = uc.Trajectory(poses, uc.TrajectoryConstraints(max_speed=0.4, max_acceleration=0.5,
                                                            max_centripetal_acceleration=0.3))
    times = np.linspace(0.0, planned.duration, 97)
    for t in times:
        a, b = reference.evaluate(t), planned.reference().evaluate(t)
        np.testing.assert_array_equal(a.position, b.position)
        np.testing.assert_array_equal(a.velocity, b.velocity)
    assert np.max(np.hypot(*planned.reference().evaluate(planned.duration / 2).velocity)) <= 0.4 + 1e-9
    points = scenario_file.build_path({"type": "path", "poses": [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]})
    assert points.duration > 0
    for bad, message in (
            ({"type": "path", "poses": [[0.0, 0.0]]}, "reference.poses must be at least 2 rows"),
            ({"type": "path", "poses": [[0.0, 0.0], [0.0, 0.0]]}, "closer than 1e-6"),
            ({"type": "path", "poses": [[0.0, 0.0], [1.0, 0.0]], "max_speed": -1.0}, "max_speed"),
            ({"type": "path", "poses": [[0.0, 0.0], [1.0, 0.0]], "heading_deg": 1}, "heading_deg must be true"),
            ({"type": "path", "poses": [[0.0, 0.0], [1.0, 0.0]], "radius": 1.0}, "does not apply")):
        with pytest.raises(scenario_file.ConfigError, match=message):
            scenario_file.build_reference(bad)


PATHPLANNER = {
    "version": "2025.0",
    "waypoints": [
        {"anchor": {"x": 1.0, "y": 1.0}, "prevControl": None, "nextControl": {"x": 2.0, "y": 1.0},
         "isLocked": False, "linkedName": None},
        {"anchor": {"x": 3.0, "y": 2.0}, "prevControl": {"x": 3.0, "y": 1.5}, "nextControl": {"x": 3.0, "y": 2.5},
         "isLocked": False, "linkedName": None},
        {"anchor": {"x": 1.5, "y": 3.5}, "prevControl": {"x": 2.0, "y": 3.5}, "nextControl": None,
         "isLocked": False, "linkedName": None},
    ],
    "rotationTargets": [], "constraintZones": [], "pointTowardsZones": [], "eventMarkers": [],
    "globalConstraints": {"maxVelocity": 0.8, "maxAcceleration": 0.6, "maxAngularVelocity": 90.0,
                          "maxAngularAcceleration": 720.0, "nominalVoltage": 12.0, "unlimited": False},
    "goalEndState": {"velocity": 0.0, "rotation": 180.0},
    "reversed": False,
    "idealStartingState": {"velocity": 0.0, "rotation": 0.0},
}


def test_a_pathplanner_path_gives_poses_and_limits(tmp_path):
    from command_line import run_cli

    f = tmp_path / "route.path"
    f.write_text(json.dumps(PATHPLANNER))
    poses, limits = paths.read_pathplanner(f)
    np.testing.assert_allclose(poses, [[1.0, 1.0, 0.0], [3.0, 2.0, np.pi / 2], [1.5, 3.5, np.pi]], atol=1e-15)
    assert limits == {"max_speed": 0.8, "max_acceleration": 0.6, "max_deceleration": 0.6,
                      "max_yaw_rate": pytest.approx(np.pi / 2), "start_speed": 0.0, "end_speed": 0.0}
    out = tmp_path / "out"
    proc = run_cli("plan", str(f), "--max-centripetal-acceleration", "0.3", "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    written = paths.read_trajectory_csv(out / "trajectory.csv")
    speeds = [np.hypot(*written.evaluate(t).velocity) for t in np.linspace(0, written.end_time, 200)]
    assert max(speeds) <= 0.8 + 1e-6  # the file's maxVelocity
    for change, needle in ((lambda d: d["waypoints"][1]["anchor"].pop("x"), r"missing waypoints\[1\].anchor.x"),
                           (lambda d: d["waypoints"][0].update(nextControl={"x": 1.0, "y": 1.0}), "no heading"),
                           (lambda d: d.update(reversed="yes"), "reversed must be true or false"),
                           (lambda d: d["globalConstraints"].update(maxVelocity="fast"), "maxVelocity must be")):
        bad = json.loads(json.dumps(PATHPLANNER))
        change(bad)
        f.write_text(json.dumps(bad))
        with pytest.raises(uc.InvalidArgument, match=needle):
            paths.read_pathplanner(f)


def test_a_reversed_pathplanner_path_is_planned_backwards_and_written_as_wpilib_writes_it(tmp_path):
    from command_line import run_cli

    f = tmp_path / "back.path"
    data = json.loads(json.dumps(PATHPLANNER))
    data["reversed"] = True
    f.write_text(json.dumps(data))
    poses, limits = paths.read_pathplanner(f)
    assert limits["reversed"] is True
    out = tmp_path / "out"
    proc = run_cli("plan", str(f), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    states = json.loads((out / "trajectory.json").read_text())
    moving = [s for s in states if abs(s["velocity"]) > 1e-9]
    assert moving and all(s["velocity"] < 0 for s in moving)  # WPILib's reversed convention
    reference = paths.read_wpilib_json(out / "trajectory.json")
    assert reference.direction == uc.Direction.BACKWARD
    # The robot follows it backwards: the default Controller, every command v <= 0 while the
    # reference moves (at its end, a stop, the position is held both ways, at most stop_speed).
    controller = uc.ControllerConfig()
    config = uc.SampledSimulationConfig(controller, uc.Disturbance.paper(), poses[0, :2].tolist(),
                                        float(poses[0, 2]) + np.pi, duration=reference.end_time)
    result = uc.simulate(config, reference)
    moving = np.array([np.linalg.norm(reference.evaluate(t).velocity) >= controller.stop_speed for t in result.t])
    assert result.v[moving].max() <= 0.0 and result.v.max() <= controller.stop_speed
    assert np.linalg.norm(result.error[-1]) < 0.01


def test_corners_of_a_polyline_are_turned_within_the_stated_deviation(tmp_path):
    """round_corners against the geometry written out here: each corner's two poses lie on its
    segments, the path between them (the quintic Hermite of test_trajectory_generation) passes the
    corner at the stated deviation, and a square driven that way stays within it of the polyline's
    corners; `unicycle plan --corner-deviation` plans it."""
    from command_line import run_cli
    from test_trajectory_generation import hermite_segment

    square = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [0.0, 0.5]])
    turned = uc.round_corners(square, 0.05)
    poses, deviation, cut = turned["poses"], turned["deviation"], turned["cut"]
    assert poses.shape == (8, 3) and np.allclose(deviation, 0.05, rtol=0, atol=1e-12)
    for c in range(3):
        corner = square[c + 1]
        a, b = poses[2 * c + 1], poses[2 * c + 2]
        # on the segments in and out, `cut` from the corner, facing along them
        t_in, t_out = corner - square[c], square[c + 2] - corner
        t_in, t_out = t_in / np.linalg.norm(t_in), t_out / np.linalg.norm(t_out)
        np.testing.assert_allclose(a[:2], corner - cut[c] * t_in, atol=1e-12)
        np.testing.assert_allclose(b[:2], corner + cut[c] * t_out, atol=1e-12)
        u = np.linspace(0, 1, 20001)
        p, _, _ = hermite_segment(a[:2], a[2], b[:2], b[2], u)
        assert np.linalg.norm(p - corner, axis=1).min() == pytest.approx(0.05, rel=1e-6)
    # A corner on a short segment takes 45 % of it and passes closer than asked.
    short = uc.round_corners(np.array([[0.0, 0.0], [0.1, 0.0], [0.1, 1.0]]), 0.5)
    assert short["cut"][0] == pytest.approx(0.045) and short["deviation"][0] < 0.5
    with pytest.raises(uc.InvalidArgument, match=r"points\[1\].*170"):
        uc.round_corners(np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 0.001]]), 0.1)
    with pytest.raises(uc.InvalidArgument, match="max_deviation"):
        uc.round_corners(square, -1.0)

    f = tmp_path / "square.csv"
    f.write_text("x,y\n" + "\n".join(f"{x},{y}" for x, y in square) + "\n")
    proc = run_cli("plan", str(f), "--corner-deviation", "0.05", "--max-speed", "0.5", "--out", str(tmp_path / "o"))
    assert proc.returncode == 0, proc.stderr
    assert "3 inner points: the path passes each within 0.05 m" in proc.stdout and "8 poses" in proc.stdout
    written = paths.read_trajectory_csv(tmp_path / "o" / "trajectory.csv")
    path = np.array([written.evaluate(t).position for t in np.linspace(0, written.end_time, 4000)])
    for corner in square[1:4]:
        assert np.linalg.norm(path - corner, axis=1).min() == pytest.approx(0.05, abs=2e-3)
    headed = tmp_path / "headed.csv"
    headed.write_text("x,y,heading\n0,0,0\n1,0,0\n")
    bad = run_cli("plan", str(headed), "--corner-deviation", "0.05", "--out", str(tmp_path / "o2"))
    assert bad.returncode == 2 and "no headings" in bad.stderr and "Traceback" not in bad.stderr
