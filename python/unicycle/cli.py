"""Command line: ``unicycle reproduce square|parabola|all --out DIR``,
``unicycle simulate CONFIG.toml``, ``unicycle compare`` and ``unicycle plan POSES.csv``: argparse
and the four commands;
nothing here is needed by another module (the scenario files are ``scenario_file``, the study
is ``study``)."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Dict, List, Optional

import numpy as np

from . import _core
from .result import SimulationResult, simulate
from .scenario_file import (  # noqa: F401
    ConfigError,
    build_config,
    build_disturbance,
    build_gains,
    build_initial,
    build_reference,
    check_output_folder,
    load_toml,
)
from .scenarios import SCENARIOS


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


class _Progress:
    """A progress bar on stderr (tqdm) for work that lasts longer than a second; none on a
    stream that is not a terminal."""

    def __init__(self, total: Optional[int], unit: str, desc: str):
        from tqdm import tqdm

        self._bar = tqdm(total=total, unit=unit, desc=desc, delay=1.0, disable=None, leave=False,
                         unit_scale=True, dynamic_ncols=True)
        self._done = 0

    def samples(self, done: int, total: int) -> None:
        """For the binding's progress(done, total)."""
        self._bar.update(done - self._done)
        self._done = done

    def step(self, n: int = 1) -> None:
        self._bar.update(n)

    def __enter__(self) -> _Progress:
        return self

    def __exit__(self, *exc) -> None:
        self._bar.close()


def run_config_file(path: Path, out: Optional[Path]) -> SimulationResult:
    config, reference = build_config(load_toml(path), Path(path).parent)
    if out is not None:
        check_output_folder(out)
    with _Progress(int(config.duration / config.step) + 1, "steps", Path(path).name) as bar:
        result = simulate(config, reference, bar.samples)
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


def _list_option(option: str, text: str, known) -> List[str]:
    chosen = [c for c in text.split(",") if c]
    for c in chosen:
        if c not in known:
            raise ConfigError(f"{option}: unknown '{c}'; choose from {', '.join(known)}")
    return chosen


def _compare_command(args) -> None:
    from . import study as cmp

    # Every option is checked before the first run.
    names = args.scenario or ([] if args.scenario_file else list(cmp.SUITE))
    for n in names:
        if n not in cmp.SUITE:
            raise ConfigError(f"--scenario: unknown '{n}'; choose from {', '.join(cmp.SUITE)}")
    cases = [cmp.SUITE[n] for n in dict.fromkeys(names)]
    cases += [cmp.case_from_file(Path(f)) for f in args.scenario_file or []]
    by_name = {c.name: c for c in cases}
    if len(by_name) != len(cases):
        raise ConfigError("two scenarios have the same name (a scenario file is named by its stem)")
    plot_conditions = _list_option("--plot-conditions", args.plot_conditions, cmp.CONDITIONS)
    roa_conditions = _list_option("--roa-conditions", args.roa_conditions, cmp.CONDITIONS)
    roa_axes = _list_option("--roa-offsets", args.roa_offsets, cmp.ROA_AXES)
    roa_names = args.roa if args.roa else [n for n in ("circle", "figure_eight") if n in names] + \
        [c.name for c in cases if c.name not in cmp.SUITE]
    for n in roa_names:
        if n not in by_name:
            raise ConfigError(f"--roa: '{n}' is not among the scenarios run ({', '.join(by_name)})")
    if args.no_plots:
        plot_conditions = []
    if args.no_roa:
        roa_names = []

    # Everything is computed and written before the first line is printed, so that a reader who
    # stops reading (a closed pipe) loses nothing.
    check_output_folder(args.out)
    with _Progress(None, "runs", "comparison") as bar:
        bandwidth = cmp.EQUAL_BANDWIDTH if args.equal_bandwidth else None
        runs = cmp.run_suite(cases, args.disturbance, args.condition, args.controller, args.threads, bar.step,
                             bandwidth=bandwidth)
    paths = cmp.write_report(runs, cases, args.out, plot_conditions)
    sweeps = [s for n in roa_names for c in roa_conditions for axis in roa_axes
              for s in cmp.region_of_attraction(by_name[n], c, args.controller, threads=args.threads, axis=axis)]
    if sweeps:
        paths.update(cmp.write_roa(sweeps, args.out, plot=not args.no_plots))
    for cond in dict.fromkeys(r.condition for r in runs):
        print("\n".join(cmp.summary_table(runs, cond)))
        print("rows won: " + ", ".join(f"{k} {v}" for k, v in cmp.wins(runs, cond).items()) + "\n")
    if sweeps:
        print((args.out / "roa.md").read_text())
    figures = sum(1 for k in paths if "figure" in k)
    print(f"{len(runs)} runs; written: {paths['markdown']}, {paths['csv']}"
          + (f", {paths['roa_markdown']}, {paths['roa_csv']}" if "roa_markdown" in paths else "")
          + f" and {figures} figures in {args.out / 'figures'}")


