"""The comparison study: the paper's controller against the classic unicycle trackers, on one
suite of scenarios, disturbances and robot conditions, every law run by the same sampled-data
``Controller`` (same period, estimator, limits, delay line and noise), so that a row of the
table changes the law alone.

``run_suite`` returns one ``Run`` per (scenario, disturbance, condition, controller) with the
metrics of ``batch_simulate``; ``region_of_attraction`` sweeps initial heading and position
(sideways or along-track) offsets; ``write_report`` and ``write_roa`` write the Markdown tables, the CSVs and the figures.
"""

from __future__ import annotations

import concurrent.futures
import csv
import dataclasses
import math
import os
from pathlib import Path
from typing import Callable, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from . import _core
from .result import SimulationResult, simulate

#: The control period of every run of the study [s].
PERIOD = 0.01


# --- Scenarios ------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Case:
    """A reference, where the robot starts, how long it runs, and when its transient is over."""
    name: str
    title: str
    make_reference: Callable[[], object]
    duration: float
    initial_position: Tuple[float, float]
    initial_heading: float  #: [rad]
    settle_after: float     #: start of the settled window [s]
    #: disturbances of its own (a scenario file's); None: the suite's
    disturbances: Optional[Dict[str, object]] = None
    #: gains of the paper's law (a scenario file's); None: the paper's
    gains: Optional[Tuple[object, object]] = None

    def reference(self):
        return self.make_reference()


def _from_function(position, velocity, acceleration, duration: float, spacing: float = 0.25):
    """Quintic Hermite interpolation of an analytic curve, sampled with its exact derivatives."""
    t = np.arange(0.0, duration + spacing / 2, spacing)
    return _core.from_samples(t, position(t), velocity(t), acceleration(t))


def figure_eight(half_width: float = 1.5, lap: float = 40.0, laps: int = 2):
    """A lemniscate of Gerono: x = a sin ωt, y = (a/2) sin 2ωt, one lap every `lap` seconds."""
    a, w = half_width, 2 * math.pi / lap
    return _from_function(
        lambda t: np.column_stack([a * np.sin(w * t), a / 2 * np.sin(2 * w * t)]),
        lambda t: np.column_stack([a * w * np.cos(w * t), a * w * np.cos(2 * w * t)]),
        lambda t: np.column_stack([-a * w * w * np.sin(w * t), -2 * a * w * w * np.sin(2 * w * t)]),
        laps * lap)


def back_and_forth(amplitude: float = 1.0, period: float = 20.0, duration: float = 60.0):
    """x = A sin(2πt/T), y = 0: the reference velocity reverses every T/2 seconds."""
    w = 2 * math.pi / period
    zero = lambda t: np.zeros_like(t)  # noqa: E731
    return _from_function(
        lambda t: np.column_stack([amplitude * np.sin(w * t), zero(t)]),
        lambda t: np.column_stack([amplitude * w * np.cos(w * t), zero(t)]),
        lambda t: np.column_stack([-amplitude * w * w * np.sin(w * t), zero(t)]),
        duration)


def stop_and_go():
    """A 2 m × 1.5 m loop of rest-to-rest moves of 10 s, pausing 4 s at every corner."""
    corners = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.5], [0.0, 1.5], [0.0, 0.0]]
    return _core.rest_to_rest(corners, [10.0] * 4, 4.0)


