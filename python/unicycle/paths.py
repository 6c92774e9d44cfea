"""Paths and trajectories in files: a path of poses from CSV (headings given, or chosen for you),
a trajectory to and from CSV and WPILib's trajectory JSON. Every field error names the file, the
row and the column.

CSV of poses: a header row with ``x`` and ``y`` [m] and optionally ``heading`` [rad] or
``heading_deg``. Without headings, each pose points along the path: to the next point at the
start, from the previous one at the end, and along the bisector of the two in between.

CSV of a trajectory: ``t, x, y, heading, v, yaw_rate, curvature, acceleration`` (SI units, one
row per sample), as ``write_trajectory_csv`` writes it. The heading is the robot's and v is
negative where it drives backwards; rows at rest with a yaw rate are a turn in place.

WPILib's trajectory JSON (``TrajectoryUtil.toPathweaverJson``): a list of states with ``time``,
``velocity``, ``acceleration``, ``curvature`` and ``pose`` = {``translation``: {``x``, ``y``},
``rotation``: {``radians``}}.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Dict, List, Optional, Tuple, Union

import numpy as np

from . import _core

PathLike = Union[str, Path]

TRAJECTORY_COLUMNS = ("t", "x", "y", "heading", "v", "yaw_rate", "curvature", "acceleration")


def _rows(path: PathLike, required, optional=(), blank=()) -> Dict[str, np.ndarray]:
    """The numeric columns of a CSV file; a cell of a column in `blank` may be empty (NaN)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise _core.InvalidArgument(f"{path}: cannot be read ({e.strerror})") from None
    reader = csv.reader(line for line in text.splitlines() if line.strip() and not line.lstrip().startswith("#"))
    try:
        header = [h.strip() for h in next(reader)]
    except StopIteration:
        raise _core.InvalidArgument(f"{path}: is empty; it needs a header row with {', '.join(required)}") from None
    missing = [c for c in required if c not in header]
    if missing:
        raise _core.InvalidArgument(f"{path}: the header has no column {', '.join(missing)} (it has {', '.join(header)})")
    wanted = [c for c in (*required, *optional) if c in header]
    columns = {c: [] for c in wanted}
    for number, row in enumerate(reader, start=2):
        if len(row) != len(header):
            raise _core.InvalidArgument(f"{path}, row {number}: has {len(row)} fields, the header {len(header)}")
        for c in wanted:
            cell = row[header.index(c)].strip()
            if not cell and c in blank:
                columns[c].append(math.nan)
                continue
            try:
                value = float(cell)
            except ValueError:
                raise _core.InvalidArgument(f"{path}, row {number}, column {c}: '{cell}' is not a number") from None
            if not math.isfinite(value):
                raise _core.InvalidArgument(f"{path}, row {number}, column {c}: must be finite, got {cell}")
            columns[c].append(value)
    return {c: np.array(v, float) for c, v in columns.items()}


def points_as_poses(points: np.ndarray, headings: Optional[np.ndarray] = None) -> np.ndarray:
    """Points as the (n, 3) poses ``Trajectory`` and ``Route`` take: the given headings (NaN
    where one is left out), the start and end along the first and last legs where not given, the
    inner ones NaN (chosen by the trajectory, as WPILib's generator chooses them)."""
    points = np.asarray(points, float)
    heading = np.full(len(points), math.nan) if headings is None else np.asarray(headings, float).copy()
    legs = np.diff(points, axis=0)
    for end, leg in ((0, legs[0]), (-1, legs[-1])):
        if math.isnan(heading[end]):
            if math.hypot(*leg) < 1e-6:
                raise _core.InvalidArgument("points: two consecutive points closer than 1e-6 m at an end (the "
                                            "end's leg gives its heading)")
            heading[end] = math.atan2(leg[1], leg[0])
    return np.column_stack([points, heading])


def inner_headings_chosen(poses: np.ndarray) -> bool:
    """Whether every inner pose leaves its heading NaN (points, whose headings the trajectory
    chooses: a single drive from the start pose to the end pose)."""
    return len(poses) > 2 and bool(np.isnan(np.asarray(poses, float)[1:-1, 2]).all())


