"""The comparison study: the paper's controller against the classic unicycle trackers, on one
suite of scenarios, disturbances and robot conditions (``suite``), run in C++ (``run``), written
as tables and files (``report``) and figures (``plots``).

``run_suite`` returns one ``Run`` per (scenario, disturbance, condition, controller) with the
metrics of ``batch_simulate``; ``region_of_attraction`` sweeps initial heading and position
(sideways or along-track) offsets; ``write_report`` and ``write_roa`` write the Markdown tables,
the CSVs and the figures.
"""

from ..references import back_and_forth, figure_eight, stop_and_go
from .plots import plot_case, plot_roa
from .report import (
                     REPORT_ROA,
                     REPORT_TABLES,
                     _fmt,
                     fill_report,
                     full_table,
                     markdown,
                     read_csv,
                     read_roa_csv,
                     report_blocks,
                     report_sweeps,
                     roa_table,
                     shown_value,
                     summary_block,
                     summary_table,
                     wins,
                     write_csv,
                     write_report,
                     write_roa,
)
from .run import ROA_AXES, ROA_BAND, RoaSweep, Run, region_of_attraction, run_suite, trace
from .suite import (
                     CONDITIONS,
                     CONTROLLERS,
                     DISTURBANCE_TABLES,
                     DISTURBANCES,
                     EQUAL_BANDWIDTH,
                     LIMITS,
                     METRICS,
                     NOISE,
                     PERIOD,
                     SETTLE_BAND,
                     SUITE,
                     SUMMARY_METRICS,
                     Case,
                     ControllerSpec,
                     case_from_file,
                     controller_config,
                     run_config,
)

__all__ = [
    "CONDITIONS", "CONTROLLERS", "DISTURBANCE_TABLES", "DISTURBANCES", "EQUAL_BANDWIDTH", "LIMITS", "METRICS", "NOISE", "PERIOD",
    "REPORT_ROA", "REPORT_TABLES", "ROA_AXES", "ROA_BAND", "SETTLE_BAND", "SUITE", "SUMMARY_METRICS", "Case",
    "ControllerSpec", "RoaSweep", "Run", "back_and_forth", "case_from_file", "controller_config", "figure_eight",
    "fill_report", "full_table", "markdown", "plot_case", "plot_roa", "read_csv", "read_roa_csv", "region_of_attraction",
    "report_blocks", "report_sweeps", "roa_table", "run_config", "run_suite", "shown_value", "stop_and_go",
    "summary_block", "summary_table", "trace", "wins", "write_csv", "write_report", "write_roa", "_fmt",
]
