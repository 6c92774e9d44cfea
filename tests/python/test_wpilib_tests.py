"""WPILib's own controller tests (LTVUnicycleControllerTest and RamseteControllerTest,
ReachesReference) and offset starts on WPILib trajectories through interior points, in WPILib's
loop: the untuned default meets WPILib's end tolerances everywhere and has a lower RMS error than
LTVUnicycleController at its default costs; given the tolerance and effort WPILib's test gives
LTV, lower than LTV at those costs. docs/comparison.md's table is what a fresh run prints."""

import re
from pathlib import Path

import pytest

pytest.importorskip("wpimath")
from unicycle.study import wpilib_tests as W  # noqa: E402

REPORT = Path(__file__).parents[2] / "docs" / "comparison.md"


def test_the_ported_cases():
    cases = W.cases()
    assert cases[0] == W.REACHES_REFERENCE and len(cases) == 1 + 3 * 3 * 3 * 2
    # WPILib's test: 2 poses at 8.8 m/s and 0.1 m/s², the robot 0.48 m off, 50 Hz
    trajectory = W.REACHES_REFERENCE.trajectory()
    assert 29 < trajectory.totalTime() < 31


def test_wpilibs_own_tests():
    """One run of every case (about 6 s), every claim on it: the loop is WPILib's (its own
    controllers pass its test), the default meets WPILib's tolerances and beats LTV at its
    default costs everywhere, at the test's tolerances it beats LTV at the test's costs, and the
    report's table is this run."""
    runs = W.run_all()
    by = {(r.case, r.controller): r for r in runs}
    assert by[("reaches_reference", "ltv (test costs)")].meets_tolerances
    assert by[("reaches_reference", "ramsete")].meets_tolerances
    for mine_name, theirs_name in (("default", "ltv"), ("default (test tolerances)", "ltv (test costs)")):
        for case in W.cases():
            mine, theirs = by[(case.name, mine_name)], by[(case.name, theirs_name)]
            assert mine.meets_tolerances, (mine_name, case.name, mine.end_error)
            assert mine.rms_error < theirs.rms_error, (mine_name, case.name, mine.rms_error, theirs.rms_error)
    block = re.search(r"<!-- BEGIN wpilib -->\n(.*?)\n<!-- END wpilib -->", REPORT.read_text(), flags=re.S)
    assert block is not None and block.group(1) == W.table(runs)
