"""Command line: ``unicycle reproduce square|parabola|all --out DIR`` and
``unicycle simulate CONFIG.toml``."""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from . import _core
from .result import SimulationResult, simulate
from .scenarios import SCENARIOS

try:
    import tomllib  # Python ≥ 3.11
except ModuleNotFoundError:  # pragma: no cover
    import tomli as tomllib  # type: ignore


class ConfigError(ValueError):
    """A scenario file with a missing, unknown or invalid key; the message names it."""


def _print_summary(name: str, summary: Dict[str, float]) -> None:
    print(f"{name}:")
    for key, value in summary.items():
        print(f"  {key:28s} {value: .6e}")


def reproduce(which: str, out: Path, step: float = 0.01) -> Dict[str, Dict[str, float]]:
    from .plot import figures

    out.mkdir(parents=True, exist_ok=True)
    chosen = list(SCENARIOS.values()) if which == "all" else [SCENARIOS[which]]
    summaries: Dict[str, Dict[str, float]] = {}
    for scenario in chosen:
        result = scenario.run(step)
        result.to_csv(out / f"{scenario.name}.csv")
        result.to_npz(out / f"{scenario.name}.npz")
        paths = figures(result, out, scenario.name, scenario.title, scenario.figures)
        summary = scenario.summary(result)
        summaries[scenario.name] = summary
        _print_summary(scenario.name, summary)
        for kind, path in paths.items():
            print(f"  figure {kind:22s} {path}")
    (out / "summary.json").write_text(json.dumps(summaries, indent=2) + "\n")
    print(f"summary written to {out / 'summary.json'}")
    return summaries


# --- simulate CONFIG.toml -------------------------------------------------------------------