SUITE: Dict[str, Case] = {c.name: c for c in (
    Case("circle", "Circle, r = 1.5 m, 0.3 m/s", lambda: _core.circle([0.0, 0.0], 1.5, 0.2),
         60.0, (1.0, -0.3), math.radians(30.0), 30.0),
    Case("figure_eight", "Figure-eight, 3 m × 1.5 m, 40 s a lap", figure_eight,
         80.0, (-0.3, 0.2), 0.0, 40.0),
    Case("square", "The paper's square (Table 1)", lambda: _core.square(0.15),
         120.0, (0.0, 0.0), math.radians(60.0), 20.0),
    Case("parabola", "The paper's parabola (Table 2)", lambda: _core.parabola(0.05, 0.001),
         100.0, (0.0, 0.0), math.radians(60.0), 40.0),
    Case("back_and_forth", "Back and forth, ±1 m, reversing every 10 s", back_and_forth,
         60.0, (0.0, 0.3), 0.0, 20.0),
    Case("stop_and_go", "Stop and go: four moves, 4 s pauses", stop_and_go,
         52.0, (-0.1, -0.1), math.radians(20.0), 20.0),
    Case("heading_+179", "Line at 0.3 m/s, starting at +179° heading error",
         lambda: _core.line([0.0, 0.0], [0.3, 0.0], 60.0), 40.0, (0.0, 0.0), math.radians(179.0), 20.0),
    Case("heading_-179", "Line at 0.3 m/s, starting at −179° heading error",
         lambda: _core.line([0.0, 0.0], [0.3, 0.0], 60.0), 40.0, (0.0, 0.0), math.radians(-179.0), 20.0),
)}

#: Disturbances: none, the paper's speed-proportional slip, a constant drift (a current, a
#: slope) and a slowly varying one (a drift whose direction turns once in about two minutes).
DISTURBANCES: Dict[str, Callable[[], object]] = {
    "none": _core.Disturbance.none,
    "slip": _core.Disturbance.paper,
    "constant": lambda: _core.Disturbance.constant([0.03, -0.02]),
    "drift": lambda: _core.Disturbance.rotating_drift([0.03, 0.0], 0.05),
}

LIMITS = dict(max_speed=0.5, max_yaw_rate=1.0, max_acceleration=1.0, max_yaw_acceleration=3.0)
NOISE = dict(position_noise=0.005, heading_noise=0.01)

#: Robot conditions: ideal, actuator limits, measurement noise, a one-sample input delay, all three.
CONDITIONS: Dict[str, Dict[str, object]] = {
    "ideal": {},
    "limited": {"limits": LIMITS},
    "noisy": {"noise": NOISE},
    "delayed": {"input_delay": 1},
    "real": {"limits": LIMITS, "noise": NOISE, "input_delay": 1},
}


@dataclasses.dataclass(frozen=True)
class ControllerSpec:
    name: str
    title: str
    law: object
    mode: object = _core.HeadingMode.BIDIRECTIONAL


CONTROLLERS: Dict[str, ControllerSpec] = {c.name: c for c in (
    ControllerSpec("geometric", "Geometric + I&I (paper)", _core.Law.GEOMETRIC),
    ControllerSpec("geometric_forward", "Geometric + I&I, forward only", _core.Law.GEOMETRIC,
                   _core.HeadingMode.FORWARD_ONLY),
    ControllerSpec("kanayama", "Kanayama 1990", _core.Law.KANAYAMA),
    ControllerSpec("samson", "Samson (Ramsete)", _core.Law.SAMSON),
    ControllerSpec("offset_point", "Offset point (b = 0.2 m)", _core.Law.OFFSET_POINT),
    ControllerSpec("dfl", "Dynamic feedback linearisation", _core.Law.DYNAMIC_FEEDBACK_LINEARIZATION),
)}

#: The per-run metrics, in the order of the CSV, with the unit and scale of the Markdown table.
METRICS: Tuple[Tuple[str, str, float], ...] = (
    ("rms_position_error", "RMS err [mm]", 1e3),
    ("max_position_error", "max err [mm]", 1e3),
    ("final_position_error", "final err [mm]", 1e3),
    ("iae", "IAE [m·s]", 1.0),
    ("settling_time", "settle [s]", 1.0),
    ("rms_speed", "RMS v [m/s]", 1.0),
    ("max_abs_speed", "peak |v| [m/s]", 1.0),
    ("min_speed", "min v [m/s]", 1.0),
    ("rms_yaw_rate", "RMS r [rad/s]", 1.0),
    ("max_abs_yaw_rate", "peak |r| [rad/s]", 1.0),
    ("saturated_fraction", "saturated [%]", 100.0),
    ("max_estimate_error", "max est err [mm/s]", 1e3),
    ("final_estimate_error", "final est err [mm/s]", 1e3),
    ("faults", "faults", 1.0),
)