def read_poses(path: PathLike) -> np.ndarray:
    """The poses of a CSV file as an (n, 3) array of x, y, heading [rad] for ``Trajectory``: a
    heading left empty (or no heading column) is chosen as WPILib's generator chooses it, the
    start and end along the first and last legs (``points_as_poses``)."""
    cols = _rows(path, ("x", "y"), ("heading", "heading_deg"), blank=("heading", "heading_deg"))
    if len(cols["x"]) < 2:
        raise _core.InvalidArgument(f"{path}: needs at least 2 poses, got {len(cols['x'])}")
    points = np.column_stack([cols["x"], cols["y"]])
    heading = cols["heading"] if "heading" in cols else np.radians(cols["heading_deg"]) if "heading_deg" in cols \
        else None
    try:
        return points_as_poses(points, heading)
    except _core.InvalidArgument as e:
        raise _core.InvalidArgument(f"{path}: {e}") from None


def read_polyline(path: PathLike, max_deviation: float) -> Tuple[np.ndarray, np.ndarray]:
    """A CSV polyline (columns x, y; no headings) with its corners turned for ``Trajectory``:
    (poses (m, 3), the deviation [m] by which the path passes each inner point, at most
    `max_deviation`), by ``round_corners``."""
    cols = _rows(path, ("x", "y"), ("heading", "heading_deg"))
    if "heading" in cols or "heading_deg" in cols:
        raise _core.InvalidArgument(f"{path}: a polyline whose corners are turned has no headings; "
                                    "drop the heading column or the corner deviation")
    try:
        turned = _core.round_corners(np.column_stack([cols["x"], cols["y"]]), max_deviation)
    except _core.InvalidArgument as e:
        raise _core.InvalidArgument(f"{path}: {e}") from None
    return turned["poses"], turned["deviation"]


