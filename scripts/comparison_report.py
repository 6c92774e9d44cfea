"""Rewrites the generated tables of docs/comparison.md and its figures from a fresh run of the
comparison study. The prose around them is written by hand; tests/python/test_report.py checks
that every number in the tables is what a fresh run prints, and each claim the prose makes.

    .venv/bin/python scripts/comparison_report.py
"""

from pathlib import Path

from unicycle import study as cmp

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "docs" / "comparison.md"
FIGURES = ROOT / "docs" / "figures" / "comparison"

#: The (scenario, disturbance, condition) figures the report shows.
SHOWN = (
    ("square", "none", "ideal"), ("square", "slip", "ideal"), ("parabola", "slip", "ideal"),
    ("circle", "slip", "ideal"), ("figure_eight", "constant", "real"), ("back_and_forth", "none", "ideal"),
    ("stop_and_go", "slip", "real"), ("heading_+179", "slip", "ideal"),
)
ROA_SHOWN = (("circle", "real"), ("figure_eight", "ideal"))


def main() -> None:
    runs = cmp.run_suite(list(cmp.SUITE.values()))
    equal = cmp.run_suite(list(cmp.SUITE.values()), conditions=["ideal", "real"], bandwidth=cmp.EQUAL_BANDWIDTH)
    sweeps = cmp.report_sweeps()
    REPORT.write_text(cmp.fill_report(REPORT.read_text(), cmp.report_blocks(runs, sweeps, equal)))
    FIGURES.mkdir(parents=True, exist_ok=True)
    for scenario, disturbance, condition in SHOWN:
        print(cmp.plot_case(cmp.SUITE[scenario], disturbance, condition, list(cmp.CONTROLLERS), FIGURES))
    shown = [s for s in sweeps if (s.scenario, s.condition) in ROA_SHOWN]
    for key, path in cmp.write_roa(shown, FIGURES / "_roa").items():
        if key.startswith("roa figure"):
            target = FIGURES / path.name
            path.replace(target)
            print(target)
    for leftover in sorted((FIGURES / "_roa").rglob("*"), reverse=True):
        leftover.unlink() if leftover.is_file() else leftover.rmdir()
    (FIGURES / "_roa").rmdir()
    print(f"updated {REPORT}")


if __name__ == "__main__":
    main()