#: The metrics comparison.md tabulates per condition (every metric is in its table of every run).
SUMMARY_METRICS = ("rms_position_error", "settling_time", "max_abs_yaw_rate", "saturated_fraction")

#: A run "settles" when its position error stays within this band [m].
SETTLE_BAND = 0.02


def controller_config(controller: ControllerSpec, condition: str, gains=None):
    """The Controller configuration of one controller under one condition."""
    c = CONDITIONS[condition]
    limits = _core.CommandLimits(**c["limits"]) if "limits" in c else _core.CommandLimits()
    tracker, estimator = gains if gains is not None else (_core.TrackerGains.paper(), _core.EstimatorGains.paper())
    return _core.ControllerConfig(tracker=tracker, estimator=estimator, limits=limits, period=PERIOD,
                                  mode=controller.mode, input_delay=int(c.get("input_delay", 0)),
                                  law=controller.law)


def run_config(case: Case, disturbance, condition: str, controller: ControllerSpec, seed: int = 1):
    """The SampledSimulationConfig of one run of the study."""
    noise = CONDITIONS[condition].get("noise", {})
    return _core.SampledSimulationConfig(
        controller_config(controller, condition, case.gains), disturbance, list(case.initial_position),
        case.initial_heading, duration=case.duration, position_noise=noise.get("position_noise", 0.0),
        heading_noise=noise.get("heading_noise", 0.0), seed=seed)


@dataclasses.dataclass
class Run:
    scenario: str
    disturbance: str
    condition: str
    controller: str
    metrics: Dict[str, float]


def _disturbances(case: Case, names: Sequence[str]) -> Dict[str, object]:
    if case.disturbances is not None:
        return case.disturbances
    return {n: DISTURBANCES[n]() for n in names}


def _select(name: str, given: Optional[Sequence[str]], known: Iterable[str]) -> List[str]:
    known = list(known)
    if not given:
        return known
    for g in given:
        if g not in known:
            raise _core.InvalidArgument(f"{name}: unknown '{g}'; choose from {', '.join(known)}")
    return list(dict.fromkeys(given))


def run_suite(cases: Sequence[Case], disturbances: Optional[Sequence[str]] = None,
              conditions: Optional[Sequence[str]] = None, controllers: Optional[Sequence[str]] = None,
              threads: int = 0, progress: Optional[Callable[[int], None]] = None) -> List[Run]:
    """Every (scenario, disturbance, condition, controller) of the selection, one C++ run each,
    the runs spread over `threads` threads (0: every core); progress(1), when given, after each."""
    dnames = _select("disturbances", disturbances, DISTURBANCES)
    cnames = _select("conditions", conditions, CONDITIONS)
    lnames = _select("controllers", controllers, CONTROLLERS)
    jobs = []
    for case in cases:
        reference = case.reference()
        for dname, dist in _disturbances(case, dnames).items():
            for cond in cnames:
                for lname in lnames:
                    jobs.append((case, reference, dname, dist, cond, lname))

    def one(job) -> Run:
        case, reference, dname, dist, cond, lname = job
        config = run_config(case, dist, cond, CONTROLLERS[lname])
        out = _core.batch_simulate(config, reference, seeds=[1], settle_after=case.settle_after,
                                   settle_band=SETTLE_BAND, threads=1)
        if progress is not None:
            progress(1)
        return Run(case.name, dname, cond, lname, {k: float(out[k][0]) for k, _, _ in METRICS})

    workers = threads if threads > 0 else (os.cpu_count() or 1)
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:  # the C++ runs drop the GIL
        return list(pool.map(one, jobs))


def trace(case: Case, disturbance_name: str, condition: str, controller: str) -> SimulationResult:
    """The whole time series of one run of the study (for plots and for checking its metrics)."""
    dist = _disturbances(case, [disturbance_name])[disturbance_name]
    return simulate(run_config(case, dist, condition, CONTROLLERS[controller]), case.reference())


