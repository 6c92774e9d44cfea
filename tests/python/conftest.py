import fcntl
import os
import pickle
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))

CLAIMS_FILE = Path(__file__).parents[1] / "scenario_claims.txt"


def load_claims():
    claims = {}
    for line in CLAIMS_FILE.read_text().splitlines():
        words = line.split("#", 1)[0].split()
        if len(words) >= 2:
            claims[words[0]] = float(words[1])
    return claims


@pytest.fixture(scope="session")
def claims():
    return load_claims()


@pytest.fixture
def rng():
    return np.random.default_rng(int(os.environ.get("UNICYCLE_TEST_SEED", "20261212")))


def random_spd(rng, lo, hi):
    a = rng.uniform(-np.pi, np.pi)
    q = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    m = q @ np.diag(rng.uniform(lo, hi, 2)) @ q.T
    m[1, 0] = m[0, 1]
    return m


# Property-based tests: a short profile in the test command, a long one behind UNICYCLE_LONG=1.
from hypothesis import HealthCheck, settings  # noqa: E402

settings.register_profile("short", max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("long", max_examples=5000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("long" if os.environ.get("UNICYCLE_LONG") else "short")


def estimating(**fields):
    """A study_row_rms `adjust` that sets these EstimatorModel fields of the row's config (each
    checked as it is set), e.g. estimating(yaw_lag=False, actuator_lag=False)."""
    def adjust(config):
        model = config.estimator_model
        for name, value in fields.items():
            setattr(model, name, value)
        config.estimator_model = model

    return adjust


def study_row_rms(scenario, disturbance, condition, controller, adjust=None, bandwidth=None, disturbance_prior=None):
    """The RMS position error of one row of the comparison study (seed 1, settled as the study
    settles), `disturbance` a name of the study's or a Disturbance. `adjust(config)` changes the
    row's ControllerConfig first, in place or by returning the one to run instead;
    `disturbance_prior`, when given, is the run's prior of the drift estimate."""
    import unicycle as uc
    from unicycle import study as cmp
    from unicycle.study import suite

    case = cmp.SUITE[scenario]
    if isinstance(disturbance, str):
        disturbance = cmp.DISTURBANCES[disturbance]()
    config = suite.run_config(case, disturbance, condition, cmp.CONTROLLERS[controller], bandwidth=bandwidth)
    if adjust is not None:
        controller_config = config.controller
        replaced = adjust(controller_config)
        config.controller = controller_config if replaced is None else replaced
    if disturbance_prior is not None:
        config.disturbance_prior = disturbance_prior
    out = uc.batch_simulate(config, case.reference(), seeds=[1], settle_after=case.settle_after,
                            settle_band=cmp.SETTLE_BAND, threads=1)
    return float(out["rms_position_error"][0])


def _once_per_session(name, compute, tmp_path_factory, request, folder=None):
    """compute(folder), run once per test session: under pytest-xdist the first worker to need
    it computes it and the others read its result. `folder`: where compute writes (by default
    a temporary folder of the session)."""
    if not hasattr(request.config, "workerinput"):
        folder = folder or tmp_path_factory.mktemp(name)
        folder.mkdir(parents=True, exist_ok=True)
        return compute(folder)
    shared = tmp_path_factory.getbasetemp().parent
    with open(shared / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        path = shared / f"{name}.pickle"
        if not path.exists():
            folder = folder or shared / name
            folder.mkdir(parents=True, exist_ok=True)
            path.write_bytes(pickle.dumps(compute(folder)))
        return pickle.loads(path.read_bytes())


#: `unicycle compare`'s arguments for the report: the study with the region-of-attraction
#: sweeps, and at equal bandwidth (into the folder's `equal`)
STUDY_COMMANDS = (
    ["--no-plots", "--roa", "circle", "--roa", "figure_eight", "--roa-conditions", "ideal,real"],
    ["--no-plots", "--no-roa", "--equal-bandwidth", "--condition", "ideal", "--condition", "real"],
)


@pytest.fixture(scope="session")
def study_command(tmp_path_factory, request):
    """What `unicycle compare` writes and prints for the report: the study at each law's own
    gains with the region-of-attraction sweeps, and at equal bandwidth (ideal and real). The
    report's claims read its CSVs, so that the report is checked against the command a user
    runs; the study (about a minute and a half of CPU) runs once per session, into the folder
    UNICYCLE_STUDY names when it is set (the test command's, whose guide then draws its
    region-of-attraction maps from it)."""
    import subprocess

    from unicycle import study

    def compute(out):
        printed = []
        for folder, arguments in zip((out, out / "equal"), STUDY_COMMANDS):
            done = subprocess.run([sys.executable, "-m", "unicycle", "compare", "--out", str(folder), *arguments],
                                  capture_output=True, text=True)
            assert done.returncode == 0, done.stderr
            printed.append(done.stdout)
        return {"stdout": printed[0], "markdown": (out / "comparison.md").read_text(),
                "equal_markdown": (out / "equal" / "comparison.md").read_text(),
                "roa_markdown": (out / "roa.md").read_text(), "runs": study.read_csv(out / "comparison.csv"),
                "equal_runs": study.read_csv(out / "equal" / "comparison.csv"),
                "sweeps": study.read_roa_csv(out / "roa.csv")}

    folder = Path(os.environ["UNICYCLE_STUDY"]) if os.environ.get("UNICYCLE_STUDY") else None
    return _once_per_session("report_command", compute, tmp_path_factory, request, folder)