def read_pathplanner(path: PathLike):
    """A PathPlanner ``.path`` file (its 2025 format) as (poses, limits): the waypoints' anchors
    with the heading of their control points ((n, 3): x, y, heading [rad]) for ``Trajectory``,
    and the limits it sets by ``TrajectoryConstraints``' names (globalConstraints' maxVelocity,
    maxAcceleration, maxAngularVelocity [deg/s] as max_speed, max_acceleration and
    max_deceleration, max_yaw_rate; idealStartingState's and goalEndState's velocity as
    start_speed and end_speed). The curve between the anchors is this library's quintic, not
    PathPlanner's Bézier: the poses are the same, the shape between them can differ."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise _core.InvalidArgument(f"{path}: not a readable JSON file ({e})") from None

    def field(table, key, where, number=True):
        if not isinstance(table, dict) or key not in table:
            raise _core.InvalidArgument(f"{path}: missing {where}{key}")
        value = table[key]
        if number and (isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value)):
            raise _core.InvalidArgument(f"{path}: {where}{key} must be a finite number, got {value!r}")
        return value

    def point(table, where):
        return np.array([field(table, "x", where + "."), field(table, "y", where + ".")], float)

    waypoints = field(data, "waypoints", "", number=False)
    if not isinstance(waypoints, list) or len(waypoints) < 2:
        raise _core.InvalidArgument(f"{path}: waypoints must be a list of at least 2, got {waypoints!r:.80}")
    reversed_ = data.get("reversed", False)
    if not isinstance(reversed_, bool):
        raise _core.InvalidArgument(f"{path}: reversed must be true or false, got {reversed_!r}")
    poses = []
    for i, w in enumerate(waypoints):
        where = f"waypoints[{i}]"
        anchor = point(field(w, "anchor", where + ".", number=False), where + ".anchor")
        after, before = w.get("nextControl"), w.get("prevControl")
        if after is not None:
            direction = point(after, where + ".nextControl") - anchor
        elif before is not None:
            direction = anchor - point(before, where + ".prevControl")
        else:
            raise _core.InvalidArgument(f"{path}: {where} has neither prevControl nor nextControl")
        if np.hypot(*direction) < 1e-9:
            raise _core.InvalidArgument(f"{path}: {where}: its control point is on its anchor (no heading)")
        poses.append([anchor[0], anchor[1], math.atan2(direction[1], direction[0])])
    limits: Dict[str, float] = {}
    g = data.get("globalConstraints")
    if g is not None and not g.get("unlimited", False):
        limits["max_speed"] = field(g, "maxVelocity", "globalConstraints.")
        limits["max_acceleration"] = limits["max_deceleration"] = field(g, "maxAcceleration", "globalConstraints.")
        if "maxAngularVelocity" in g:
            limits["max_yaw_rate"] = math.radians(field(g, "maxAngularVelocity", "globalConstraints."))
    for key, name in (("idealStartingState", "start_speed"), ("goalEndState", "end_speed")):
        if isinstance(data.get(key), dict) and "velocity" in data[key]:
            limits[name] = abs(field(data[key], "velocity", key + "."))
    if reversed_:
        limits["reversed"] = True  # driven backwards: the robot faces against the path
    return np.array(poses, float), limits


def _table(trajectory: Union[_core.Trajectory, _core.Route]) -> Dict[str, np.ndarray]:
    s = trajectory.samples
    return {"t": s["t"], "x": s["x"], "y": s["y"], "heading": s["heading"], "v": s["speed"],
            "yaw_rate": s["yaw_rate"], "curvature": s["curvature"], "acceleration": s["acceleration"]}


def write_trajectory_csv(trajectory: Union[_core.Trajectory, _core.Route], path: PathLike) -> Path:
    """One row per sample: t, x, y, heading, v, yaw_rate, curvature, acceleration."""
    path = Path(path)
    table = _table(trajectory)
    rows = np.column_stack([table[c] for c in TRAJECTORY_COLUMNS])
    np.savetxt(path, rows, delimiter=",", header=",".join(TRAJECTORY_COLUMNS), comments="", fmt="%.17g")
    return path


def _reference(t, x, y, heading, v, curvature, acceleration, source, yaw_rate=None) -> _core.PiecewisePolynomial:
    """Quintic Hermite through the states: velocity v T, acceleration a T + v² κ N (T the robot's
    heading, v negative backwards). Each interval says its direction by the sign of v; an
    interval at rest whose yaw rate is not zero is a turn in place, its heading a cubic Hermite
    between the two states' headings and yaw rates."""
    if len(t) < 2:
        raise _core.InvalidArgument(f"{source}: needs at least 2 states, got {len(t)}")
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0))
        raise _core.InvalidArgument(f"{source}: times must increase, got {t[k]} then {t[k + 1]} (state {k + 1})")
    T = np.column_stack([np.cos(heading), np.sin(heading)])
    N = np.column_stack([-T[:, 1], T[:, 0]])
    # the acceleration at a state: the mean of the intervals' (the file's value is the one after)
    a = np.asarray(acceleration, float).copy()
    a[1:-1] = 0.5 * (acceleration[:-2] + acceleration[1:-1])
    a[-1] = acceleration[-2]
    velocity = v[:, None] * T
    accel = a[:, None] * T + (v**2 * curvature)[:, None] * N
    reference = _core.from_samples(t, np.column_stack([x, y]), velocity, accel, _core.AfterEnd.HOLD)
    # The heading is the robot's: v < 0 throughout is a trajectory driven backwards (WPILib's
    # reversed trajectories), v > 0 one driven forwards; the reference says which.
    if np.all(v <= 0) and np.any(v < 0):
        reference.direction = _core.Direction.BACKWARD
    elif np.all(v >= 0) and np.any(v > 0):
        reference.direction = _core.Direction.FORWARD
    rate = np.zeros_like(v) if yaw_rate is None else np.asarray(yaw_rate, float)
    turning = (v[:-1] == 0) & (v[1:] == 0) & ((rate[:-1] != 0) | (rate[1:] != 0))
    mixed = reference.direction == _core.Direction.ANY and np.any(v != 0)
    if not (mixed or np.any(turning)):
        return reference
    # per interval: its direction, and in a turn in place its heading
    lo, hi = np.minimum(v[:-1], v[1:]), np.maximum(v[:-1], v[1:])
    directions = [_core.Direction.BACKWARD if top <= 0 and low < 0 else _core.Direction.FORWARD
                  if low >= 0 and top > 0 else _core.Direction.ANY for low, top in zip(lo, hi)]
    headings = np.where(turning, heading[:-1], np.nan)
    h = np.diff(t)
    turned = np.angle(np.exp(1j * np.diff(heading)))  # each interval's turn, the shorter way
    turns = np.zeros((len(h), 4))
    turns[:, 1] = rate[:-1]
    turns[:, 2], turns[:, 3] = _core.cubic_hermite(turned, rate[:-1], rate[1:], h)
    return _core.PiecewisePolynomial(reference.breakpoints(), reference.coefficients(), _core.AfterEnd.HOLD,
                                     directions=directions, headings=headings, turns=turns)