# --- Region of attraction -------------------------------------------------------------------

@dataclasses.dataclass
class RoaSweep:
    scenario: str
    condition: str
    controller: str
    heading_offsets: np.ndarray   #: [rad], columns of the maps
    position_offsets: np.ndarray  #: [m], rows of the maps, along `axis`
    final_error: np.ndarray       #: [m], position offset × heading
    settling_time: np.ndarray     #: [s], the last time the error left nominal_error + band
    nominal_error: float          #: the final error from a start on the reference
    duration: float
    #: "lateral": offsets to the left of the reference's direction; "longitudinal": ahead of it
    axis: str = "lateral"

    @property
    def converged(self) -> np.ndarray:
        """final_error ≤ nominal_error + ROA_BAND, per start."""
        return self.final_error <= self.nominal_error + ROA_BAND

    @property
    def share(self) -> float:
        return float(self.converged.mean())

    def settling_percentile(self, q: float) -> float:
        """The q-th percentile of the settling time over the converged starts (inf if none)."""
        t = self.settling_time[self.converged]
        return float(np.percentile(t, q)) if t.size else math.inf


#: The directions of the position offsets of a sweep.
ROA_AXES = ("lateral", "longitudinal")

#: Converged: the final error is within this of the law's own final error from a perfect start
#: (for the offset-point law, whose axle centre stays about b off the path, that error is b) [m].
ROA_BAND = SETTLE_BAND


def region_of_attraction(case: Case, condition: str, controllers: Optional[Sequence[str]] = None,
                         heading_offsets_deg: Optional[np.ndarray] = None,
                         position_offsets: Optional[np.ndarray] = None, threads: int = 0,
                         axis: str = "lateral") -> List[RoaSweep]:
    """Starts offset from the reference's initial posture by a heading and a distance along
    `axis` (sideways or along the track), without disturbance, one batch of runs per
    controller. Each law is first run from the reference's own posture; a start converges if it
    ends within ROA_BAND of that run's final error, and its settling time is the last time it
    was further."""
    lnames = _select("controllers", controllers, CONTROLLERS)
    headings = np.radians(np.linspace(-179.0, 179.0, 37) if heading_offsets_deg is None
                          else np.asarray(heading_offsets_deg, float))
    if axis not in ROA_AXES:
        raise _core.InvalidArgument(f"axis: unknown '{axis}'; choose from {', '.join(ROA_AXES)}")
    offsets = np.linspace(-2.0, 2.0, 21) if position_offsets is None else np.asarray(position_offsets, float)
    reference = case.reference()
    s0 = reference.evaluate(0.0)
    v0 = np.asarray(s0.velocity)
    psi0 = math.atan2(v0[1], v0[0]) if np.linalg.norm(v0) > 1e-9 else case.initial_heading
    direction = (np.array([-math.sin(psi0), math.cos(psi0)]) if axis == "lateral"
                 else np.array([math.cos(psi0), math.sin(psi0)]))
    L, H = np.meshgrid(offsets, headings, indexing="ij")
    positions = np.asarray(s0.position)[None, :] + L.reshape(-1, 1) * direction[None, :]
    heads = psi0 + H.reshape(-1)
    sweeps = []
    for lname in lnames:
        config = run_config(case, _core.Disturbance.none(), condition, CONTROLLERS[lname])
        nominal = float(_core.batch_simulate(config, reference, initial_positions=[np.asarray(s0.position)],
                                             initial_headings=[psi0], settle_after=case.settle_after,
                                             threads=1)["final_position_error"][0])
        out = _core.batch_simulate(config, reference, initial_positions=positions, initial_headings=heads,
                                   settle_after=case.settle_after, settle_band=nominal + ROA_BAND, threads=threads)
        final = np.asarray(out["final_position_error"]).reshape(L.shape)
        settle = np.asarray(out["settling_time"]).reshape(L.shape)
        sweeps.append(RoaSweep(case.name, condition, lname, headings, offsets, final, settle, nominal,
                               case.duration, axis))
    return sweeps


