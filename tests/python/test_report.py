"""docs/comparison.md against a fresh run: its generated tables hold the numbers the command
prints, and each claim of its prose holds."""

import math
import re
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc
from conftest import estimating, study_row_rms
from unicycle import study as cmp

REPORT = Path(__file__).parents[2] / "docs" / "comparison.md"
#: the classic baselines the paper's law is held against in the report's second section
BASELINES = ("kanayama", "samson", "offset_point", "dfl")
#: that section's field: the paper's law, its variants and the classic baselines (the default
#: controller and the LTV baseline are held against everything in the first section)
PAPER_FIELD = ("geometric", "geometric_forward", "geometric_extended") + BASELINES


def field_wins(R, condition, field=PAPER_FIELD, disturbances=None):
    """Rows (scenario, disturbance) where each law of `field` has the lowest RMS error of the
    field as printed (R: the runs' metrics by (scenario, disturbance, condition, controller))."""
    ds = disturbances or list(cmp.DISTURBANCES)
    out = dict.fromkeys(field, 0)
    for s in cmp.SUITE:
        for d in ds:
            best = cmp._fmt(1e3 * min(rms(R, s, d, condition, law) for law in field))
            for law in field:
                out[law] += cmp._fmt(1e3 * rms(R, s, d, condition, law)) == best
    return out
SMOOTH = ("circle", "figure_eight", "heading_+179", "heading_-179")


@pytest.fixture(scope="module")
def command(study_command):
    return study_command


@pytest.fixture(scope="module")
def runs(command):
    return command["runs"]


def _metrics_by_row(runs):
    return {(r.scenario, r.disturbance, r.condition, r.controller): r.metrics for r in runs}


@pytest.fixture(scope="module")
def R(runs):
    return _metrics_by_row(runs)


@pytest.fixture(scope="module")
def equal_runs(command):
    return command["equal_runs"]


@pytest.fixture(scope="module")
def E(equal_runs):
    return _metrics_by_row(equal_runs)


@pytest.fixture(scope="module")
def sweeps(command):
    return {(s.scenario, s.condition, s.controller): s for s in command["sweeps"]}


#: the default controller's measured claims (the report's first section)
DEFAULT_SQUARE_IDEAL = "4.34"
DEFAULT_MISSES = set()
DEFAULT_WINS = {"ideal": 41, "limited": 36, "noisy": 30, "delayed": 41, "real": 40}
DEFAULT_JITTER = "0.0048"


def rms(R, s, d, c, law):
    return R[(s, d, c, law)]["rms_position_error"]


def best_law(R, s, d, c, laws=None):
    """The lowest RMS error of every controller of the study (or of `laws`) in one row."""
    return min(rms(R, s, d, c, law) for law in (laws or cmp.CONTROLLERS))


def default_wins(R, s, d, c, laws, mine=None):
    """Whether the default's RMS error in one row (or `mine` in its place) is the lowest of it
    and those of `laws`, as printed (a tie at the printed digits wins)."""
    mine = rms(R, s, d, c, "default") if mine is None else mine
    return cmp._fmt(1e3 * mine) == cmp._fmt(1e3 * min(mine, best_law(R, s, d, c, laws)))


def best_baseline(R, s, d, c, metric="rms_position_error"):
    return min(R[(s, d, c, b)][metric] for b in BASELINES)


def printed(x: float, text: str) -> bool:
    """x, printed with the digits of `text`, reads `text` (3 significant digits, as the tables)."""
    return cmp._fmt(x) == text


def _tokens(block: str):
    return re.findall(r"\*\*[^*|]+\*\*|[^|\s][^|]*?(?=\s*\||\s*$)", block, flags=re.M)


def _number(token: str):
    try:
        return float(token.strip("*`., "))
    except ValueError:
        return None


def test_generated_tables_hold_the_numbers_of_a_fresh_run(runs, sweeps, equal_runs):
    fresh = cmp.report_blocks(runs, list(sweeps.values()), equal_runs)
    text = REPORT.read_text()
    found = re.findall(r"<!-- BEGIN (\S+) -->\n(.*?)\n<!-- END \1 -->", text, flags=re.S)
    # those two: test_wpilib_tests and test_falling_behind
    assert {name for name, _ in found} == set(fresh) | {"wpilib", "falling_behind"}
    for name, block in found:
        if name in ("wpilib", "falling_behind") or block == fresh[name]:
            continue
        # Otherwise every cell must agree to the printed precision (a last-digit rounding flip).
        mine, theirs = block.splitlines(), fresh[name].splitlines()
        assert len(mine) == len(theirs), name
        for a, b in zip(mine, theirs):
            ta, tb = _tokens(a), _tokens(b)
            assert len(ta) == len(tb), (name, a, b)
            for x, y in zip(ta, tb):
                if x == y:
                    continue
                nx, ny = _number(x), _number(y)
                assert nx is not None and ny is not None, (name, x, y)
                digits = re.sub(r"[^0-9.e+-]", "", x.strip("*"))
                unit = 10 ** (math.floor(math.log10(abs(nx))) - 2) if nx else 1e-12
                assert abs(nx - ny) <= unit * 1.01 or "e" in digits and abs(nx - ny) <= abs(nx) * 0.01, (name, x, y)


