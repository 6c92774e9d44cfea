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
