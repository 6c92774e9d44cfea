"""The baselines behind the Controller: each tracks a circle without disturbance, and only the
paper's law, with its estimator, removes the slip's steady error."""

import pickle

import numpy as np
import pytest
import unicycle as uc

BASELINES = [uc.Law.KANAYAMA, uc.Law.SAMSON, uc.Law.OFFSET_POINT, uc.Law.DYNAMIC_FEEDBACK_LINEARIZATION]


def run(law, disturbance):
    cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(law=law), disturbance=disturbance,
                                     initial_position=[1.6, 0.1], initial_heading=1.8, duration=80.0)
    return uc.simulate(cfg, uc.circle([0.0, 0.0], 1.5, 0.2))


@pytest.mark.parametrize("law", [uc.Law.GEOMETRIC, *BASELINES])
def test_every_law_tracks_a_circle_without_disturbance(law):
    r = run(law, uc.Disturbance.none())
    err = np.linalg.norm(r.error, axis=1)
    bound = 0.2 + 1e-3 if law == uc.Law.OFFSET_POINT else 1e-3  # the offset point tracks, the axle stays within b
    assert err[-1] < bound, (law, err[-1])
    assert np.all(np.isfinite(r.v)) and np.all(np.isfinite(r.r))


def test_only_the_estimator_removes_the_slip():
    """On a line the slip is constant: the paper's law removes it, no baseline does. On a circle
    it turns with the robot, which the estimator (built for constant δ) follows with a lag: the
    paper's law is still the most accurate there."""
    slip = uc.Disturbance.paper()
    line = uc.line([0.0, 0.0], [0.15, 0.05], 100.0)

    def tail(law, reference, duration):
        cfg = uc.SampledSimulationConfig(controller=uc.ControllerConfig(law=law), disturbance=slip,
                                         initial_position=[0.1, -0.2], initial_heading=1.0, duration=duration)
        return np.linalg.norm(uc.simulate(cfg, reference).error, axis=1)[-1000:].max()

    geometric = tail(uc.Law.GEOMETRIC, line, 100.0)
    assert geometric < 1e-4
    for law in (uc.Law.KANAYAMA, uc.Law.SAMSON, uc.Law.DYNAMIC_FEEDBACK_LINEARIZATION):
        assert tail(law, line, 100.0) > 100 * geometric, law
    on_circle = {law: np.linalg.norm(run(law, slip).error, axis=1)[-1000:].max() for law in [uc.Law.GEOMETRIC, *BASELINES]}
    for law in BASELINES:
        assert on_circle[law] > on_circle[uc.Law.GEOMETRIC], (law, on_circle)


def test_baseline_objects_compute_pickle_and_reject_bad_gains():
    k = uc.KanayamaTracker(kx=1.0, ky=4.0, ktheta=2.0)
    v, r, status = k.compute([0.0, 0.0], 0.0, [0.1, 0.0], [0.3, 0.0])
    assert v == pytest.approx(0.3 + 0.1) and r == pytest.approx(0.0) and status == uc.Status.OK
    for obj in (k, uc.SamsonTracker(), uc.OffsetPointTracker(), uc.DynamicFeedbackLinearization()):
        assert repr(pickle.loads(pickle.dumps(obj))) == repr(obj)
    with pytest.raises(ValueError, match="zeta must be < 1"):
        uc.SamsonTracker(zeta=1.2)
    with pytest.raises(ValueError, match="offset must be > 0"):
        uc.OffsetPointTracker(offset=0.0)
    cfg = uc.ControllerConfig(law=uc.Law.DYNAMIC_FEEDBACK_LINEARIZATION)
    assert pickle.loads(pickle.dumps(cfg)).law == uc.Law.DYNAMIC_FEEDBACK_LINEARIZATION
