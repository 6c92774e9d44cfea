import os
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

