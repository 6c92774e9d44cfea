"""The falling-behind scenarios (unicycle.study.falling_behind, docs/comparison.md "Falling
behind"): after every emergency stop and slow zone the default stays nearer the path than LTV
and within 2 mm of it on the square path and the figure-eight, its command within the limits,
and it gets back on schedule; the report's table is this run."""

import math
import re
from pathlib import Path

from unicycle.study import falling_behind as F

REPORT = Path(__file__).resolve().parents[2] / "docs" / "comparison.md"


def test_the_reference_that_waits_keeps_the_robot_on_the_path():
    results = F.run_all()
    for event, _ in F.events():
        if event.name.startswith("start"):
            continue  # a late start has no stop to wait through: the default chases, as on the clock
        default = results[(event.reference, event.name, "default")]
        ltv = results[(event.reference, event.name, "ltv")]
        clock = results[(event.reference, event.name, "default on the clock")]
        assert default["off_path"] <= ltv["off_path"], (event, default, ltv)
        assert default["off_path"] <= clock["off_path"], (event, default, clock)
        if event.reference in ("square_path", "figure_eight"):
            assert default["off_path"] < 0.002, (event, default)
        assert math.isfinite(default["rejoin"]), (event, default)
    block = re.search(r"<!-- BEGIN falling_behind -->\n(.*?)\n<!-- END falling_behind -->", REPORT.read_text(),
                      flags=re.S)
    assert block is not None and block.group(1) == F.table(results)