def read_trajectory_csv(path: PathLike) -> _core.PiecewisePolynomial:
    """A trajectory CSV (as write_trajectory_csv writes it) as a reference."""
    c = _rows(path, TRAJECTORY_COLUMNS)
    return _reference(c["t"], c["x"], c["y"], c["heading"], c["v"], c["curvature"], c["acceleration"], path,
                      c["yaw_rate"])


def to_wpilib_json(trajectory: Union[_core.Trajectory, _core.Route]) -> List[dict]:
    """The states of WPILib's trajectory JSON. A reversed trajectory is written as WPILib writes
    one: the pose's rotation is the robot's (against the path), velocity and acceleration are
    negative, and the curvature is that of the robot's heading over its signed distance (so that
    v κ is still the yaw rate)."""
    table = dict(_table(trajectory))
    if isinstance(trajectory, _core.Route):  # the robot's heading and signed speeds already
        if np.any((table["v"] == 0) & (table["yaw_rate"] != 0)):
            raise _core.InvalidArgument("trajectory: WPILib's trajectory JSON has no turn in place (v = 0 with a yaw "
                                        "rate); write it as CSV")
    elif trajectory.constraints.reversed:
        table["heading"] = np.angle(np.exp(1j * (table["heading"] + np.pi)))
        for key in ("v", "acceleration", "curvature"):
            table[key] = -table[key]
    return [{"time": float(table["t"][i]), "velocity": float(table["v"][i]),
             "acceleration": float(table["acceleration"][i]), "curvature": float(table["curvature"][i]),
             "pose": {"translation": {"x": float(table["x"][i]), "y": float(table["y"][i])},
                      "rotation": {"radians": float(table["heading"][i])}}}
            for i in range(len(table["t"]))]


def write_wpilib_json(trajectory: Union[_core.Trajectory, _core.Route], path: PathLike) -> Path:
    path = Path(path)
    path.write_text(json.dumps(to_wpilib_json(trajectory)))
    return path


def read_wpilib_json(path: PathLike) -> _core.PiecewisePolynomial:
    """A WPILib trajectory JSON file as a reference."""
    path = Path(path)
    try:
        states = json.loads(path.read_text())
    except OSError as e:
        raise _core.InvalidArgument(f"{path}: cannot be read ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise _core.InvalidArgument(f"{path}: is not JSON ({e.msg}, line {e.lineno})") from None
    if not isinstance(states, list):
        raise _core.InvalidArgument(f"{path}: must hold a list of trajectory states")
    fields = {k: [] for k in ("time", "velocity", "acceleration", "curvature", "x", "y", "radians")}
    for i, s in enumerate(states):
        try:
            values = {"time": s["time"], "velocity": s["velocity"], "acceleration": s["acceleration"],
                      "curvature": s["curvature"], "x": s["pose"]["translation"]["x"],
                      "y": s["pose"]["translation"]["y"], "radians": s["pose"]["rotation"]["radians"]}
        except (KeyError, TypeError) as e:
            raise _core.InvalidArgument(f"{path}, state {i}: has no field {e}") from None
        for k, v in values.items():
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise _core.InvalidArgument(f"{path}, state {i}, field {k}: must be a finite number, got {v!r}")
            fields[k].append(float(v))
    f = {k: np.array(v) for k, v in fields.items()}
    return _reference(f["time"], f["x"], f["y"], f["radians"], f["velocity"], f["curvature"], f["acceleration"], path)