# --- Output ---------------------------------------------------------------------------------

def _fmt(value: float) -> str:
    if value == math.inf:
        return "never"
    if not math.isfinite(value):
        return str(value)
    if value == 0:
        return "0"
    if abs(value) >= 100:
        return f"{value:.0f}"
    return f"{value:.3g}"


def write_csv(runs: Sequence[Run], path: Path) -> Path:
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "disturbance", "condition", "controller", *[k for k, _, _ in METRICS]])
        for r in runs:
            w.writerow([r.scenario, r.disturbance, r.condition, r.controller,
                        *[repr(r.metrics[k]) for k, _, _ in METRICS]])
    return path


def read_csv(path: Path) -> List[Run]:
    with open(path, newline="") as f:
        return [Run(row.pop("scenario"), row.pop("disturbance"), row.pop("condition"), row.pop("controller"),
                    {k: float(v) for k, v in row.items()}) for row in csv.DictReader(f)]


def shown_value(run: Run, metric: str) -> float:
    """The value the tables show: scaled to the table's unit; a settling time is infinite
    ("never") when the run ends outside the band."""
    if metric == "settling_time" and run.metrics["final_position_error"] > SETTLE_BAND:
        return math.inf
    return run.metrics[metric] * {k: s for k, _, s in METRICS}[metric]


def _rows(runs: Sequence[Run], condition: str, metric: str) -> Dict[Tuple[str, str], Dict[str, float]]:
    rows: Dict[Tuple[str, str], Dict[str, float]] = {}
    for r in runs:
        if r.condition == condition:
            rows.setdefault((r.scenario, r.disturbance), {})[r.controller] = shown_value(r, metric)
    return rows


def summary_table(runs: Sequence[Run], condition: str, metric: str = "rms_position_error") -> List[str]:
    """Markdown: one row per (scenario, disturbance), one column per controller, the best in bold."""
    label = {k: l for k, l, _ in METRICS}[metric]
    lnames = list(dict.fromkeys(r.controller for r in runs))
    lines = [f"| scenario | disturbance | {' | '.join(lnames)} |",
             "|---|---|" + "---:|" * len(lnames)]
    for (scen, dist), values in _rows(runs, condition, metric).items():
        best = min(values.values())
        cells = [(f"**{_fmt(values[n])}**" if values[n] == best and best < math.inf else _fmt(values[n]))
                 if n in values else "" for n in lnames]
        lines.append(f"| {scen} | {dist} | {' | '.join(cells)} |")
    return [f"{label}, condition `{condition}` (best in bold):", "", *lines]


def wins(runs: Sequence[Run], condition: str, metric: str = "rms_position_error") -> Dict[str, int]:
    """How many (scenario, disturbance) rows each controller has the smallest value of `metric`
    in (ties count for each; a row where no run settles counts for none)."""
    count = {r.controller: 0 for r in runs}
    for values in _rows(runs, condition, metric).values():
        best = min(values.values())
        for name, value in values.items():
            if value == best and best < math.inf:
                count[name] += 1
    return count


def summary_block(runs: Sequence[Run], condition: str, metric: str = "rms_position_error") -> List[str]:
    """The summary table and its line of rows won, as comparison.md and the report show them."""
    w = wins(runs, condition, metric)
    return [*summary_table(runs, condition, metric), "",
            "Rows won: " + ", ".join(f"`{k}` {v}" for k, v in w.items()) + "."]


def full_table(runs: Sequence[Run]) -> List[str]:
    head = ["scenario", "disturbance", "condition", "controller", *[l for _, l, _ in METRICS]]
    lines = ["| " + " | ".join(head) + " |", "|---|---|---|---|" + "---:|" * len(METRICS)]
    for r in runs:
        cells = [_fmt(shown_value(r, k)) for k, _, _ in METRICS]
        lines.append(f"| {r.scenario} | {r.disturbance} | {r.condition} | {r.controller} | {' | '.join(cells)} |")
    return lines


