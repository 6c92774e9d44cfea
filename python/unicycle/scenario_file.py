"""Scenario files: the TOML schema of ``unicycle simulate`` and ``unicycle compare
--scenario-file``, its errors, and the builders that turn its tables into the library's objects.

Every value is type-checked before it reaches the library (no boolean, string, date, array or
table where a number is expected), and every error is a ``ConfigError`` (a
``unicycle.InvalidArgument``) whose message names the key.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any, Dict, Optional

import numpy as np

from . import _core
from .references import figure_eight

try:
    import tomllib  # Python ≥ 3.11
except ModuleNotFoundError:  # pragma: no cover
    import tomli as tomllib  # type: ignore


class ConfigError(_core.InvalidArgument):
    """A scenario file or an option with a missing, unknown or invalid value; the message names
    the key or the option. The command line turns it (and the library's own InvalidArgument) into
    one line on stderr and exit status 2; anything else is a bug and shows its traceback."""

#: The constraints of a [reference] of type path: TrajectoryConstraints' fields, each optional.
PATH_LIMITS = ("max_speed", "max_acceleration", "max_deceleration", "max_centripetal_acceleration", "max_yaw_rate",
               "max_wheel_speed", "track_width", "wheel_radius", "start_speed", "end_speed", "step",
               "max_yaw_acceleration")

_SCHEMA = {
    "": {"duration", "step", "reference", "gains", "disturbance", "initial"},
    "reference": {"type", "A", "B", "start", "velocity", "duration", "center", "radius",
                  "angular_rate", "phase", "times", "positions", "velocities", "accelerations",
                  "waypoints", "durations", "dwell", "half_width", "lap", "laps", "poses", "heading_deg", "reversed",
                  "file", *PATH_LIMITS},
    "gains": {"kp", "kr", "gamma1", "gamma2"},
    "disturbance": {"type", "delta", "delta_x", "delta_y", "rate", "c", "actuators"},
    "initial": {"position", "heading", "heading_deg", "disturbance_prior"},
}

_REFERENCE_KEYS = {
    "square": ({"type"}, {"A"}),
    "parabola": ({"type"}, {"A", "B"}),
    "line": ({"type", "start", "velocity"}, {"duration"}),
    "circle": ({"type", "center", "radius", "angular_rate"}, {"phase"}),
    "samples": ({"type", "times", "positions"}, {"velocities", "accelerations"}),
    "waypoints": ({"type", "waypoints", "durations"}, {"dwell"}),
    "figure_eight": ({"type"}, {"half_width", "lap", "laps"}),
    "path": ({"type", "poses"}, {"heading_deg", "reversed", *PATH_LIMITS}),
    "trajectory": ({"type", "file"}, set()),
}

def _check_keys(table: Dict[str, Any], section: str, allowed) -> None:
    where = f"[{section}]" if section else "top level"
    for key in table:
        if key not in allowed:
            raise ConfigError(f"unknown key '{key}' in {where}; allowed: {', '.join(sorted(allowed))}")

def _get(table: Dict[str, Any], key: str, section: str, default: Any = None, required: bool = False) -> Any:
    if key in table:
        return table[key]
    if required:
        where = f"[{section}]" if section else "the top level"
        raise ConfigError(f"missing key '{key}' in {where}")
    return default

def _name(section: str, key: str) -> str:
    return f"{section}.{key}" if section else key

def _describe(value: Any) -> str:
    kind = {bool: "a boolean", str: "a string", list: "an array", dict: "a table"}.get(type(value))
    if kind is None and hasattr(value, "isoformat"):
        kind = "a date or time"
    return f"{kind or type(value).__name__} ({value!r})"

def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)

def _number(table: Dict[str, Any], key: str, section: str, default: Any = None, required: bool = False) -> float:
    """A TOML number (integer or float; not a boolean, a string, an array or a table)."""
    value = _get(table, key, section, default, required)
    if not _is_number(value):
        raise ConfigError(f"{_name(section, key)} must be a number, got {_describe(value)}")
    return float(value)

def _integer(table: Dict[str, Any], key: str, section: str, default: Any = None) -> int:
    value = _get(table, key, section, default)
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{_name(section, key)} must be a whole number, got {_describe(value)}")
    return value

def _numbers(table: Dict[str, Any], key: str, section: str, default: Any = None, required: bool = False,
             scalar: bool = False) -> np.ndarray:
    """A number or a (nested) array of numbers as a float array; `scalar` admits a single number."""
    value = _get(table, key, section, default, required)

    def check(v: Any) -> None:
        if isinstance(v, list):
            for item in v:
                check(item)
        elif not _is_number(v):
            raise ConfigError(f"{_name(section, key)} must be {'a number or ' if scalar else ''}an array of numbers, "
                              f"got {_describe(value)}")

    if not isinstance(value, list) and not scalar:
        raise ConfigError(f"{_name(section, key)} must be an array of numbers, got {_describe(value)}")
    check(value)
    try:
        return np.asarray(value, float)
    except ValueError:
        raise ConfigError(f"{_name(section, key)} must be a regular array (rows of equal length), got {value!r}") from None

def _wrap(section: str, key: str, fn, *args):
    try:
        return fn(*args)
    except (ValueError, TypeError) as e:
        name = f"{section}.{key}" if section else key
        raise ConfigError(f"{name}: {e}") from None

def check_sections(data: Dict[str, Any], schema: Dict[str, set]) -> None:
    """Unknown keys at the top level or in a table, and tables that are not tables, are errors."""
    _check_keys(data, "", schema[""])
    for section in schema:
        if section and section in data:
            if not isinstance(data[section], dict):
                raise ConfigError(f"'{section}' must be a table [{section}]")
            _check_keys(data[section], section, schema[section])

def build_reference(ref: Dict[str, Any], folder: Optional[Path] = None):
    """The [reference] table as a reference trajectory; a relative ``file`` (type = "trajectory":
    a trajectory CSV or WPILib JSON, as ``unicycle plan`` writes them) is in `folder`."""
    kind = _get(ref, "type", "reference", required=True)
    if not isinstance(kind, str) or kind not in _REFERENCE_KEYS:
        raise ConfigError(f"reference.type must be one of {', '.join(_REFERENCE_KEYS)}, got '{kind}'")
    required, optional = _REFERENCE_KEYS[kind]
    for key in required:
        _get(ref, key, "reference", required=True)
    for key in ref:
        if key not in required | optional:
            raise ConfigError(f"reference.{key} does not apply to reference.type = '{kind}'")
    r = "reference"
    if kind == "square":
        return _wrap(r, "A", _core.square, _number(ref, "A", r, 0.15))
    if kind == "parabola":
        return _wrap(r, "A/B", _core.parabola, _number(ref, "A", r, 0.05), _number(ref, "B", r, 0.001))
    if kind == "line":
        return _wrap(r, "start/velocity", _core.line, _numbers(ref, "start", r), _numbers(ref, "velocity", r),
                     _number(ref, "duration", r, 1.0))
    if kind == "circle":
        return _wrap(r, "circle", _core.circle, _numbers(ref, "center", r), _number(ref, "radius", r),
                     _number(ref, "angular_rate", r), _number(ref, "phase", r, 0.0))
    if kind == "waypoints":
        return _wrap(r, "waypoints/durations/dwell", _core.rest_to_rest, _numbers(ref, "waypoints", r),
                     _numbers(ref, "durations", r), _number(ref, "dwell", r, 0.0))
    if kind == "figure_eight":
        half_width, lap = _number(ref, "half_width", r, 1.5), _number(ref, "lap", r, 40.0)
        laps = _integer(ref, "laps", r, 2)
        if not (half_width > 0 and lap > 0 and math.isfinite(half_width) and math.isfinite(lap)):
            raise ConfigError(f"reference.half_width and reference.lap must be > 0, got {half_width}, {lap}")
        if not 1 <= laps <= 1_000_000:
            raise ConfigError(f"reference.laps must be a whole number in [1, 1000000], got {laps}")
        return figure_eight(half_width, lap, laps)
    if kind == "path":
        return build_path(ref).reference()
    if kind == "trajectory":
        from . import paths

        name = _get(ref, "file", r, required=True)
        if not isinstance(name, str) or not name:
            raise ConfigError(f"reference.file must be the path of a trajectory .csv or .json, got {name!r}")
        file = Path(name) if folder is None or Path(name).is_absolute() else Path(folder) / name
        if file.suffix not in (".csv", ".json"):
            raise ConfigError(f"reference.file must be a trajectory .csv or WPILib .json, got '{name}'")
        if not file.is_file():
            raise ConfigError(f"reference.file: no such file: {file}")
        read = paths.read_trajectory_csv if file.suffix == ".csv" else paths.read_wpilib_json
        return _wrap(r, "file", read, file)
    arrays = {k: (_numbers(ref, k, r) if k in ref else None)
              for k in ("times", "positions", "velocities", "accelerations")}
    return _wrap("reference", "samples", _core.from_samples, arrays["times"], arrays["positions"],
                 arrays["velocities"], arrays["accelerations"])

def build_path(ref: Dict[str, Any]):
    """A [reference] of type path as the Route it describes (a Trajectory driven backwards with
    ``reversed = true``): ``poses`` rows of x, y, heading [rad, or degrees with
    ``heading_deg = true``] or of x, y alone, where the heading is chosen (the start and end along
    the first and last legs, the inner ones as WPILib's generator chooses them: a start pose,
    points, an end pose), and the constraints of ``TrajectoryConstraints`` by their names."""
    from .paths import inner_headings_chosen, points_as_poses

    r = "reference"
    rows = _get(ref, "poses", r, required=True)
    if not isinstance(rows, list) or len(rows) < 2 or any(not isinstance(row, list) or len(row) not in (2, 3)
                                                          for row in rows):
        raise ConfigError("reference.poses must be at least 2 rows of [x, y] or [x, y, heading], got "
                          f"{_describe(rows)}")
    degrees = ref.get("heading_deg", False)
    if not isinstance(degrees, bool):
        raise ConfigError(f"reference.heading_deg must be true or false, got {degrees!r}")
    poses = _numbers({"poses": [list(row) + [math.nan] * (3 - len(row)) for row in rows]}, "poses", r)
    heading = np.radians(poses[:, 2]) if degrees else poses[:, 2]
    poses = _wrap(r, "poses", points_as_poses, poses[:, :2], heading)
    heading = poses[:, 2]
    limits = {key: _number(ref, key, r) for key in PATH_LIMITS if key in ref}
    reversed_ = ref.get("reversed", False)
    if not isinstance(reversed_, bool):
        raise ConfigError(f"reference.reversed must be true or false, got {reversed_!r}")
    if reversed_:
        limits["reversed"] = True
    constraints = _wrap(r, "/".join(sorted(limits)) or "constraints", lambda: _core.TrajectoryConstraints(**limits))
    # reversed: the whole path driven backwards, the headings the direction of travel; otherwise the
    # robot's poses, where a repeated point turns in place and a chord against the headings reverses
    kind = _core.Trajectory if reversed_ or inner_headings_chosen(poses) else _core.Route
    return _wrap(r, "poses", kind, np.column_stack([poses[:, :2], heading]), constraints)

def build_gains(gains: Dict[str, Any]):
    """The [gains] table as (TrackerGains, EstimatorGains), the paper's where a key is missing."""
    g = "gains"
    tracker = _wrap(g, "kp/kr", _core.TrackerGains, _numbers(gains, "kp", g, 0.7, scalar=True),
                    _number(gains, "kr", g, 2.5))
    estimator = _wrap(g, "gamma1/gamma2", _core.EstimatorGains, _numbers(gains, "gamma1", g, 0.5, scalar=True),
                      _numbers(gains, "gamma2", g, 0.0625, scalar=True))
    return tracker, estimator

#: The keys of [disturbance.actuators]: the drive's errors (``ActuatorErrors``), each optional.
ACTUATOR_KEYS = ("track_width", "left_radius_scale", "right_radius_scale", "track_scale", "wheel_lag", "yaw_bias")

def build_actuators(table: Dict[str, Any]):
    """The [disturbance.actuators] table as ActuatorErrors."""
    a = "disturbance.actuators"
    if not isinstance(table, dict):
        raise ConfigError(f"{a} must be a table, got {table!r}")
    _check_keys(table, a, set(ACTUATOR_KEYS))
    defaults = _core.ActuatorErrors()
    values = {key: _number(table, key, a, getattr(defaults, key)) for key in ACTUATOR_KEYS}
    return _wrap("disturbance", "actuators", lambda: _core.ActuatorErrors(**values))

def build_disturbance(dist: Dict[str, Any]):
    """The [disturbance] table as a Disturbance, with the drive's errors of its optional
    [disturbance.actuators] table."""
    if "actuators" in dist:
        dist = dict(dist)
        errors = build_actuators(dist.pop("actuators"))
        return build_disturbance(dist).with_actuators(errors)
    d = "disturbance"
    dkind = _get(dist, "type", d, required=True)
    if dkind == "none":
        return _core.Disturbance.none()
    if dkind == "constant":
        return _wrap(d, "delta", _core.Disturbance.constant, _numbers(dist, "delta", d, required=True))
    if dkind == "slip":
        return _wrap(d, "delta_x/delta_y", _core.Disturbance.speed_proportional_slip,
                     _number(dist, "delta_x", d, required=True), _number(dist, "delta_y", d, required=True))
    if dkind == "drift":
        return _wrap(d, "delta/rate", _core.Disturbance.rotating_drift, _numbers(dist, "delta", d, required=True),
                     _number(dist, "rate", d, required=True))
    if dkind == "body_slip":
        return _wrap(d, "c", _core.Disturbance.body_slip, _numbers(dist, "c", d, required=True))
    raise ConfigError(f"disturbance.type must be one of none, constant, slip, drift, body_slip, got {dkind!r}")

def build_initial(init: Dict[str, Any]):
    """The [initial] table as (position, heading [rad], disturbance prior or None)."""
    if "heading" in init and "heading_deg" in init:
        raise ConfigError("initial.heading and initial.heading_deg exclude each other")
    i = "initial"
    heading = _number(init, "heading", i) if "heading" in init else math.radians(_number(init, "heading_deg", i, 0.0))
    position = _numbers(init, "position", i, [0.0, 0.0])
    if position.shape != (2,) or not np.all(np.isfinite(position)):
        raise ConfigError(f"initial.position must be two finite numbers, got {init.get('position')}")
    if not math.isfinite(heading):
        raise ConfigError("initial.heading must be finite")
    prior = init.get("disturbance_prior")
    if prior is not None:
        prior = _numbers(init, "disturbance_prior", i)
        if prior.shape != (2,) or not np.all(np.isfinite(prior)):
            raise ConfigError(f"initial.disturbance_prior must be two finite numbers, got {init['disturbance_prior']}")
    return position, heading, prior

def build_config(data: Dict[str, Any], folder: Optional[Path] = None):
    """Turns a parsed scenario file into (SimulationConfig, reference); files it names are in
    `folder` (the scenario file's) unless absolute."""
    check_sections(data, _SCHEMA)
    reference = build_reference(_get(data, "reference", "", required=True), folder)
    tracker, estimator = build_gains(data.get("gains", {}))
    disturbance = build_disturbance(data.get("disturbance", {"type": "none"}))
    position, heading, prior = build_initial(data.get("initial", {}))
    duration = _number(data, "duration", "", required=True)
    step = _number(data, "step", "", 0.01)
    config = _wrap("", "duration/step/initial", _core.SimulationConfig, tracker, estimator, disturbance,
                   position, heading, prior, None, 0.0, duration, step)
    _check_log_memory(duration / step, "duration / step")
    return config, reference

#: Bytes per row of a run's log and its table (the binding's columns and their CSV/NPZ copies).
_LOG_ROW_BYTES = 8 * 16 * 3

def _check_log_memory(rows: float, what: str) -> None:
    """Refuses a run whose log could not be held in this machine's memory, before it starts."""
    try:
        memory = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not POSIX
        return
    need = rows * _LOG_ROW_BYTES
    if need > memory:
        raise ConfigError(f"{what}: {rows:.3g} rows would need {need / 2**30:.3g} GiB for the log, more than this "
                          f"machine's {memory / 2**30:.3g} GiB; shorten the duration or lengthen the step")

def load_toml(path: Path) -> Dict[str, Any]:
    try:
        return tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(f"no such scenario file: {path}") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a directory, not a scenario file") from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path}: not a text file (TOML is UTF-8)") from None
    except OSError as e:
        raise ConfigError(f"{path}: cannot read it: {e.strerror or e}") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{path}: not valid TOML: {e}") from None

def check_output_folder(out: Path, option: str = "--out") -> None:
    """Makes sure that `out` is a folder that can be written, before any run: an existing file,
    a path below a file, a name too long or a folder without write permission is an error
    naming the option."""
    out = Path(out)
    try:
        if out.exists() and not out.is_dir():
            raise ConfigError(f"{option}: {out} is a file, not a folder")
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".unicycle-write-check"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as e:
        raise ConfigError(f"{option}: cannot write to {out}: {e.strerror or e}") from None
