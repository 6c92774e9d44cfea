"""Writes the figures the documentation shows, from fresh runs: the paper's two simulations
(docs/figures/paper, what `unicycle reproduce all` plots) and the comparison study's
(docs/figures/comparison, the cases and region-of-attraction maps docs/comparison.md shows).
scripts/docs.sh runs it before the guide builds, so that no figure of the site is older than
the code. The region-of-attraction maps come from the study in UNICYCLE_STUDY when the test
command's pytest run has written it there (tests/python/conftest.py), and are run here otherwise.

    .venv/bin/python scripts/figures.py
"""

import os
import shutil
import tempfile
from pathlib import Path

from unicycle import study as cmp
from unicycle.cli import reproduce

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT / "docs" / "figures" / "paper"
COMPARISON = ROOT / "docs" / "figures" / "comparison"

#: The (scenario, disturbance, condition) cases docs/comparison.md shows, every law overlaid.
SHOWN = (
    ("square", "none", "ideal"), ("square", "slip", "ideal"), ("parabola", "slip", "ideal"),
    ("circle", "slip", "ideal"), ("figure_eight", "constant", "real"), ("back_and_forth", "none", "ideal"),
    ("stop_and_go", "slip", "real"), ("heading_+179", "slip", "ideal"),
)
#: The (scenario, condition) region-of-attraction maps it shows (lateral offsets).
ROA_SHOWN = (("circle", "real"), ("figure_eight", "ideal"))


def paper_figures() -> None:
    PAPER.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as scratch:
        reproduce("all", Path(scratch))
        for png in sorted(Path(scratch).glob("*.png")):
            shutil.copyfile(png, PAPER / png.name)


def comparison_figures() -> None:
    COMPARISON.mkdir(parents=True, exist_ok=True)
    for scenario, disturbance, condition in SHOWN:
        print(cmp.plot_case(cmp.SUITE[scenario], disturbance, condition, list(cmp.CONTROLLERS), COMPARISON))
    for scenario, condition in ROA_SHOWN:
        for path in cmp.plot_roa({(scenario, condition, "lateral"): roa_sweeps(scenario, condition)},
                                 COMPARISON).values():
            print(path)


def roa_sweeps(scenario: str, condition: str) -> list:
    """One map's lateral sweeps, every law: read from the study in the folder UNICYCLE_STUDY
    names (the study the test command's pytest run wrote) when it holds them, else run."""
    folder = os.environ.get("UNICYCLE_STUDY")
    if folder and (Path(folder) / "roa.csv").exists():
        sweeps = [s for s in cmp.read_roa_csv(Path(folder) / "roa.csv")
                  if (s.scenario, s.condition, s.axis) == (scenario, condition, "lateral")]
        if sweeps:
            return sweeps
    return cmp.region_of_attraction(cmp.SUITE[scenario], condition, threads=os.cpu_count() or 1)


if __name__ == "__main__":
    paper_figures()
    comparison_figures()
