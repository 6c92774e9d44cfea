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


@pytest.fixture(scope="module")
def runs():
    return W.run_all()


@pytest.fixture(scope="module")
def by(runs):
    return {(r.case, r.controller): r for r in runs}


def test_the_ported_cases():
    cases = W.cases()
    assert cases[0] == W.REACHES_REFERENCE and len(cases) == 1 + 3 * 3 * 3 * 2
    # WPILib's test: 2 poses at 8.8 m/s and 0.1 m/s², the robot 0.48 m off, 50 Hz
    trajectory = W.REACHES_REFERENCE.trajectory()
    assert 29 < trajectory.totalTime() < 31


def test_the_default_meets_wpilibs_tolerances_and_beats_ltv_everywhere(by):
    for case in W.cases():
        mine, ltv = by[(case.name, "default")], by[(case.name, "ltv")]
        assert mine.meets_tolerances, (case.name, mine.end_error)
        assert mine.rms_error < ltv.rms_error, (case.name, mine.rms_error, ltv.rms_error)


def test_at_the_tests_tolerances_the_default_beats_ltv_at_them(by):
    for case in W.cases():
        mine, ltv = by[(case.name, "default (test tolerances)")], by[(case.name, "ltv (test costs)")]
        assert mine.meets_tolerances, (case.name, mine.end_error)
        assert mine.rms_error < ltv.rms_error, (case.name, mine.rms_error, ltv.rms_error)


def test_wpilibs_own_controllers_pass_their_own_tests(by):
    """The loop is WPILib's: LTV at the test's costs passes ReachesReference, as in allwpilib."""
    assert by[("reaches_reference", "ltv (test costs)")].meets_tolerances
    assert by[("reaches_reference", "ramsete")].meets_tolerances


def test_the_reports_table_is_a_fresh_run(runs):
    block = re.search(r"<!-- BEGIN wpilib -->\n(.*?)\n<!-- END wpilib -->", REPORT.read_text(), flags=re.S)
    assert block is not None
    assert block.group(1) == W.table(runs)
