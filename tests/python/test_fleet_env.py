"""The fleet environment of examples/fleet_env.py: with the library's controller as the policy,
every robot of the NumPy fleet is the library's own sampled-data run from its start (the same
plant step, the same controller), and the slip is rejected as the library rejects it."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import unicycle as uc

spec = importlib.util.spec_from_file_location("fleet_env", Path(__file__).parents[2] / "examples" / "fleet_env.py")
fleet_env = importlib.util.module_from_spec(spec)
spec.loader.exec_module(fleet_env)


def test_the_numpy_plant_step_is_the_librarys_exact_step():
    rng = np.random.default_rng(5)
    n = 300
    X, th = rng.uniform(-3, 3, (n, 2)), rng.uniform(-4, 4, n)
    v, r = rng.uniform(-1, 1, n), np.concatenate([rng.uniform(-0.5, 0.5, 100), rng.uniform(-5, 5, 100),
                                                  rng.uniform(-50, 50, 100)])  # all three arc branches
    X1, th1 = fleet_env.exact_step(X, th, v, r, 0.01, (0.1, 0.1))
    plant = uc.Unicycle(uc.Disturbance.paper())
    for i in range(n):
        p = plant.exact_step(uc.Pose(X[i], th[i]), v[i], r[i], 0.01)
        np.testing.assert_allclose(X1[i], p.position, rtol=0, atol=1e-15)
        assert abs(np.angle(np.exp(1j * (th1[i] - p.heading.angle())))) < 1e-15


def test_with_the_expert_every_robot_is_the_librarys_sampled_run():
    env = fleet_env.SlipFleetEnv(6, horizon=30.0)
    obs, info = env.reset(seed=2)
    starts = env.X.copy(), env.theta.copy()
    path = [env.X.copy()]
    done = False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.expert())
        path.append(env.X.copy())
        done = truncated.all()
    path = np.array(path)  # (samples + 1, n, 2)
    assert obs.shape == (6, 5) and reward.shape == (6,) and not terminated.any()
    for i in range(env.n):
        config = uc.SampledSimulationConfig(controller=env.config, disturbance=uc.Disturbance.paper(),
                                            initial_position=starts[0][i], initial_heading=starts[1][i], duration=30.0)
        run = uc.simulate(config, env.reference)
        k = min(len(run.t), path.shape[0])
        np.testing.assert_allclose(path[:k, i], run.X[:k], rtol=0, atol=1e-9)
    # from starts up to 0.4 m off, the slip is rejected down to the estimator's lag on a circle
    assert np.hypot(obs[:, 0], obs[:, 1]).max() < 0.015


def test_actions_are_clipped_to_the_limits_and_a_lost_robot_terminates():
    env = fleet_env.SlipFleetEnv(3, horizon=100.0)
    env.reset(seed=0, options={"positions": np.zeros((3, 2)) + [2.0, 0.0], "headings": np.zeros(3)})
    x0 = env.X.copy()
    env.step(np.array([[100.0, 0.0], [-100.0, 0.0], [0.0, 0.0]]))
    moved = np.linalg.norm(env.X - x0, axis=1)
    assert moved[0] == pytest.approx(moved[1]) and moved[0] <= 0.6 * 0.01 * np.hypot(1, 0.1) + 1e-12
    for _ in range(2000):
        _, _, terminated, _, _ = env.step(np.array([[0.6, 0.0]] * 3))
        if terminated.all():
            break
    assert terminated.all()