_SCHEMA = {
    "": {"duration", "step", "reference", "gains", "disturbance", "initial"},
    "reference": {"type", "A", "B", "start", "velocity", "duration", "center", "radius",
                  "angular_rate", "phase", "times", "positions", "velocities", "accelerations"},
    "gains": {"kp", "kr", "gamma1", "gamma2"},
    "disturbance": {"type", "delta", "delta_x", "delta_y", "rate"},
    "initial": {"position", "heading", "heading_deg", "disturbance_prior"},
}
_REFERENCE_KEYS = {
    "square": ({"type"}, {"A"}),
    "parabola": ({"type"}, {"A", "B"}),
    "line": ({"type", "start", "velocity"}, {"duration"}),
    "circle": ({"type", "center", "radius", "angular_rate"}, {"phase"}),
    "samples": ({"type", "times", "positions"}, {"velocities", "accelerations"}),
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


def _wrap(section: str, key: str, fn, *args):
    try:
        return fn(*args)
    except (ValueError, TypeError) as e:
        name = f"{section}.{key}" if section else key
        raise ConfigError(f"{name}: {e}") from None


def build_config(data: Dict[str, Any]):
    """Turns a parsed scenario file into (SimulationConfig, reference)."""
    _check_keys(data, "", _SCHEMA[""])
    for section in ("reference", "gains", "disturbance", "initial"):
        if section in data:
            if not isinstance(data[section], dict):
                raise ConfigError(f"'{section}' must be a table [{section}]")
            _check_keys(data[section], section, _SCHEMA[section])

    ref = _get(data, "reference", "", required=True)
    kind = _get(ref, "type", "reference", required=True)
    if kind not in _REFERENCE_KEYS:
        raise ConfigError(f"reference.type must be one of {', '.join(_REFERENCE_KEYS)}, got '{kind}'")
    required, optional = _REFERENCE_KEYS[kind]
    for key in required:
        _get(ref, key, "reference", required=True)
    for key in ref:
        if key not in required | optional:
            raise ConfigError(f"reference.{key} does not apply to reference.type = '{kind}'")
    if kind == "square":
        reference = _wrap("reference", "A", _core.square, ref.get("A", 0.15))
    elif kind == "parabola":
        reference = _wrap("reference", "A/B", _core.parabola, ref.get("A", 0.05), ref.get("B", 0.001))
    elif kind == "line":
        reference = _wrap("reference", "start/velocity", _core.line, np.asarray(ref["start"], float),
                          np.asarray(ref["velocity"], float), float(ref.get("duration", 1.0)))
    elif kind == "circle":
        reference = _wrap("reference", "circle", _core.circle, np.asarray(ref["center"], float),
                          ref["radius"], ref["angular_rate"], ref.get("phase", 0.0))
    else:
        arrays = {k: (np.asarray(ref[k], float) if k in ref else None)
                  for k in ("times", "positions", "velocities", "accelerations")}
        reference = _wrap("reference", "samples", _core.from_samples, arrays["times"], arrays["positions"],
                          arrays["velocities"], arrays["accelerations"])

    gains = data.get("gains", {})
    tracker = _wrap("gains", "kp/kr", _core.TrackerGains, np.asarray(gains.get("kp", 0.7), float),
                    float(gains.get("kr", 2.5)))
    estimator = _wrap("gains", "gamma1/gamma2", _core.EstimatorGains,
                      np.asarray(gains.get("gamma1", 0.5), float), np.asarray(gains.get("gamma2", 0.0625), float))

    dist = data.get("disturbance", {"type": "none"})
    dkind = _get(dist, "type", "disturbance", required=True)
    if dkind == "none":
        disturbance = _core.Disturbance.none()
    elif dkind == "constant":
        disturbance = _wrap("disturbance", "delta", _core.Disturbance.constant,
                            np.asarray(_get(dist, "delta", "disturbance", required=True), float))
    elif dkind == "slip":
        disturbance = _wrap("disturbance", "delta_x/delta_y", _core.Disturbance.speed_proportional_slip,
                            float(_get(dist, "delta_x", "disturbance", required=True)),
                            float(_get(dist, "delta_y", "disturbance", required=True)))
    elif dkind == "drift":
        disturbance = _wrap("disturbance", "delta/rate", _core.Disturbance.rotating_drift,
                            np.asarray(_get(dist, "delta", "disturbance", required=True), float),
                            float(_get(dist, "rate", "disturbance", required=True)))
    else:
        raise ConfigError(f"disturbance.type must be one of none, constant, slip, drift, got '{dkind}'")

    init = data.get("initial", {})
    if "heading" in init and "heading_deg" in init:
        raise ConfigError("initial.heading and initial.heading_deg exclude each other")
    heading = float(init["heading"]) if "heading" in init else math.radians(float(init.get("heading_deg", 0.0)))
    prior = init.get("disturbance_prior")
    duration = _get(data, "duration", "", required=True)
    config = _wrap("", "duration/step/initial", _core.SimulationConfig, tracker, estimator, disturbance,
                   np.asarray(init.get("position", [0.0, 0.0]), float), heading,
                   None if prior is None else np.asarray(prior, float), None, 0.0, float(duration),
                   float(data.get("step", 0.01)))
    return config, reference


def run_config_file(path: Path, out: Optional[Path]) -> SimulationResult:
    try:
        data = tomllib.loads(Path(path).read_text())
    except FileNotFoundError:
        raise ConfigError(f"no such scenario file: {path}") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"{path}: not valid TOML: {e}") from None
    config, reference = build_config(data)
    result = simulate(config, reference)
    error = np.linalg.norm(result.error, axis=1)
    print(f"{path}: {len(result.t)} rows, t = {result.t[0]:g} … {result.t[-1]:g} s")
    print(f"  final tracking error {error[-1]: .6e} m, final e_R {result.e_R[-1]: .6e}, "
          f"final estimate error {np.linalg.norm(result.delta[-1] - result.delta_hat[-1]): .6e} m/s")
    if out is not None:
        from .plot import figures

        out.mkdir(parents=True, exist_ok=True)
        stem = Path(path).stem
        result.to_csv(out / f"{stem}.csv")
        result.to_npz(out / f"{stem}.npz")
        numbers = {"tracking_error": 0, "attitude_error": 0, "controls": 0, "path": 0, "disturbance": 0}
        for kind, p in figures(result, out, stem, stem, numbers).items():
            print(f"  figure {kind:22s} {p}")
    return result


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="unicycle", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="the paper's simulations with their figures")
    rep.add_argument("scenario", choices=[*SCENARIOS, "all"])
    rep.add_argument("--out", type=Path, default=Path("figures"), help="output folder (default: figures)")
    rep.add_argument("--step", type=float, default=0.01, help="largest RK4 step [s] (default 0.01)")
    simp = sub.add_parser("simulate", help="a scenario from a TOML file")
    simp.add_argument("config", type=Path)
    simp.add_argument("--out", type=Path, default=None, help="write CSV, NPZ and figures here")
    args = parser.parse_args(argv)
    try:
        if args.command == "reproduce":
            reproduce(args.scenario, args.out, args.step)
        else:
            run_config_file(args.config, args.out)
    except ValueError as e:  # ConfigError included
        print(f"unicycle: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