def _plan_command(args) -> None:
    from . import paths
    from .plot import trajectory_figure

    if args.corner_deviation is not None and args.poses.suffix == ".path":
        raise ConfigError("--corner-deviation: a .path file gives its own curve; it turns the corners of a CSV polyline")
    if args.poses.suffix == ".path":
        poses, limits = paths.read_pathplanner(args.poses)  # the file's limits, unless an option says otherwise
    elif args.corner_deviation is not None:
        poses, deviation = paths.read_polyline(args.poses, args.corner_deviation)
        limits = {}
        if deviation.size:
            print(f"{deviation.size} inner points: the path passes each within {deviation.max():.4g} m "
                  f"(at most {args.corner_deviation:g} m)")
    else:
        poses, limits = paths.read_poses(args.poses), {}
    defaults = dict(max_speed=1.0, max_acceleration=1.0, track_width=0.3, wheel_radius=0.05, step=0.01)
    chosen = {}
    for key in ("max_speed", "max_acceleration", "max_deceleration", "max_centripetal_acceleration", "max_yaw_rate",
                "max_wheel_speed", "track_width", "wheel_radius", "step", "start_speed", "end_speed",
                "max_yaw_acceleration"):
        value = getattr(args, key, None)
        chosen[key] = value if value is not None else limits.get(key, defaults.get(key))
    if chosen["max_deceleration"] is None:
        chosen["max_deceleration"] = chosen["max_acceleration"]
    for key in ("start_speed", "end_speed"):
        if chosen[key] is None:
            del chosen[key]
    chosen["reversed"] = bool(args.reversed or limits.get("reversed", False))
    # the whole path driven backwards (the poses' headings are the direction of travel), or points
    # without inner headings, a single drive, as WPILib takes them
    if chosen["reversed"] or paths.inner_headings_chosen(poses):
        trajectory = _core.Trajectory(poses, _core.TrajectoryConstraints(**chosen))
    else:  # the robot's poses: repeated points turn in place, chords against the headings are driven backwards
        del chosen["reversed"]
        trajectory = _core.Route(poses, _core.TrajectoryConstraints(**chosen))
    check_output_folder(args.out)
    written = [paths.write_trajectory_csv(trajectory, args.out / "trajectory.csv")]
    turns = [leg for leg in getattr(trajectory, "legs", []) if leg["kind"] == _core.LegKind.TURN]
    if turns:
        print(f"{len(turns)} turns in place: no WPILib JSON (it has none)")
    else:
        written.append(paths.write_wpilib_json(trajectory, args.out / "trajectory.json"))
    (args.out / "figures").mkdir(exist_ok=True)
    written.append(trajectory_figure(trajectory, args.out / "figures" / "trajectory.png"))
    s = trajectory.samples
    print(f"{len(poses)} poses: {trajectory.length:.3f} m in {trajectory.duration:.3f} s, {len(s['t'])} samples; "
          f"top speed {np.abs(s['speed']).max():.3f} m/s, largest |κ| {np.abs(s['curvature']).max():.3f} 1/m")
    print("written: " + ", ".join(str(p) for p in written))


