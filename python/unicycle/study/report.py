"""The study's tables and files: comparison.csv and comparison.md, roa.csv and roa.md, and the
generated blocks of docs/comparison.md."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import numpy as np

from .plots import plot_case, plot_roa
from .run import ROA_BAND, RoaSweep, Run, region_of_attraction
from .suite import CONDITIONS, CONTROLLERS, METRICS, PERIOD, SETTLE_BAND, SUITE, SUMMARY_METRICS, Case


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

def read_roa_csv(path: Path) -> List[RoaSweep]:
    """The sweeps of a roa.csv that ``write_roa`` wrote, in its order (every number as written:
    the tables and claims computed from them are those of the sweeps themselves)."""
    groups: Dict[Tuple[str, str, str, str], List[dict]] = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            groups.setdefault((row["scenario"], row["condition"], row["controller"], row["axis"]), []).append(row)
    sweeps = []
    for (scenario, condition, controller, axis), rows in groups.items():
        offsets = list(dict.fromkeys(float(r["position_offset"]) for r in rows))
        headings = list(dict.fromkeys(float(r["heading_offset_deg"]) for r in rows))
        shape = (len(offsets), len(headings))
        if len(rows) != shape[0] * shape[1]:
            raise ValueError(f"{path}: sweep {scenario}/{condition}/{controller}/{axis} is not a full grid")
        final, settle = (np.array([float(r[key]) for r in rows]).reshape(shape)
                         for key in ("final_position_error", "settling_time"))
        sweeps.append(RoaSweep(scenario, condition, controller, np.radians(headings), np.array(offsets), final, settle,
                               float(rows[0]["nominal_final_error"]), float(rows[0]["duration"]), axis))
    return sweeps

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
    label = {key: text for key, text, _ in METRICS}[metric]
    lnames = list(dict.fromkeys(r.controller for r in runs))
    lines = [f"| scenario | disturbance | {' | '.join(lnames)} |",
             "|---|---|" + "---:|" * len(lnames)]
    for (scen, dist), values in _rows(runs, condition, metric).items():
        best = min(values.values())
        cells = [(f"**{_fmt(values[n])}**" if _is_best(values[n], best) else _fmt(values[n]))
                 if n in values else "" for n in lnames]
        lines.append(f"| {scen} | {dist} | {' | '.join(cells)} |")
    return [f"{label}, condition `{condition}` (best in bold):", "", *lines]

def wins(runs: Sequence[Run], condition: str, metric: str = "rms_position_error") -> Dict[str, int]:
    """How many (scenario, disturbance) rows each controller has the smallest value of `metric`
    in, as printed (ties at the printed precision count for each; a row where no run settles
    counts for none)."""
    count = {r.controller: 0 for r in runs}
    for values in _rows(runs, condition, metric).values():
        best = min(values.values())
        for name, value in values.items():
            if _is_best(value, best):
                count[name] += 1
    return count

def _is_best(value: float, best: float) -> bool:
    """The row's best as the tables print it: laws that differ below the printed precision (the
    paper's law and its extended estimate where there is nothing to estimate, to rounding) tie."""
    return best < math.inf and _fmt(value) == _fmt(best)

def summary_block(runs: Sequence[Run], condition: str, metric: str = "rms_position_error") -> List[str]:
    """The summary table and its line of rows won, as comparison.md and the report show them."""
    w = wins(runs, condition, metric)
    return [*summary_table(runs, condition, metric), "",
            "Rows won: " + ", ".join(f"`{k}` {v}" for k, v in w.items()) + "."]

def full_table(runs: Sequence[Run]) -> List[str]:
    head = ["scenario", "disturbance", "condition", "controller", *[text for _, text, _ in METRICS]]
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
                    "final_position_error", "settling_time", "converged", "nominal_final_error", "duration"])
        for s in sweeps:
            for i, d in enumerate(s.position_offsets):
                for j, h in enumerate(s.heading_offsets):
                    w.writerow([s.scenario, s.condition, s.controller, s.axis, repr(math.degrees(float(h))),
                                repr(float(d)), repr(float(s.final_error[i, j])), repr(float(s.settling_time[i, j])),
                                int(s.converged[i, j]), repr(s.nominal_error), repr(s.duration)])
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
        paths.update(plot_roa(groups, out / "figures"))
    return paths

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

#: The report's tables at equal bandwidth (EQUAL_BANDWIDTH): (block name, condition).
REPORT_EQUAL: Tuple[Tuple[str, str], ...] = (("equal:ideal", "ideal"), ("equal:real", "real"))

def report_blocks(runs: Sequence[Run], sweeps: Sequence[RoaSweep],
                  equal_runs: Sequence[Run] = ()) -> Dict[str, str]:
    """The generated blocks of the report, by name (the equal-bandwidth tables from
    `equal_runs`, when given)."""
    blocks = {}
    for name, condition, metric in REPORT_TABLES:
        blocks[name] = "\n".join(summary_block(runs, condition, metric))
    if equal_runs:
        for name, condition in REPORT_EQUAL:
            blocks[name] = "\n".join(summary_block(equal_runs, condition))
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