def test_every_figure_of_the_report_exists():
    for path in re.findall(r"\]\((figures/comparison/[^)]+)\)", REPORT.read_text()):
        png = REPORT.parent / path
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path


def test_constant_drift_claims(R):
    rows = [(s, c) for s in cmp.SUITE for c in cmp.CONDITIONS]
    assert len(rows) == 45
    for s, c in rows:
        assert rms(R, s, "constant", c, "geometric") < best_baseline(R, s, "constant", c), (s, c)
    ratios = [best_baseline(R, s, "constant", c) / rms(R, s, "constant", c, "geometric")
              for s in SMOOTH for c in cmp.CONDITIONS]
    assert f"{min(ratios):.1f}" == "21.8" and f"{max(ratios):.0f}" == "261"
    assert printed(1e3 * rms(R, "circle", "constant", "ideal", "geometric"), "0.29")
    assert printed(1e3 * rms(R, "circle", "constant", "ideal", "kanayama"), "52.5")


def test_slowly_varying_drift_claims(R):
    won = sum(rms(R, s, "drift", c, "geometric") < best_baseline(R, s, "drift", c)
              for s in cmp.SUITE for c in cmp.CONDITIONS)
    assert won == 41
    assert min(best_baseline(R, s, "drift", c) / rms(R, s, "drift", c, "geometric")
               for s in SMOOTH for c in cmp.CONDITIONS) >= 10
    w, g1, g2, d0 = 0.05, 0.5, 0.0625, 0.03
    predicted = w * w * d0 / math.hypot(g2 - w * w, w * g1)
    assert f"{1e3 * predicted:.3f}" == "1.154"
    assert f"{1e3 * R[('circle', 'drift', 'ideal', 'geometric')]['final_estimate_error']:.3f}" == "1.154"


def test_paper_slip_claims(R):
    won = sum(rms(R, s, "slip", c, "geometric") < best_baseline(R, s, "slip", c)
              for s in cmp.SUITE for c in cmp.CONDITIONS)
    assert won == 35
    ratios = [best_baseline(R, s, "slip", c) / rms(R, s, "slip", c, "geometric") for s in SMOOTH for c in cmp.CONDITIONS]
    assert f"{min(ratios):.1f}" == "2.1" and f"{max(ratios):.0f}" == "19"
    assert f"{1e3 * R[('circle', 'slip', 'ideal', 'geometric')]['final_estimate_error']:.1f}" == "11.7"
    assert printed(1e3 * rms(R, "circle", "slip", "ideal", "geometric"), "19.3")
    assert printed(1e3 * rms(R, "circle", "slip", "ideal", "kanayama"), "46.2")


def test_extended_estimate_claims(R):
    """The report's first paragraph: the rows of the disturbances beyond the paper's model."""
    pairs = {("circle", "slip"): ("0.000245", "19.3"), ("circle", "wheel_radius"): ("0.0035", "33"),
             ("circle", "servo"): ("0.0221", "8.65"), ("figure_eight", "slip"): ("0.00244", "20.8")}
    for (s, d), (ext, paper) in pairs.items():
        assert printed(1e3 * rms(R, s, d, "ideal", "geometric_extended"), ext), (s, d)
        assert printed(1e3 * rms(R, s, d, "ideal", "geometric"), paper), (s, d)
    for d in ("slip", "wheel_radius", "servo"):
        assert rms(R, "circle", d, "real", "geometric_extended") < 1e-3, d
    assert printed(1e3 * rms(R, "figure_eight", "none", "ideal", "geometric"), "0.253")
    disturbed = [d for d in cmp.DISTURBANCES if d != "none"]
    for c, count in (("ideal", 29), ("real", 23)):
        won = field_wins(R, c, disturbances=disturbed)["geometric_extended"]
        assert (won, len(cmp.SUITE) * len(disturbed)) == (count, 45), c
    assert printed(1e3 * rms(R, "square", "wheel_radius", "ideal", "geometric_extended"), "92.9")
    # The settled error with a 3 % larger wheel, square and circle, `ideal`: the error once the
    # run has settled (its last sample) is below 0.5 mm with the extended estimates, where the
    # paper's estimator keeps millimetres.
    final = {(s, law): 1e3 * R[(s, "wheel_radius", "ideal", law)]["final_position_error"]
             for s in ("square", "circle") for law in ("geometric_extended", "default", "geometric")}
    for s in ("square", "circle"):
        assert max(final[(s, "geometric_extended")], final[(s, "default")]) < 0.5, s
    assert [cmp._fmt(final[k]) for k in (("square", "geometric_extended"), ("circle", "geometric_extended"),
                                         ("square", "geometric"), ("circle", "geometric"))] == \
        ["0.0666", "0.000232", "6.2", "33"]
    assert printed(1e3 * rms(R, "square", "wheel_radius", "ideal", "dfl"), "18.1")
    # back and forth slows through rest to reverse: reversed without a turn at the stop
    assert printed(1e3 * rms(R, "back_and_forth", "none", "ideal", "default"), "0.00211")
    assert printed(1e3 * rms(R, "back_and_forth", "none", "ideal", "dfl"), "0.666")
    # Against a drift, each pass through rest is followed in the direction the robot faces
    # (nextTravel): back and forth with the constant drift, the lowest of every law.
    prose = " ".join(REPORT.read_text().split())
    for c, shown in (("ideal", "1.25"), ("real", "43")):
        assert printed(1e3 * rms(R, "back_and_forth", "constant", c, "default"), shown), c
        assert f"`{c}`: {shown} mm" in prose, c
        assert rms(R, "back_and_forth", "constant", c, "default") == best_law(R, "back_and_forth", "constant", c), c
    assert printed(1e3 * rms(R, "circle", "constant", "real", "geometric_extended"), "1.03")
    assert printed(1e3 * rms(R, "circle", "constant", "real", "geometric"), "0.878")


