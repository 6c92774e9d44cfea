"""`unicycle compare`: its metrics recomputed from the time series, its files, its options and errors."""

import csv
import math
import re
import subprocess
import sys

import numpy as np
import pytest
import unicycle as uc
from command_line import run_cli
from unicycle import study as cmp

run = run_cli


def metrics_from_trace(r: uc.SimulationResult, settle_after: float, band: float):
    """The metric definitions, written again on the whole time series of a run."""
    h = cmp.PERIOD
    e = np.linalg.norm(r.error, axis=1)
    z = np.linalg.norm(r.delta - r.delta_hat, axis=1)
    settled = r.t >= settle_after
    outside = np.nonzero(e > band)[0]
    return {
        "rms_position_error": math.sqrt(np.mean(e[settled] ** 2)),
        "max_position_error": e[settled].max(),
        "final_position_error": e[-1],
        "iae": e.sum() * h,
        "settling_time": r.t[outside[-1]] - r.t[0] if outside.size else 0.0,
        "rms_speed": math.sqrt(np.mean(r.v ** 2)),
        "max_abs_speed": np.abs(r.v).max(),
        "min_speed": r.v.min(),
        "rms_yaw_rate": math.sqrt(np.mean(r.r ** 2)),
        "max_abs_yaw_rate": np.abs(r.r).max(),
        "saturated_fraction": r.saturated.mean(),
        "max_estimate_error": z[settled].max(),
        "final_estimate_error": z[-1],
        "faults": float(np.isin(r.status, [int(uc.Status.NON_FINITE_INPUT), int(uc.Status.INVALID_HEADING)]).sum()),
        "traction_lost": float((r.status == int(uc.Status.TRACTION_LOST)).sum()),
    }


