"""The command line end to end: files written, printed figures equal to the arrays."""

import json
import re
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc
from command_line import run_cli
from unicycle.cli import main

run = run_cli


def test_reproduce_square_writes_figures_and_summary(tmp_path):
    proc = run("reproduce", "square", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    for kind in ("tracking_error", "attitude_error", "controls", "path", "disturbance"):
        png = tmp_path / f"square_{kind}.png"
        assert png.stat().st_size > 10_000
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    printed = dict(re.findall(r"^\s+(\w+)\s+([-+0-9.e]+)$", proc.stdout, flags=re.M))
    saved = json.loads((tmp_path / "summary.json").read_text())["square"]
    result = uc.SimulationResult.from_npz(tmp_path / "square.npz")
    recomputed = uc.paper_square.summary(result)
    assert set(printed) == set(recomputed)
    for key, value in recomputed.items():
        assert float(printed[key]) == pytest.approx(value, rel=1e-6), key
        assert saved[key] == value
    # The CSV holds the same series as the NPZ.
    table = np.loadtxt(tmp_path / "square.csv", delimiter=",", skiprows=1)
    np.testing.assert_array_equal(table[:, 0], result.t)
    np.testing.assert_array_equal(table[:, 6:8], result.error)
    assert (tmp_path / "square.csv").read_text().splitlines()[0] == ",".join(uc.SimulationResult.COLUMNS)


def test_console_script_and_module_agree(tmp_path):
    assert main(["reproduce", "parabola", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "parabola_path.png").exists()


SCENARIO = """
duration = 20.0
step = 0.01
[reference]
type = "circle"
center = [0.0, 0.0]
radius = 1.0
angular_rate = 0.25
[gains]
kp = 0.9
kr = 2.0
[disturbance]
type = "constant"
delta = [0.05, -0.02]
[initial]
position = [1.3, 0.2]
heading_deg = 45
"""


def test_simulate_a_user_scenario(tmp_path):
    path = tmp_path / "circle.toml"
    path.write_text(SCENARIO)
    proc = run("simulate", str(path), "--out", str(tmp_path / "out"))
    assert proc.returncode == 0, proc.stderr
    result = uc.SimulationResult.from_npz(tmp_path / "out" / "circle.npz")
    assert result.t[-1] == pytest.approx(20.0)
    final = float(re.search(r"final tracking error\s+([-+0-9.e]+)", proc.stdout).group(1))
    assert final == pytest.approx(np.linalg.norm(result.error[-1]), rel=1e-6)
    assert np.linalg.norm(result.error[-1]) < np.linalg.norm(result.error[0])


@pytest.mark.parametrize("edit,needle", [
    (lambda s: s.replace("radius = 1.0\n", ""), "missing key 'radius'"),
    (lambda s: s.replace("kr = 2.0", "kr = 2.0\nki = 1.0"), "unknown key 'ki' in [gains]"),
    (lambda s: s.replace('type = "circle"', 'type = "spiral"'), "reference.type"),
    (lambda s: s.replace("duration = 20.0\n", ""), "missing key 'duration'"),
    (lambda s: s.replace("kr = 2.0", "kr = -2.0"), "kr must be > 0"),
    (lambda s: s.replace("radius = 1.0", "radius = 1.0\nA = 0.1"), "reference.A does not apply"),
    (lambda s: s.replace("delta = [0.05, -0.02]", "delta = [0.05]"), "delta must have shape (2,)"),
])
def test_simulate_names_the_bad_key(tmp_path, edit, needle):
    path = tmp_path / "bad.toml"
    path.write_text(edit(SCENARIO))
    proc = run("simulate", str(path))
    assert proc.returncode == 2
    assert needle in proc.stderr, proc.stderr


def test_waypoints_and_figure_eight_references_from_a_file():
    """The two reference types of the comparison suite that a file can name, equal to the library's."""
    from unicycle.references import figure_eight
    from unicycle.scenario_file import ConfigError, build_reference

    moves = build_reference({"type": "waypoints", "waypoints": [[0, 0], [2, 0], [2, 1]], "durations": [5, 4],
                             "dwell": 1.5})
    library = uc.rest_to_rest([[0, 0], [2, 0], [2, 1]], [5, 4], 1.5)
    for t in (0.0, 2.5, 5.0, 5.7, 6.5, 9.0, 11.0, 30.0):
        np.testing.assert_array_equal(moves.evaluate(t).position, library.evaluate(t).position)
    # At rest at each waypoint for the dwell, moving between.
    assert np.allclose(moves.evaluate(5.7).position, [2, 0]) and np.linalg.norm(moves.evaluate(5.7).velocity) == 0
    assert np.linalg.norm(moves.evaluate(2.5).velocity) > 0.3
    eight = build_reference({"type": "figure_eight", "half_width": 2.0, "lap": 30.0, "laps": 1})
    np.testing.assert_array_equal(eight.evaluate(7.5).position, figure_eight(2.0, 30.0, 1).evaluate(7.5).position)
    assert eight.evaluate(7.5).position == pytest.approx([2.0, 0.0], abs=1e-6)  # a quarter lap: the right end
    for bad, needle in (({"type": "figure_eight", "lap": 0.0}, "reference.half_width and reference.lap must be > 0"),
                        ({"type": "figure_eight", "laps": 1.5}, "reference.laps must be a whole number"),
                        ({"type": "waypoints", "waypoints": [[0, 0], [1, 0]]}, "missing key 'durations'"),
                        ({"type": "waypoints", "waypoints": [[0, 0], [1, 0]], "durations": [-1.0]}, "durations")):
        with pytest.raises(ConfigError, match=re.escape(needle)):
            build_reference(bad)


def test_the_papers_simulations_page_states_what_reproduce_prints(tmp_path):
    """docs/paper.md's figures for the square and the parabola are those of a fresh run."""
    page = " ".join((Path(__file__).parents[2] / "docs" / "paper.md").read_text().split())
    mm = lambda x: f"{1e3 * x:.3g}"  # noqa: E731
    for scenario in (uc.paper_square, uc.paper_parabola):
        s = scenario.summary(scenario.run())
        if scenario.name == "square":
            claims = [f"the tracking error stays below {mm(s['max_tracking_error_settled'])} mm",
                      f"|e_R| below {s['max_abs_e_R_settled']:.3g}",
                      f"the error is {mm(s['final_tracking_error'])} mm",
                      f"within {mm(s['final_estimate_error'])} mm/s of the slip"]
        else:
            claims = [f"the tracking error stays below {mm(s['max_tracking_error_settled'])} mm",
                      f"|e_R| below {s['max_abs_e_R_settled']:.3g}",
                      f"the error is {mm(s['final_tracking_error'])} mm"]
        for claim in claims:
            assert claim in page, (scenario.name, claim)
    # the parabola's return leg is driven backwards, without turning round
    run = uc.paper_parabola.run()
    back = (run.t > 55) & (run.t < 95)
    assert run.v[back].max() < 0