def test_starting_backwards_claims(R):
    settle = {law: cmp.shown_value(cmp.Run("heading_+179", "none", "ideal", law,
                                           R[("heading_+179", "none", "ideal", law)]), "settling_time")
              for law in cmp.CONTROLLERS}
    assert settle["geometric"] == 0
    assert [cmp._fmt(settle[k]) for k in ("samson", "kanayama", "dfl")] == ["10.7", "15.5", "5.01"]
    # It backs along the line; the forward-only mode never reverses.
    assert R[("heading_+179", "slip", "ideal", "geometric")]["min_speed"] < -0.25
    assert R[("heading_+179", "slip", "ideal", "geometric_forward")]["min_speed"] >= 0


def test_region_of_attraction_claims(sweeps):
    assert len(sweeps) == 4 * len(cmp.CONTROLLERS)
    for s in sweeps.values():
        assert s.converged.size == 777 and s.converged.all(), (s.scenario, s.condition, s.controller)
    median = {k[2]: s.settling_percentile(50) for k, s in sweeps.items() if k[:2] == ("circle", "ideal")}
    assert [cmp._fmt(median[k]) for k in ("geometric", "kanayama", "samson", "dfl", "geometric_forward")] == \
        ["7.4", "11.1", "11.9", "5.92", "8.96"]
    assert median["geometric"] < min(median["kanayama"], median["samson"])
    assert median["dfl"] < median["geometric"]


def test_half_turn_symmetry_of_the_papers_law():
    """θ0 and θ0 + π give the same closed-loop path (v changes sign, v R e1 does not), under a
    disturbance that does not depend on the heading (the paper's slip, |v| R e2, does)."""
    case = cmp.SUITE["circle"]
    config = cmp.run_config(case, uc.Disturbance.constant([0.03, -0.02]), "limited", cmp.CONTROLLERS["geometric"])
    heads = np.radians([-170.0, -100.0, -35.0, 20.0, 80.0, 150.0])
    starts = np.array([[1.0, -0.3], [2.0, 0.5], [0.0, -1.0], [1.5, 0.0], [-0.5, 0.2], [1.2, 1.2]])
    out = uc.batch_simulate(config, case.reference(), initial_positions=np.vstack([starts, starts]),
                            initial_headings=np.concatenate([heads, heads + np.pi]), record_every=10)
    np.testing.assert_allclose(out["X"][:6], out["X"][6:], atol=1e-9)
    assert np.all(np.abs(out["X"][:6] - out["X"][6:]).max(axis=(1, 2)) < 1e-9)