def markdown(runs: Sequence[Run], cases: Sequence[Case]) -> str:
    conditions = list(dict.fromkeys(r.condition for r in runs))
    out = ["# Tracker comparison", "",
           f"Every run: the sampled-data Controller at {1 / PERIOD:g} Hz, the same estimator, limits, delay "
           f"and noise for every law. Errors are ‖X − X_d‖ of the wheel-axle centre; RMS and max after each "
           f"scenario's transient; settling: the last time the error left a {SETTLE_BAND * 100:g} cm band.", "",
           "Scenarios:", ""]
    for c in cases:
        out.append(f"- `{c.name}`: {c.title}; {c.duration:g} s, start at ({c.initial_position[0]:g}, "
                   f"{c.initial_position[1]:g}) m, {math.degrees(c.initial_heading):g}°, settled after "
                   f"{c.settle_after:g} s.")
    out += ["", "Controllers: " + ", ".join(f"`{n}` ({CONTROLLERS[n].title})"
                                             for n in dict.fromkeys(r.controller for r in runs)) + ".", ""]
    for cond in conditions:
        out += ["## Condition `" + cond + "`", ""]
        for metric in SUMMARY_METRICS:
            out += [*summary_block(runs, cond, metric), ""]
    out += ["## Every run", "", *full_table(runs), ""]
    return "\n".join(out)


