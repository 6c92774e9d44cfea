"""Rewrites the generated tables of docs/comparison.md from a fresh run of the comparison study
(its figures are scripts/figures.py's). The prose around them is written by hand;
tests/python/test_report.py checks that every number in the tables is what a fresh run prints,
and each claim the prose makes.

    .venv/bin/python scripts/comparison_report.py
"""

from pathlib import Path

from unicycle import study as cmp
from unicycle.study import falling_behind, wpilib_tests

ROOT = Path(__file__).resolve().parents[1]
REPORT = ROOT / "docs" / "comparison.md"


def main() -> None:
    runs = cmp.run_suite(list(cmp.SUITE.values()))
    equal = cmp.run_suite(list(cmp.SUITE.values()), conditions=["ideal", "real"], bandwidth=cmp.EQUAL_BANDWIDTH)
    sweeps = cmp.report_sweeps()
    blocks = cmp.report_blocks(runs, sweeps, equal)
    blocks["wpilib"] = wpilib_tests.table(wpilib_tests.run_all())  # needs robotpy-wpimath
    blocks["falling_behind"] = falling_behind.table(falling_behind.run_all())
    REPORT.write_text(cmp.fill_report(REPORT.read_text(), blocks))
    print(f"updated {REPORT}")


if __name__ == "__main__":
    main()