def test_corners_reversals_and_stops_claims(R):
    for s in ("square", "back_and_forth", "stop_and_go"):
        for c in cmp.CONDITIONS:
            lower = rms(R, s, "none", c, "dfl") < rms(R, s, "none", c, "geometric")
            assert lower == ((s, c) != ("stop_and_go", "limited")), (s, c)
    assert (cmp._fmt(1e3 * rms(R, "stop_and_go", "none", "limited", "geometric")),
            cmp._fmt(1e3 * rms(R, "stop_and_go", "none", "limited", "dfl"))) == ("9.18", "10.7")
    for s in ("square", "back_and_forth"):
        for c in cmp.CONDITIONS:
            assert rms(R, s, "slip", c, "dfl") < rms(R, s, "slip", c, "geometric"), (s, c)
    pairs = {"square": ("231", "18.3"), "back_and_forth": ("19.4", "0.666"), "stop_and_go": ("9.64", "0.598")}
    for s, (geo, dfl) in pairs.items():
        assert printed(1e3 * rms(R, s, "none", "ideal", "geometric"), geo)
        assert printed(1e3 * rms(R, s, "none", "ideal", "dfl"), dfl)
    assert printed(1e3 * rms(R, "square", "none", "ideal", "geometric_forward"), "53.2")
    trace = cmp.trace(cmp.SUITE["square"], "none", "ideal", "geometric")
    error = np.linalg.norm(trace.error, axis=1)
    assert f"{error[trace.t >= 20].max():.2f}" == "0.80"
    assert trace.v[(trace.t > 30) & (trace.t < 35)].max() < 0  # it reverses at the first corner


def test_noise_claims(R):
    def jitter(law):
        r = cmp.trace(cmp.SUITE["circle"], "none", "noisy", law).r
        return math.sqrt(np.mean(np.diff(r) ** 2))

    assert [f"{jitter(k):.3f}" for k in ("geometric", "samson", "kanayama", "dfl")] == ["0.030", "0.010", "0.012", "0.037"]
    assert f"{jitter('offset_point'):.2f}" == "0.05"

    def saturated(law):
        v = [R[(s, d, "real", law)]["saturated_fraction"] * 100 for s in cmp.SUITE for d in cmp.DISTURBANCES]
        return min(v), max(v)

    assert [f"{x:.0f}" for x in saturated("geometric")] == ["43", "82"]
    assert f"{saturated('samson')[1]:.1f}" == "10.5"
    assert [f"{x:.0f}" for x in saturated("kanayama")] == ["14", "43"]
    for s in cmp.SUITE:
        lower = best_baseline(R, s, "none", "noisy") < rms(R, s, "none", "noisy", "geometric")
        assert lower == (s != "parabola"), s


def test_forward_only_and_smooth_claims(R):
    assert f"{rms(R, 'parabola', 'slip', 'ideal', 'geometric_forward') / rms(R, 'parabola', 'slip', 'ideal', 'geometric'):.1f}" == "30.6"
    assert f"{rms(R, 'back_and_forth', 'none', 'ideal', 'geometric_forward') / rms(R, 'back_and_forth', 'none', 'ideal', 'geometric'):.2f}" == "6.97"
    assert printed(1e3 * rms(R, "circle", "none", "ideal", "geometric"), "2.61e-05")
    assert printed(1e3 * rms(R, "circle", "none", "ideal", "dfl"), "2.4e-10")
    offset = [m["rms_position_error"] for k, m in R.items() if k[3] == "offset_point"]
    assert f"{1e3 * min(offset):.0f}" == "173" and f"{1e3 * max(offset):.0f}" == "228"


def test_rows_won_and_figure_captions(runs, R):
    ideal, real = field_wins(R, "ideal"), field_wins(R, "real")
    assert (ideal["geometric_extended"], real["geometric_extended"]) == (32, 25)
    assert (ideal["geometric"], real["geometric"]) == (8, 12)
    assert (ideal["dfl"], real["dfl"]) == (14, 14)
    assert (ideal["geometric_forward"], real["geometric_forward"]) == (5, 5)
    assert (ideal["kanayama"], real["kanayama"]) == (0, 2)
    assert ideal["samson"] == real["samson"] == ideal["offset_point"] == real["offset_point"] == 0
    # Figure-eight, constant drift, real: the paper's law ends near 1 mm, every baseline at 4 cm or more.
    final = {k[3]: m["final_position_error"] for k, m in R.items() if k[:3] == ("figure_eight", "constant", "real")}
    assert final["geometric"] < 2e-3 and min(final[b] for b in BASELINES) > 0.04
    # Stop and go, slip, real.
    shown = {"default": "1.63", "geometric_extended": "10.1", "geometric": "20.6", "dfl": "35"}
    for law, value in shown.items():
        assert printed(1e3 * rms(R, "stop_and_go", "slip", "real", law), value), law
    prose = " ".join(REPORT.read_text().split())
    assert ("the default 1.63 mm, the paper's law with the extended estimates 10.1 mm, the paper's law 20.6 mm, "
            "the dynamic linearisation 35 mm") in prose


def test_smooth_references_without_disturbance_claims(R):
    rows = [(s, c) for s in SMOOTH for c in cmp.CONDITIONS]
    assert len(rows) == 20
    for s, c in rows:
        for law in cmp.CONTROLLERS:
            if law not in ("offset_point", "ltv"):
                assert rms(R, s, "none", c, law) < 2e-3, (s, c, law)
    assert max(rms(R, s, "none", c, "ltv") for s, c in rows) == rms(R, "figure_eight", "none", "real", "ltv")
    assert printed(1e3 * rms(R, "figure_eight", "none", "real", "ltv"), "2.15")
    assert sum(best_baseline(R, s, "none", c) < rms(R, s, "none", c, "geometric") for s, c in rows) == 18