def plot_case(case: Case, disturbance: str, condition: str, controllers: Sequence[str], out_dir: Path) -> Path:
    """Paths (left) and ‖X − X_d‖ against time (right) of every controller, overlaid."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6), gridspec_kw={"width_ratios": [1, 1.4]})
    reference_drawn = False
    for name in controllers:
        r = trace(case, disturbance, condition, name)
        if not reference_drawn:
            a1.plot(r.X_d[:, 0], r.X_d[:, 1], "k--", lw=1.2, label="reference")
            reference_drawn = True
        style = "--" if name == "geometric_forward" else "-"  # it often overlays the paper's law
        a1.plot(r.X[:, 0], r.X[:, 1], style, lw=1, label=name)
        a2.semilogy(r.t, np.maximum(np.linalg.norm(r.error, axis=1), 1e-7), style, lw=1, label=name)
    a1.plot(*case.initial_position, "ko", ms=4)
    a1.set_aspect("equal", adjustable="datalim")
    a1.set_xlabel("x [m]")
    a1.set_ylabel("y [m]")
    a1.grid(alpha=0.3)
    a2.axvline(case.settle_after, color="0.6", lw=0.8, ls=":")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("‖X − X_d‖ [m]")
    a2.grid(alpha=0.3, which="both")
    a2.legend(fontsize=8, loc="upper right")
    fig.suptitle(f"{case.title} — disturbance {disturbance}, condition {condition}")
    fig.tight_layout()
    path = out_dir / f"{case.name}_{disturbance}_{condition}.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def write_report(runs: Sequence[Run], cases: Sequence[Case], out: Path,
                 plot_conditions: Sequence[str] = ("ideal", "real")) -> Dict[str, Path]:
    """comparison.md, comparison.csv and, for the plotted conditions, one figure per
    (scenario, disturbance, condition)."""
    out.mkdir(parents=True, exist_ok=True)
    paths = {"csv": write_csv(runs, out / "comparison.csv")}
    md = out / "comparison.md"
    md.write_text(markdown(runs, cases))
    paths["markdown"] = md
    if plot_conditions:
        fig_dir = out / "figures"
        fig_dir.mkdir(exist_ok=True)
        controllers = list(dict.fromkeys(r.controller for r in runs))
        done = set()
        for r in runs:
            key = (r.scenario, r.disturbance, r.condition)
            if r.condition in plot_conditions and key not in done:
                done.add(key)
                case = next(c for c in cases if c.name == r.scenario)
                paths["figure " + "/".join(key)] = plot_case(case, r.disturbance, r.condition, controllers, fig_dir)
    return paths


def write_roa(sweeps: Sequence[RoaSweep], out: Path, plot: bool = True) -> Dict[str, Path]:
    """roa.csv (every start), roa.md (share converged) and one map per (scenario, condition)."""
    out.mkdir(parents=True, exist_ok=True)
    csv_path = out / "roa.csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "condition", "controller", "axis", "heading_offset_deg", "position_offset",
                    "final_position_error", "settling_time", "converged"])
        for s in sweeps:
            for i, d in enumerate(s.position_offsets):
                for j, h in enumerate(s.heading_offsets):
                    w.writerow([s.scenario, s.condition, s.controller, s.axis, f"{math.degrees(h):.6g}", f"{d:.6g}",
                                repr(float(s.final_error[i, j])), repr(float(s.settling_time[i, j])),
                                int(s.converged[i, j])])
    groups: Dict[Tuple[str, str, str], List[RoaSweep]] = {}
    for s in sweeps:
        groups.setdefault((s.scenario, s.condition, s.axis), []).append(s)
    lines = ["# Region of attraction", "",
             f"Starts offset from the reference's initial posture by a heading and a distance sideways "
             f"(lateral) or along the track (longitudinal), no disturbance. Converged: final ‖X − X_d‖ within {ROA_BAND * 100:g} cm of the law's own "
             f"final error from a start on the reference.", "", *roa_table(sweeps)]
    md = out / "roa.md"
    md.write_text("\n".join(lines) + "\n")
    paths = {"roa_csv": csv_path, "roa_markdown": md}
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig_dir = out / "figures"
        fig_dir.mkdir(exist_ok=True)
        for (scen, cond, axis), group in groups.items():
            cols = min(3, len(group))
            rows = (len(group) + cols - 1) // cols
            fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.9 * rows), squeeze=False,
                                     constrained_layout=True)
            top = max(float(np.max(s.settling_time)) for s in group) or 1.0
            image = None
            for ax, s in zip(axes.flat, group):
                shown = np.where(s.converged, s.settling_time, np.nan)
                image = ax.pcolormesh(np.degrees(s.heading_offsets), s.position_offsets, shown, vmin=0,
                                      vmax=top, cmap="viridis", shading="nearest")
                if not s.converged.all():
                    ax.contourf(np.degrees(s.heading_offsets), s.position_offsets, (~s.converged).astype(float),
                                levels=[0.5, 1.5], colors="red", alpha=0.6)
                ax.set_title(f"{s.controller}\n{100 * s.share:.0f}% converge, "
                             f"median settling {s.settling_percentile(50):.1f} s", fontsize=9)
                ax.set_xlabel("initial heading offset [°]")
                ax.set_ylabel(f"initial {axis} offset [m]")
            for ax in list(axes.flat)[len(group):]:
                ax.set_visible(False)
            fig.colorbar(image, ax=axes.ravel().tolist(), label="settling time [s]")
            fig.suptitle(f"Region of attraction: {scen}, condition {cond}\n"
                         f"(colour: settling time; red: no convergence)", fontsize=10)
            path = fig_dir / (f"roa_{scen}_{cond}.png" if axis == "lateral" else f"roa_{scen}_{cond}_{axis}.png")
            fig.savefig(path, dpi=100)
            plt.close(fig)
            paths[f"roa figure {scen}/{cond}/{axis}"] = path
    return paths


def case_from_file(path: Path) -> Case:
    """A scenario of one's own from a TOML file: the tables of ``unicycle simulate`` plus an
    optional top-level ``settle_after`` (default: half the duration) and ``title``. Its
    [disturbance], if given, replaces the suite's four; its [gains] are the paper's law's. Its
    ``step`` and ``initial.disturbance_prior`` are read and checked but not used: every run of
    the study is the Controller at 100 Hz starting with a zero estimate, as for the suite."""
    from .cli import _SCHEMA, ConfigError, _check_log_memory, _get, _number, build_disturbance, build_gains, \
        build_initial, build_reference, check_sections, load_toml

    data = load_toml(path)
    schema = dict(_SCHEMA)
    schema[""] = set(_SCHEMA[""]) | {"settle_after", "title"}
    check_sections(data, schema)
    reference_table = _get(data, "reference", "", required=True)
    build_reference(reference_table)  # fail now, with the key named, rather than in a worker
    position, heading, _ = build_initial(data.get("initial", {}))
    duration = _number(data, "duration", "", required=True)
    if not 0 < duration <= 1e7:
        raise ConfigError(f"duration must be in (0, 1e7] s, got {duration}")
    _check_log_memory(duration / 0.01, "duration")  # the study's plots hold each run's series
    if "title" in data and not isinstance(data["title"], str):
        raise ConfigError(f"title must be a string, got {data['title']!r}")
    settle = _number(data, "settle_after", "", duration / 2)
    if not 0 <= settle < duration:
        raise ConfigError(f"settle_after must be in [0, duration), got {settle}")
    disturbances = None
    if "disturbance" in data:
        disturbance = build_disturbance(data["disturbance"])  # requires its type
        disturbances = {data["disturbance"]["type"]: disturbance}
    gains = build_gains(data["gains"]) if "gains" in data else None
    return Case(Path(path).stem, str(data.get("title", Path(path).stem)), lambda: build_reference(reference_table),
                duration, (float(position[0]), float(position[1])), heading, settle, disturbances, gains)


# --- The report's generated blocks ----------------------------------------------------------

#: The blocks of docs/comparison.md written from a fresh run: (name, condition, metric).
REPORT_TABLES: Tuple[Tuple[str, str, str], ...] = (
    *((f"rms:{c}", c, "rms_position_error") for c in CONDITIONS),
    ("settle:ideal", "ideal", "settling_time"),
    ("yaw:real", "real", "max_abs_yaw_rate"),
    ("saturated:real", "real", "saturated_fraction"),
)
#: The report's region-of-attraction sweeps: (scenario, condition).
REPORT_ROA: Tuple[Tuple[str, str], ...] = (("circle", "ideal"), ("circle", "real"),
                                           ("figure_eight", "ideal"), ("figure_eight", "real"))


def roa_table(sweeps: Sequence[RoaSweep]) -> List[str]:
    lines = ["| scenario | condition | offsets | controller | starts | converged [%] | settling median [s] | "
             "settling 95% [s] | settling max [s] | nominal final err [mm] | worst final err [mm] |",
             "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for s in sweeps:
        lines.append(f"| {s.scenario} | {s.condition} | {s.axis} | {s.controller} | {s.converged.size} | "
                     f"{100 * s.share:.1f} | {_fmt(s.settling_percentile(50))} | {_fmt(s.settling_percentile(95))} | "
                     f"{_fmt(s.settling_percentile(100))} | {_fmt(1e3 * s.nominal_error)} | "
                     f"{_fmt(1e3 * float(s.final_error.max()))} |")
    return lines


def report_blocks(runs: Sequence[Run], sweeps: Sequence[RoaSweep]) -> Dict[str, str]:
    """The generated blocks of the report, by name."""
    blocks = {}
    for name, condition, metric in REPORT_TABLES:
        blocks[name] = "\n".join(summary_block(runs, condition, metric))
    blocks["roa"] = "\n".join(roa_table(sweeps))
    return blocks


def report_sweeps(threads: int = 0) -> List[RoaSweep]:
    return [s for scen, cond in REPORT_ROA for s in region_of_attraction(SUITE[scen], cond, threads=threads)]


def fill_report(text: str, blocks: Dict[str, str]) -> str:
    """Replaces every <!-- BEGIN name --> … <!-- END name --> of `text` by its block."""
    import re

    def one(match):
        name = match.group(1)
        if name not in blocks:
            raise ValueError(f"report block '{name}' is not generated; known: {', '.join(blocks)}")
        return f"<!-- BEGIN {name} -->\n{blocks[name]}\n<!-- END {name} -->"

    return re.sub(r"<!-- BEGIN (\S+) -->\n.*?<!-- END \1 -->", one, text, flags=re.S)