def _add_plan_parser(sub) -> None:
    plan = sub.add_parser("plan", help="a trajectory from a CSV of poses or a PathPlanner .path, timed under limits",
                          description="Writes trajectory.csv, trajectory.json (WPILib's format) and "
                                      "figures/trajectory.png; a CSV has columns x, y and optionally heading or "
                                      "heading_deg; a .path file gives its own limits, which the options override.")
    plan.add_argument("poses", type=Path)
    plan.add_argument("--out", type=Path, default=Path("trajectory"), help="output folder (default: trajectory)")
    plan.add_argument("--max-speed", type=float, default=None, help="[m/s] (default: the .path file's, else 1)")
    plan.add_argument("--corner-deviation", type=float, default=None,
                      help="[m] the CSV is a polyline (x, y): turn each corner, passing it at most this far from it "
                           "(default: a pose at every point, heading along the bisector)")
    plan.add_argument("--reversed", action="store_true",
                      help="drive the path backwards (the robot faces against it; a .path file may say so too)")
    plan.add_argument("--max-acceleration", type=float, default=None, help="[m/s²] (default: the .path file's, else 1)")
    plan.add_argument("--max-deceleration", type=float, default=None, help="[m/s²] (default: the acceleration)")
    plan.add_argument("--max-centripetal-acceleration", type=float, default=None, help="[m/s²] (default: none)")
    plan.add_argument("--max-yaw-rate", type=float, default=None, help="[rad/s] (default: none)")
    plan.add_argument("--max-wheel-speed", type=float, default=None, help="[rad/s] (default: none)")
    plan.add_argument("--max-yaw-acceleration", type=float, default=None,
                      help="[rad/s²] in a turn in place (default: each wheel within the accelerations)")
    plan.add_argument("--track-width", type=float, default=None, help="[m], for the wheel speeds (default 0.3)")
    plan.add_argument("--wheel-radius", type=float, default=None, help="[m], for the wheel speeds (default 0.05)")
    plan.add_argument("--step", type=float, default=None, help="arc length between samples [m] (default 0.01)")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="unicycle", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("reproduce", help="the paper's simulations with their figures")
    rep.add_argument("scenario", choices=[*SCENARIOS, "all"])
    rep.add_argument("--out", type=Path, default=Path("figures"), help="output folder (default: figures)")
    rep.add_argument("--step", type=float, default=0.01, help="largest RK4 step [s] (default 0.01)")
    simp = sub.add_parser("simulate", help="a scenario from a TOML file")
    simp.add_argument("config", type=Path)
    simp.add_argument("--out", type=Path, default=None, help="write CSV, NPZ and figures here")
    cmpp = sub.add_parser("compare", help="the paper's law against the classic trackers on a scenario suite",
                          description="Runs every (scenario, disturbance, condition, controller) and writes "
                                      "comparison.md, comparison.csv, figures, and region-of-attraction maps.")
    cmpp.add_argument("--scenario", action="append", help="a scenario of the suite (repeatable; default: all)")
    cmpp.add_argument("--scenario-file", action="append", type=Path,
                      help="a scenario of one's own, as for 'simulate' plus settle_after (repeatable)")
    cmpp.add_argument("--disturbance", action="append", help="none, slip, constant or drift (repeatable; default: all)")
    cmpp.add_argument("--condition", action="append",
                      help="ideal, limited, noisy, delayed or real (repeatable; default: all)")
    cmpp.add_argument("--controller", action="append",
                      help="geometric, geometric_forward, geometric_extended, kanayama, samson, offset_point or dfl "
                           "(repeatable; default: all)")
    cmpp.add_argument("--out", type=Path, default=Path("comparison"), help="output folder (default: comparison)")
    cmpp.add_argument("--plot-conditions", default="ideal,real", help="conditions to plot (default: ideal,real)")
    cmpp.add_argument("--no-plots", action="store_true", help="tables and CSVs only")
    cmpp.add_argument("--roa", action="append",
                      help="scenario for the region of attraction (repeatable; default: circle, figure_eight "
                           "and every scenario file)")
    cmpp.add_argument("--roa-conditions", default="ideal,real", help="conditions of the sweeps (default: ideal,real)")
    cmpp.add_argument("--roa-offsets", default="lateral",
                      help="directions of the position offsets: lateral, longitudinal or both, comma-separated "
                           "(default: lateral)")
    cmpp.add_argument("--no-roa", action="store_true", help="skip the region-of-attraction sweeps")
    cmpp.add_argument("--threads", type=int, default=0, help="threads (default 0: every core)")
    cmpp.add_argument("--equal-bandwidth", action="store_true",
                      help="every law's gains at one bandwidth (5 cm tolerance for 5 cm/s effort, ω = 1 rad/s, "
                           "at 0.3 m/s: ControllerConfig.with_bandwidth) instead of its own")
    _add_plan_parser(sub)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "reproduce":
            check_output_folder(args.out)
            reproduce(args.scenario, args.out, args.step)
        elif args.command == "plan":
            _plan_command(args)
        elif args.command == "compare":
            if args.threads < 0:
                raise ConfigError(f"--threads must be ≥ 0 (0: every core), got {args.threads}")
            _compare_command(args)
        else:
            run_config_file(args.config, args.out)
    except _core.InvalidArgument as e:  # ConfigError included; any other error is a bug
        print(f"unicycle: error: {e}", file=sys.stderr)
        return 2
    except MemoryError as e:
        print(f"unicycle: error: out of memory: {e or 'the run is too large for this machine'}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("unicycle: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader closed the pipe (`| head`): the files are written; say nothing more.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