def test_every_table_of_the_report_is_in_what_the_command_writes(command):
    """`unicycle compare` itself (not the library behind it) writes each of the report's tables."""
    blocks = re.findall(r"<!-- BEGIN (\S+) -->\n(.*?)\n<!-- END \1 -->", REPORT.read_text(), flags=re.S)
    for name, block in blocks:
        if name in ("wpilib", "falling_behind"):  # not the study's command: tests of their own
            continue
        written = command["roa_markdown" if name == "roa" else "equal_markdown" if name.startswith("equal:")
                          else "markdown"]
        assert block in written, name
        if name.startswith("rms:"):
            assert block.split("\n\nRows won")[0] in command["stdout"], name  # and prints the RMS tables


def test_default_controller_claims(R):
    """The report's first section: the Controller as a user gets it (``default``)."""
    laws = list(cmp.CONTROLLERS)
    # It never drives backwards on the square, the circle, the figure-eight or stop and go, with
    # or without a disturbance, under every condition: at a stop it holds its position both ways
    # along its heading, backing no faster than stop_speed; wherever the reference moves, v ≥ 0.
    stop_speed = uc.ControllerConfig().stop_speed
    for s in ("square", "circle", "figure_eight", "stop_and_go"):
        for d in cmp.DISTURBANCES:
            for c in cmp.CONDITIONS:
                assert R[(s, d, c, "default")]["min_speed"] >= -stop_speed, (s, d, c)
    # (Under `real` the delayed, rate-limited command carries a stop's backing a few periods into
    # the move; without them, v ≥ 0 from the first sample the reference moves.)
    case = cmp.SUITE["stop_and_go"]
    run, reference = cmp.trace(case, "none", "noisy", "default"), case.reference()
    moving = np.array([np.linalg.norm(reference.evaluate(t).velocity) >= stop_speed for t in run.t])
    assert run.v[moving].min() >= 0 and run.v[~moving].min() < 0
    # The square without disturbance: within 1.5× of the best law in every condition.
    for c in cmp.CONDITIONS:
        assert rms(R, "square", "none", c, "default") <= 1.5 * best_law(R, "square", "none", c), c
    assert printed(1e3 * rms(R, "square", "none", "ideal", "default"), DEFAULT_SQUARE_IDEAL)
    # Every other row without disturbance within 2× of the best or below 0.1 mm, but these.
    misses = set()
    for s in cmp.SUITE:
        for c in cmp.CONDITIONS:
            mine, best = rms(R, s, "none", c, "default"), best_law(R, s, "none", c)
            if s != "square" and not (mine <= 2 * best or mine < 1e-4):
                misses.add((s, c))
    assert misses == DEFAULT_MISSES
    # Rows with a disturbance where it has the lowest error (ties at the printed precision).
    disturbed = [d for d in cmp.DISTURBANCES if d != "none"]
    for c, count in DEFAULT_WINS.items():
        assert field_wins(R, c, laws, disturbed)["default"] == count, c


def test_default_yaw_rate_under_noise_claims():
    """Once settled (the circle's window, from 30 s) and over the transient (the first 5 s)."""
    case = cmp.SUITE["circle"]

    def jitter(law, settled=True):
        run = cmp.trace(case, "none", "noisy", law)
        change, t = np.diff(run.r), run.t[1:]
        return math.sqrt(np.mean(change[t >= case.settle_after if settled else t < 5] ** 2))

    mine = jitter("default")
    assert mine <= min(jitter(b) for b in BASELINES + ("ltv",))
    assert f"{mine:.4f}" == DEFAULT_JITTER
    # the report's prose says the same figure
    prose = " ".join(REPORT.read_text().split())
    assert f"once settled its r changes by {DEFAULT_JITTER} rad/s RMS" in prose
    assert [f"{jitter(k):.4f}" for k in ("samson", "kanayama")] == ["0.0104", "0.0122"]
    assert f"{jitter('ltv'):.3f}" == "0.124" and f"{jitter('geometric'):.3f}" == "0.031"
    # the transient's gains pass the noise through five times over while they run
    assert f"{jitter('default', settled=False):.3f}" == "0.187"
    assert "over its first 5 s, while the transient's gains run, by 0.187" in prose


