"""uc.ControllerBank: N robots per call, each exactly the Controller it would be alone."""

import pickle

import numpy as np
import pytest
import unicycle as uc


def test_bank_equals_single_controllers_and_pickles():
    rng = np.random.default_rng(5)
    n = 32
    config = uc.ControllerConfig(limits=uc.CommandLimits(max_speed=0.5))
    bank = uc.ControllerBank(config, n, uc.square())
    alone = [uc.Controller(config, uc.square()) for _ in range(n)]
    x, th = rng.uniform(-1, 1, (n, 2)), rng.uniform(-3, 3, n)
    bank.reset(x, th)
    for i, c in enumerate(alone):
        c.reset(x[i], th[i])
    replay = []
    for k in range(200):
        t = 0.01 * k
        if k == 100:
            twin = pickle.loads(pickle.dumps(bank))
        out = bank.step(t, x, th)
        if k >= 100:
            replay.append((t, x.copy(), th.copy(), out))
        for i, c in enumerate(alone):
            v, r, status = c.command(t, x[i, 0], x[i, 1], th[i])
            assert (out["speed"][i], out["yaw_rate"][i], out["status"][i]) == (v, r, status)
        x += 0.01 * out["speed"][:, None] * np.column_stack([np.cos(th), np.sin(th)])
        th += 0.01 * out["yaw_rate"]
    # The copy taken at step 100 continues exactly as the original did from there.
    assert len(twin) == n and repr(twin) == repr(bank)
    for t, xs, ths, out in replay:
        again = twin.step(t, xs, ths)
        for key in ("speed", "yaw_rate", "status"):
            assert again[key].tobytes() == out[key].tobytes()


def test_bank_names_bad_arguments():
    bank = uc.ControllerBank(uc.ControllerConfig(), 4, uc.circle([0.0, 0.0], 1.0, 0.2))
    with pytest.raises(ValueError, match=r"positions must have shape \(4, 2\)"):
        bank.step(0.0, np.zeros((3, 2)), np.zeros(4))
    with pytest.raises(ValueError, match=r"headings must have shape \(4,\)"):
        bank.step(0.0, np.zeros((4, 2)), np.zeros(5))
    with pytest.raises(TypeError, match="reference"):
        uc.ControllerBank(uc.ControllerConfig(), 4, None)
    with pytest.raises(uc.InvalidArgument, match=r"robots must be in \[1, 16777216\]"):
        uc.ControllerBank(uc.ControllerConfig(), 0, uc.square())
    with pytest.raises(uc.InvalidArgument, match="headings"):
        bank.reset(np.zeros((4, 2)), [0.0, np.nan, 0.0, 0.0])
    out = bank.step(0.0, np.full((4, 2), np.nan), np.zeros(4))
    assert np.all(out["status"] == int(uc.Status.NON_FINITE_INPUT)) and np.all(out["speed"] == 0.0)
