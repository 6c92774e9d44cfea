"""Traction monitoring from Python (controller/traction.hpp, docs/real-robots.md "Traction"): a
robot held still while its commands drive it is told, its estimates held, its steering bounded;
settings out of bounds are refused by name and change nothing."""

import numpy as np
import pytest
import unicycle as uc


def _held(config, seconds=3.0):
    """A robot held at the start of a 0.3 m/s line for `seconds`: the outputs of every period."""
    controller = uc.Controller(config, uc.line([0.0, 0.0], [0.3, 0.0], 60.0))
    controller.reset([0.0, 0.0], 0.0)
    return controller, [controller.step(0.01 * k, [0.0, 0.0], 0.0) for k in range(int(seconds / 0.01))]


def test_a_held_robot_is_told_and_its_estimates_are_held():
    controller, outs = _held(uc.ControllerConfig())
    lost = [k for k, o in enumerate(outs) if o.traction_lost]
    assert lost and 0.3 < lost[0] * 0.01 < 1.5          # told within 1.5 s of being held
    assert all(uc.Status(outs[k].status) == uc.Status.TRACTION_LOST for k in lost)
    assert all(outs[k].traction_lost for k in range(lost[0], len(outs)))  # and it lasts
    held = outs[lost[0]].estimate.drift.copy()
    assert np.array_equal(controller.estimate.drift, held)  # nothing learned since
    assert all(abs(o.yaw_rate) <= 0.3 for o in outs[lost[0]:])
    assert np.linalg.norm(outs[-1].traction_residual) > 0.08
    # Without monitoring the estimator learns the robot that does not move.
    blind, outs = _held(uc.ControllerConfig(traction=uc.TractionMonitoring.off()))
    assert not any(o.traction_lost for o in outs)
    assert np.linalg.norm(blind.estimate.drift) > 2 * np.linalg.norm(held)


def test_settings_out_of_bounds_are_refused_by_name():
    with pytest.raises(ValueError, match="traction.speed_threshold"):
        uc.TractionMonitoring(speed_threshold=-1.0)
    with pytest.raises(ValueError, match="traction.speed_share"):
        uc.TractionMonitoring(speed_share=2.0)
    config = uc.ControllerConfig()
    bad = uc.TractionMonitoring()
    bad.filter_time = 0.001  # below the period
    with pytest.raises(ValueError, match="traction.filter_time"):
        config.traction = bad
    assert config.traction.filter_time == uc.TractionMonitoring().filter_time  # unchanged
    assert not uc.ControllerConfig.paper().traction.enabled