def test_ltv_claims(R):
    k = uc.LtvUnicycleTracker(period=cmp.PERIOD).gain(0.3)
    assert (f"{k[0, 0]:.1f}", f"{k[1, 1]:.1f}") == ("14.8", "15.7")
    # No integral action: on the smooth references a constant drift stays in its error.
    for s in SMOOTH:
        assert rms(R, s, "constant", "ideal", "ltv") > 10 * rms(R, s, "constant", "ideal", "default"), s
    for s in ("heading_+179", "heading_-179"):
        assert rms(R, s, "none", "ideal", "ltv") == best_law(R, s, "none", "ideal"), s
    # the square: the LTV controller the best baseline, the default below it
    assert rms(R, "square", "none", "ideal", "default") == best_law(R, "square", "none", "ideal")
    assert rms(R, "square", "none", "ideal", "ltv") == min(rms(R, "square", "none", "ideal", law)
                                                          for law in cmp.CONTROLLERS if law != "default")


def test_equal_bandwidth_claims(E):
    """The report's equal-bandwidth section."""
    laws = list(cmp.CONTROLLERS)
    disturbed = [d for d in cmp.DISTURBANCES if d != "none"]

    def e(s, d, c, law):
        return E[(s, d, c, law)]["rms_position_error"]

    for c, expected in (("ideal", {"default": 29, "geometric_extended": 16, "geometric": 3, "geometric_forward": 2,
                                   "dfl": 2, "ltv": 0}),
                        ("real", {"default": 37, "geometric_extended": 4, "geometric": 2, "dfl": 2, "ltv": 0})):
        won = field_wins(E, c, laws, disturbed)
        assert {k: won[k] for k in expected} == expected, c
        assert max(won, key=won.get) == next(iter(expected)), c
    assert printed(1e3 * e("circle", "constant", "ideal", "default"), "0.00093")
    assert printed(1e3 * e("circle", "constant", "ideal", "geometric_extended"), "0.000912")
    for d, shown in (("constant", "1.22"), ("drift", "1.87")):
        assert printed(1e3 * e("back_and_forth", d, "ideal", "default"), shown), d
        assert e("back_and_forth", d, "ideal", "default") == best_law(E, "back_and_forth", d, "ideal"), d
    # against the baselines and LTV alone: the servo pair on the ±179° lines, to the dynamic linearisation
    outside = BASELINES + ("ltv",)
    for c, shown in (("ideal", ("1.49e-06", "0.00125")), ("real", ("0.523", "1.04"))):
        lost = [(s, d) for s in cmp.SUITE for d in disturbed if not default_wins(E, s, d, c, outside)]
        assert lost == [("heading_+179", "servo"), ("heading_-179", "servo")], c
        assert (cmp._fmt(1e3 * e("heading_+179", "servo", c, "dfl")),
                cmp._fmt(1e3 * e("heading_+179", "servo", c, "default"))) == shown, c
    assert (cmp._fmt(1e3 * e("square", "drift", "ideal", "default")),
            cmp._fmt(1e3 * e("square", "drift", "ideal", "geometric"))) == ("4.76", "5.31")
    square = {law: cmp._fmt(1e3 * e("square", "none", "ideal", law)) for law in laws}
    assert [square[k] for k in ("default", "geometric_forward", "geometric_extended", "dfl", "ltv", "kanayama",
                                "geometric")] == ["4.34", "7.58", "14.4", "18.3", "27.1", "46.1", "59.5"]
    # the LTV controller with a stiffer lateral loop (heading tolerance 1 rad, yaw effort 2ω): 3.5 rad/s
    def stiffer(config):
        state = list(config.__getstate__())
        state[18][2], state[19][1] = 1.0, 2.0
        stiff = uc.ControllerConfig.__new__(uc.ControllerConfig)
        stiff.__setstate__(tuple(state))
        return stiff

    assert cmp._fmt(1e3 * study_row_rms("square", "none", "ideal", "ltv", stiffer, cmp.EQUAL_BANDWIDTH)) == "5.56"
    real = {law: e("square", "none", "real", law) for law in laws}
    assert min(real, key=real.get) == "default" and printed(1e3 * real["default"], "32.1")
    # the square's rows with a disturbance: all five to the default; the filter's band lags no
    # more than the unfiltered default does (and, on the parabola with the constant drift, less)
    square_rows = [best_law(E, "square", d, "ideal") for d in disturbed]
    assert sum(v == e("square", d, "ideal", "default") for v, d in zip(square_rows, disturbed)) == 5
    assert (cmp._fmt(1e3 * e("square", "slip", "ideal", "geometric_forward")),
            cmp._fmt(1e3 * e("square", "slip", "ideal", "default"))) == ("7.23", "4.38")

    def default_with(scenario, disturbance, **fields):
        def adjust(config):
            for name, value in fields.items():
                setattr(config, name, value)
        return cmp._fmt(1e3 * study_row_rms(scenario, disturbance, "ideal", "default", adjust, cmp.EQUAL_BANDWIDTH))

    assert default_with("square", "slip", yaw_rate_filter_time=0.0) == "4.59"
    assert default_with("square", "slip", yaw_rate_filter_band=math.inf) == "4.76"
    assert (cmp._fmt(1e3 * e("parabola", "constant", "ideal", "default")),
            cmp._fmt(1e3 * e("parabola", "constant", "ideal", "geometric_extended"))) == ("1.4", "1.66")
    assert default_with("parabola", "constant", yaw_rate_filter_time=0.0) == "1.66"
    assert default_with("parabola", "constant", yaw_rate_filter_band=math.inf) == "1.74"
    # At ω = 1 the default's tracker gains are its own.
    config = uc.ControllerConfig().with_bandwidth(**cmp.EQUAL_BANDWIDTH)
    assert config.tracker.kr == uc.TrackerGains.robot().kr and (config.tracker.kp == uc.TrackerGains.robot().kp).all()