@pytest.mark.parametrize("scenario,disturbance,condition,controller", [
    ("circle", "slip", "real", "kanayama"),
    ("stop_and_go", "drift", "limited", "geometric"),
    ("back_and_forth", "none", "delayed", "dfl"),
    ("heading_-179", "constant", "noisy", "geometric_forward"),
    ("square", "slip", "ideal", "samson"),
    ("figure_eight", "drift", "real", "offset_point"),
])
def test_metrics_equal_those_recomputed_from_the_time_series(scenario, disturbance, condition, controller):
    case = cmp.SUITE[scenario]
    [run_] = cmp.run_suite([case], [disturbance], [condition], [controller])
    trace = cmp.trace(case, disturbance, condition, controller)
    expected = metrics_from_trace(trace, case.settle_after, cmp.SETTLE_BAND)
    assert set(expected) == {k for k, _, _ in cmp.METRICS}
    for key, value in expected.items():
        assert run_.metrics[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key


def test_suite_covers_what_it_promises(study_command):
    """Every scenario × disturbance × condition × controller, the scenarios as named (the
    study as `unicycle compare` writes it, read back from its CSV)."""
    runs = study_command["runs"]
    assert len(runs) == len(cmp.SUITE) * len(cmp.DISTURBANCES) * len(cmp.CONDITIONS) * len(cmp.CONTROLLERS)
    assert {r.controller for r in runs} == set(cmp.CONTROLLERS)
    assert all(r.metrics["faults"] == 0 for r in runs)
    # Back and forth reverses the reference velocity; stop and go brings it to rest.
    ref = cmp.SUITE["back_and_forth"].reference()
    vx = np.array([ref.evaluate(t).velocity[0] for t in np.arange(0, 60, 0.5)])
    assert vx.max() > 0.3 and vx.min() < -0.3
    stop = cmp.SUITE["stop_and_go"].reference()
    assert np.linalg.norm(stop.evaluate(12.0).velocity) == 0.0 and np.linalg.norm(stop.evaluate(5.0).velocity) > 0.2
    # The ±179° starts: the heading error to the reference's direction is 179°.
    for name, sign in (("heading_+179", 1), ("heading_-179", -1)):
        assert math.degrees(cmp.SUITE[name].initial_heading) == pytest.approx(sign * 179)
    # The figure-eight interpolation is the analytic curve to within 1e-6 m.
    eight = cmp.figure_eight()
    t = np.linspace(0, 80, 997)
    analytic = np.column_stack([1.5 * np.sin(2 * np.pi * t / 40), 0.75 * np.sin(4 * np.pi * t / 40)])
    assert np.abs(np.array([eight.evaluate(s).position for s in t]) - analytic).max() < 1e-6
    # The limits act, and only under the conditions that have them.
    for r in runs:
        if "limits" not in cmp.CONDITIONS[r.condition]:
            assert r.metrics["saturated_fraction"] == 0
    assert max(r.metrics["saturated_fraction"] for r in runs if r.condition == "limited") > 0.01


def test_rotating_drift_lag_seen_by_the_study():
    """The study's slowly varying drift leaves the paper's estimator the lag its dynamics predict."""
    [r] = cmp.run_suite([cmp.SUITE["circle"]], ["drift"], ["ideal"], ["geometric"])
    w, g1, g2 = 0.05, 0.5, 0.0625
    expected = w * w * 0.03 / math.hypot(g2 - w * w, w * g1)
    assert r.metrics["final_estimate_error"] == pytest.approx(expected, rel=0.02)


SCENARIO_FILE = """
title = "S-bend from samples, drift"
duration = 40.0
settle_after = 20.0

[reference]
type = "samples"
times = [0.0, 10.0, 20.0, 30.0, 40.0]
positions = [[0.0, 0.0], [2.0, 1.0], [4.0, 0.0], [6.0, -1.0], [8.0, 0.0]]

[disturbance]
type = "drift"
delta = [0.02, 0.01]
rate = 0.1

[initial]
position = [0.0, -0.4]
heading_deg = 120.0
"""


def test_command_on_a_suite_scenario_and_on_one_it_does_not_contain(tmp_path):
    spec = tmp_path / "s_bend.toml"
    spec.write_text(SCENARIO_FILE)
    out = tmp_path / "out"
    proc = run("compare", "--scenario", "circle", "--scenario-file", str(spec), "--disturbance", "slip",
               "--condition", "ideal", "--condition", "real", "--roa", "s_bend", "--roa-conditions", "ideal",
               "--roa-offsets", "lateral,longitudinal", "--controller", "geometric", "--controller", "dfl",
               "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    with open(out / "comparison.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    # circle: 1 disturbance (the one asked for); s_bend: its own drift; 2 conditions, 2 controllers.
    assert len(rows) == 2 * 2 * 2
    assert {r["controller"] for r in rows} == {"geometric", "dfl"}
    assert {(r["scenario"], r["disturbance"]) for r in rows} == {("circle", "slip"), ("s_bend", "drift")}
    # Each printed table cell is the CSV's number, rounded as printed.
    for r in rows:
        value = float(r["rms_position_error"]) * 1e3
        assert cmp._fmt(value) in proc.stdout
    tables = re.findall(r"^\| (circle|s_bend) \| (none|slip|constant|drift) \| (.+) \|$", proc.stdout, flags=re.M)
    assert len(tables) == 4
    md = (out / "comparison.md").read_text()
    for scen, dist, cells in tables:
        assert f"| {scen} | {dist} | {cells} |" in md
    # A path and error figure per (scenario, disturbance, plotted condition), and the maps.
    pngs = sorted(p.name for p in (out / "figures").glob("*.png"))
    assert pngs == ["circle_slip_ideal.png", "circle_slip_real.png", "roa_s_bend_ideal.png",
                    "roa_s_bend_ideal_longitudinal.png", "s_bend_drift_ideal.png", "s_bend_drift_real.png"]
    for p in (out / "figures").glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 20_000
    with open(out / "roa.csv", newline="") as f:
        roa = list(csv.DictReader(f))
    assert len(roa) == 2 * 37 * 21 * 2
    # and the sweeps read back from it are the ones the command tabulated.
    sweeps = cmp.read_roa_csv(out / "roa.csv")
    assert [(s.controller, s.axis) for s in sweeps] == [("geometric", "lateral"), ("dfl", "lateral"),
                                                       ("geometric", "longitudinal"), ("dfl", "longitudinal")]
    assert "\n".join(cmp.roa_table(sweeps)) in (out / "roa.md").read_text()
    assert all(s.final_error.shape == (21, 37) and s.duration == 40.0 for s in sweeps)
    assert {r["scenario"] for r in roa} == {"s_bend"}
    assert {r["axis"] for r in roa} == {"lateral", "longitudinal"}
    # The file's scenario is the file's: its reference, start and disturbance.
    case = cmp.case_from_file(spec)
    assert case.initial_position == (0.0, -0.4) and math.degrees(case.initial_heading) == pytest.approx(120)
    assert np.allclose(case.reference().evaluate(20.0).position, [4.0, 0.0])
    trace = cmp.trace(case, "drift", "ideal", "geometric")
    assert np.linalg.norm(trace.delta, axis=1) == pytest.approx(math.hypot(0.02, 0.01))


@pytest.mark.parametrize("args,needle", [
    (["--scenario", "spiral"], "--scenario: unknown 'spiral'"),
    (["--disturbance", "gust"], "disturbances: unknown 'gust'"),
    (["--condition", "wet"], "conditions: unknown 'wet'"),
    (["--controller", "pid"], "controllers: unknown 'pid'"),
    (["--scenario", "circle", "--roa", "square"], "--roa: 'square' is not among the scenarios run"),
    (["--plot-conditions", "ideal,foggy"], "--plot-conditions: unknown 'foggy'"),
    (["--roa-offsets", "diagonal"], "--roa-offsets: unknown 'diagonal'"),
    (["--threads", "-1"], "--threads must be ≥ 0"),
    (["--scenario-file", "no/such.toml"], "no such scenario file"),
])
def test_bad_options_exit_2_naming_the_option(tmp_path, args, needle):
    proc = run("compare", "--no-plots", "--no-roa", "--out", str(tmp_path), *args)
    assert proc.returncode == 2
    assert needle in proc.stderr


@pytest.mark.parametrize("edit,needle", [
    (lambda s: s.replace("duration = 40.0\n", ""), "missing key 'duration'"),
    (lambda s: s.replace("settle_after = 20.0", "settle_after = 50.0"), "settle_after must be in [0, duration)"),
    (lambda s: s.replace("rate = 0.1", "rate = nan"), "rate"),
    (lambda s: s.replace('title = "S-bend from samples, drift"', "colour = 3"), "unknown key 'colour'"),
    (lambda s: s.replace('type = "samples"', 'type = "spiral"'), "reference.type must be one of"),
    (lambda s: s.replace("heading_deg = 120.0", "heading_deg = 120.0\ndisturbance_prior = [0.1]"),
     "initial.disturbance_prior must be two finite numbers"),
])
def test_bad_scenario_file_is_an_error_naming_the_key(tmp_path, edit, needle):
    spec = tmp_path / "bad.toml"
    spec.write_text(edit(SCENARIO_FILE))
    proc = run("compare", "--scenario-file", str(spec), "--no-plots", "--no-roa", "--out", str(tmp_path / "o"))
    assert proc.returncode == 2
    assert needle in proc.stderr


def test_longitudinal_offsets_start_ahead_and_behind_on_the_track():
    """On a line along x, starts 1 m behind and ahead on the track, with the reference's heading,
    converge, and sooner than a start 1 m to the side, which must turn first."""
    case = cmp.SUITE["heading_+179"]
    [ahead] = cmp.region_of_attraction(case, "ideal", ["geometric"], heading_offsets_deg=[0.0],
                                       position_offsets=[-1.0, 1.0], axis="longitudinal")
    assert ahead.final_error.shape == (2, 1) and ahead.converged.all()
    [side] = cmp.region_of_attraction(case, "ideal", ["geometric"], heading_offsets_deg=[0.0],
                                      position_offsets=[1.0], axis="lateral")
    assert ahead.settling_time.max() < side.settling_time.max()
    with pytest.raises(ValueError, match="axis: unknown 'up'"):
        cmp.region_of_attraction(case, "ideal", ["geometric"], axis="up")


def test_constant_drift_thresholds_shared_with_the_cpp_suite(claims):
    """The GoogleTest Comparison.OnlyThePapersLawRemovesAConstantDrift, on the study's own runs."""
    runs = {r.controller: r.metrics for r in cmp.run_suite([cmp.SUITE["circle"]], ["constant"], ["ideal"])}
    geometric = runs["geometric"]["rms_position_error"]
    assert geometric < claims["comparison.constant_drift_geometric_rms_max"]
    for law in ("kanayama", "samson", "offset_point", "dfl"):
        assert runs[law]["rms_position_error"] > claims["comparison.constant_drift_baseline_ratio_min"] * geometric, law
    assert runs["geometric"]["final_estimate_error"] < 1e-6


def test_a_closed_pipe_loses_nothing(tmp_path):
    """`unicycle compare ... | head -3`: every file written, no traceback, exit 0."""
    proc = subprocess.Popen([sys.executable, "-m", "unicycle", "compare", "--scenario", "circle", "--condition",
                             "ideal", "--controller", "geometric", "--no-plots", "--roa-conditions", "ideal", "--out",
                             str(tmp_path)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.read(10)
    proc.stdout.close()  # the reader goes away
    err = proc.stderr.read().decode()
    assert proc.wait() == 0, err
    assert "Traceback" not in err
    for name in ("comparison.md", "comparison.csv", "roa.md", "roa.csv"):
        assert (tmp_path / name).stat().st_size > 0, name