def test_square_path_claims(R):
    """The report's "Corners once the reference is feasible": the paper's square against the
    same square as a path turned and timed by the generator."""
    none = {law: (cmp._fmt(1e3 * rms(R, "square", "none", "ideal", law)),
                  cmp._fmt(1e3 * rms(R, "square_path", "none", "ideal", law))) for law in cmp.CONTROLLERS}
    assert none["geometric"] == ("231", "0.107") and none["default"] == ("4.34", "0.000859")
    assert none["dfl"] == ("18.3", "0.143") and none["ltv"] == ("10.4", "0.03")
    assert none["kanayama"] == ("148", "3.68") and none["samson"] == ("185", "3.19")
    assert none["offset_point"][1] == "200"
    for law in cmp.CONTROLLERS:  # every law's error falls, but the offset point's
        if law != "offset_point":
            assert rms(R, "square_path", "none", "ideal", law) < rms(R, "square", "none", "ideal", law) / 10, law
    # no reversal on the feasible square: the paper's law's lowest v is a last correction at the stop
    assert R[("square", "none", "ideal", "geometric")]["min_speed"] < -0.4
    assert -1e-3 < R[("square_path", "none", "ideal", "geometric")]["min_speed"] <= 0
    assert -1e-3 < R[("square_path", "none", "ideal", "default")]["min_speed"] <= 0  # the stop's hold
    slip = {law: cmp._fmt(1e3 * rms(R, "square_path", "slip", "ideal", law)) for law in cmp.CONTROLLERS}
    assert [slip[k] for k in ("default", "geometric_extended", "geometric", "ltv", "dfl", "kanayama", "samson")] == \
        ["0.0106", "0.042", "6.77", "14.7", "26.6", "47.5", "95.6"]


def test_the_lag_estimate_loses_no_row_the_default_won_without_it(R):
    """docs/disturbances.md, the wheels' lag: with the lag learned (EstimatorModel.robot()) the
    default wins every disturbed row it wins without it (EstimatorModel.extended()), in every
    condition, and more of them."""
    others = [law for law in cmp.CONTROLLERS if law != "default"]
    disturbed = [d for d in cmp.DISTURBANCES if d != "none"]

    without = estimating(yaw_lag=False, actuator_lag=False)

    for c in cmp.CONDITIONS:
        won = {(s, d) for s in cmp.SUITE for d in disturbed if default_wins(R, s, d, c, others)}
        won_without = {(s, d) for s in cmp.SUITE for d in disturbed
                       if default_wins(R, s, d, c, others, study_row_rms(s, d, c, "default", without))}
        assert won_without < won, (c, won_without - won)


#: the servo rows the default does not win: the ±179° lines (the integrator-free LTV controller
#: at rounding under `ideal`, `limited` and `delayed`; the dynamic linearisation under noise),
#: the circle and the parabola under `noisy`, and the paper's square where the rate limits set
#: the corner
SERVO_ROWS_LOST = {(s, c) for s in ("heading_+179", "heading_-179") for c in cmp.CONDITIONS} | {
    ("circle", "noisy"), ("parabola", "noisy"), ("square", "limited"), ("square", "real")}


def test_every_servo_row_the_default_loses_it_loses_without_the_servo(R):
    """docs/comparison.md, Disturbances: the default wins every servo row but those of
    SERVO_ROWS_LOST, and each of those it loses with no disturbance at all, to a law without an
    estimate's transient (`ideal`, `limited`, `delayed`) or with less of the position's noise in
    its command (`noisy`, `real`)."""
    others = [law for law in cmp.CONTROLLERS if law != "default"]

    def lost(s, d, c):
        return not default_wins(R, s, d, c, others)

    assert {(s, c) for s in cmp.SUITE for c in cmp.CONDITIONS if lost(s, "servo", c)} == SERVO_ROWS_LOST
    for s, c in SERVO_ROWS_LOST - {("square", "limited"), ("square", "real")}:
        assert lost(s, "none", c), (s, c)
    line = ("heading_+179", "none")
    assert [cmp._fmt(1e3 * rms(R, *line, "ideal", law)) for law in ("default", "ltv")] == ["2.1e-08", "2.93e-12"]
    assert [cmp._fmt(1e3 * rms(R, *line, "noisy", law)) for law in ("default", "dfl")] == ["0.747", "0.467"]
    # docs/real-robots.md, the disturbance estimate under noise: the servo pair on the line, `real`
    assert [cmp._fmt(1e3 * rms(R, "heading_+179", "servo", "real", law)) for law in ("default", "dfl")] == [
        "0.812", "0.523"]


def test_default_summary_numbers(R):
    """The numbers of the report's "What a user gets without choosing" that no other test holds."""
    for c in ("ideal", "limited", "noisy", "delayed"):
        assert rms(R, "square", "none", c, "default") == best_law(R, "square", "none", c), c
    assert (cmp._fmt(1e3 * rms(R, "square", "none", "real", "default")),
            cmp._fmt(1e3 * rms(R, "square", "none", "real", "ltv"))) == ("32.3", "32.1")
    assert best_law(R, "square", "none", "real") == rms(R, "square", "none", "real", "ltv")
    assert printed(1e3 * rms(R, "square_path", "drift", "ideal", "default"), "3.27")
    # the rows with a disturbance the default does not win, and who wins them
    disturbed = [d for d in cmp.DISTURBANCES if d != "none"]
    lost = {c: {(s, d): min(cmp.CONTROLLERS, key=lambda law: rms(R, s, d, c, law)) for s in cmp.SUITE for d in disturbed
                if cmp._fmt(1e3 * rms(R, s, d, c, "default")) != cmp._fmt(1e3 * best_law(R, s, d, c))}
            for c in ("ideal", "real")}
    assert lost["ideal"] == {("heading_+179", "servo"): "ltv",
                             ("heading_-179", "servo"): "ltv", ("heading_+179", "wheel_radius"): "geometric_extended",
                             ("heading_-179", "wheel_radius"): "geometric_extended"}
    assert lost["real"] == {("square", "slip"): "ltv", ("square", "wheel_radius"): "ltv", ("square", "servo"): "ltv",
                            ("heading_+179", "servo"): "dfl", ("heading_-179", "servo"): "dfl"}
    assert (cmp._fmt(1e3 * rms(R, "circle", "slip", "noisy", "geometric_extended")),
            cmp._fmt(1e3 * rms(R, "circle", "slip", "noisy", "default"))) == ("0.791", "0.849")
    for c, shown in (("ideal", "17.6"), ("real", "88.7")):
        assert printed(1e3 * rms(R, "back_and_forth", "constant", c, "geometric"), shown), c
    assert [cmp._fmt(1e3 * rms(R, "figure_eight", "none", "ideal", law)) for law in ("default", "ltv")] == \
        ["0.00151", "0.0313"]
    assert printed(1e3 * rms(R, "stop_and_go", "none", "ideal", "default"), "0.00228")
    assert rms(R, "stop_and_go", "none", "ideal", "default") == best_law(R, "stop_and_go", "none", "ideal")
    circle = {(c, law): cmp._fmt(1e3 * rms(R, "circle", "none", c, law))
              for c in ("noisy", "real") for law in ("default", "dfl", "kanayama")}
    assert (circle[("noisy", "default")], circle[("real", "default")]) == ("0.85", "0.871")
    assert (circle[("noisy", "dfl")], circle[("real", "kanayama")]) == ("0.426", "0.53")
    # the prose counts the rows each law of the paper's field wins as the runs do
    ideal, real = field_wins(R, "ideal"), field_wins(R, "real")
    prose = " ".join(REPORT.read_text().split())
    assert (f"the extended estimate {ideal['geometric_extended']} of 54 in `ideal`, {real['geometric_extended']} "
            f"of 54 in `real`; the dynamic linearisation {ideal['dfl']} and {real['dfl']}; the paper's law "
            f"{ideal['geometric']} and {real['geometric']}; the forward-only mode {ideal['geometric_forward']} and "
            f"{real['geometric_forward']}; Kanayama {ideal['kanayama']} and {real['kanayama']}") in prose


def test_equal_bandwidth_prose_numbers(E):
    """The numbers of the report's equal-bandwidth section that no other test holds."""
    def e(s, d, law):
        return cmp._fmt(1e3 * E[(s, d, "ideal", law)]["rms_position_error"])

    assert (e("stop_and_go", "slip", "default"), e("stop_and_go", "slip", "geometric_extended")) == ("0.0407", "0.19")
    assert (e("parabola", "slip", "default"), e("parabola", "slip", "geometric")) == ("0.61", "0.58")
    assert (e("back_and_forth", "constant", "geometric"), e("back_and_forth", "drift", "geometric")) == ("1.47", "2.34")
