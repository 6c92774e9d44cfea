"""The per-step methods a Python loop calls once per period (Controller.step, .command,
.step_with) parse their arguments by hand for speed: they must accept what the other bindings
accept, give the same numbers bit for bit, and raise the errors the other bindings raise."""

import pickle
import re

import numpy as np
import pytest
import unicycle as uc


def controller(reference=True):
    c = uc.Controller(uc.ControllerConfig(limits=uc.CommandLimits(max_speed=0.4, max_yaw_rate=1.5)),
                      uc.square() if reference else None)
    c.reset([0.02, -0.01], 0.9)
    return c


def run(call, n=60):
    """(v, r, status) of n periods of `call(c, k, t, x, y, theta)` on a fresh controller."""
    c = controller()
    out = []
    for k in range(1, n + 1):
        t, x, y, th = 0.01 * k, 0.002 * k, -0.001 * k, 0.9 - 0.003 * k
        o = call(c, k, t, x, y, th)
        out.append((o.speed, o.yaw_rate, int(o.status)) if isinstance(o, uc.ControlOutput) else tuple(o))
    return np.array(out)


def test_command_is_step_bit_for_bit_whatever_form_the_arguments_take():
    base = run(lambda c, k, t, x, y, th: c.step(t, np.array([x, y]), th))
    assert np.all(base[:, 2] == 0) and np.any(base[:, 0] != 0)
    strided = lambda x, y: np.array([x, 7.0, y, 7.0])[::2]  # a view with a stride of two doubles
    forms = [
        lambda c, k, t, x, y, th: c.command(t, x, y, th),
        lambda c, k, t, x, y, th: c.command(theta=th, y=y, x=x, t=t),
        lambda c, k, t, x, y, th: c.command(np.float64(t), np.float64(x), np.float64(y), np.float64(th)),
        lambda c, k, t, x, y, th: c.step(t, [x, y], th),
        lambda c, k, t, x, y, th: c.step(t, (x, y), np.float64(th)),
        lambda c, k, t, x, y, th: c.step(t, strided(x, y), th),
        lambda c, k, t, x, y, th: c.step(heading=th, position=np.array([x, y]), t=t),
        lambda c, k, t, x, y, th: c.step(t, np.array([x, y]), uc.SO2(th)),
        lambda c, k, t, x, y, th: c.step(t, np.array([x, y]), np.array(th)),
        lambda c, k, t, x, y, th: c.step(t, np.array([x, y]), uc.SO2(th).matrix()),
    ]
    for form in forms:
        got = run(form)
        # a matrix heading goes through (cos, sin) read back from it: the same to rounding
        np.testing.assert_array_equal(got[:, 2], base[:, 2])
        np.testing.assert_allclose(got[:, :2], base[:, :2], rtol=0, atol=1e-12)
    for form in forms[:8]:
        np.testing.assert_array_equal(run(form), base)  # bit for bit


def test_integers_are_real_numbers_too():
    a, b = controller(), controller()
    assert a.step(0.01, np.array([1, 0]), 1).speed == b.step(0.01, np.array([1.0, 0.0]), 1.0).speed
    a, b = controller(), controller()
    assert a.command(1, 0, 0, 1) == b.command(1.0, 0.0, 0.0, 1.0)


def test_step_with_equals_the_tracker_state_it_is_given():
    ref = uc.square().evaluate(0.37)
    a, b = controller(), controller()
    oa = a.step_with([0.1, 0.0], 0.5, ref.position, ref.velocity, ref.acceleration)
    ob = b.step_with(reference_acceleration=np.array(ref.acceleration), reference_velocity=tuple(ref.velocity),
                     reference_position=list(ref.position), heading=0.5, position=np.array([0.1, 0.0]))
    assert (oa.speed, oa.yaw_rate, oa.status) == (ob.speed, ob.yaw_rate, ob.status)
    c = controller()
    oc = c.step_with([0.1, 0.0], 0.5, ref.position, ref.velocity)  # acceleration defaults to zero
    d = controller()
    od = d.step_with([0.1, 0.0], 0.5, ref.position, ref.velocity, None)
    assert (oc.speed, oc.yaw_rate) == (od.speed, od.yaw_rate)


@pytest.mark.parametrize("call,exc,needle", [
    (lambda c: c.step(0.01, [0.0, 0.0]), TypeError, "missing required argument 'heading'"),
    (lambda c: c.step(0.01, [0.0, 0.0], 0.1, 4), TypeError, "at most 3 arguments"),
    (lambda c: c.step(0.01, [0.0, 0.0], 0.1, speed=1), TypeError, "unexpected keyword argument 'speed'"),
    (lambda c: c.step(0.01, [0.0, 0.0], t=0.1), TypeError, "multiple values for argument 't'"),
    (lambda c: c.step("now", [0.0, 0.0], 0.1), TypeError, "must be real number"),
    (lambda c: c.step(0.01, [0.0, 0.0, 0.0], 0.1), ValueError, "position must have shape (2,)"),
    (lambda c: c.step(0.01, ["a", "b"], 0.1), TypeError, "position"),
    (lambda c: c.step(0.01, None, 0.1), TypeError, "position must be an array of real numbers, got None"),
    (lambda c: c.step(0.01, np.zeros((2, 1)), 0.1), ValueError, "position must have shape (2,)"),
    (lambda c: c.step(0.01, [0.0, 0.0], "north"), TypeError, "heading"),
    (lambda c: c.command(0.01, 0.0, 0.0), TypeError, "missing required argument 'theta'"),
    (lambda c: c.command(0.01, 0.0, None, 0.0), TypeError, "must be real number"),
    (lambda c: c.step_with([0, 0], 0.0, [0, 0]), TypeError, "missing required argument 'reference_velocity'"),
    (lambda c: c.step_with([0, 0], 0.0, [0, 0], [1, 0, 0]), ValueError, "reference_velocity must have shape (2,)"),
    (lambda c: c.step_with([0, 0], 0.0, [0, 0], [1, 0], "a"), TypeError, "reference_acceleration"),
])
def test_bad_arguments_raise_naming_them_and_change_nothing(call, exc, needle):
    c = controller()
    c.step(0.005, [0.0, 0.0], 0.9)
    before = pickle.dumps(c)
    with pytest.raises(exc, match=re.escape(needle)):
        call(c)
    assert pickle.dumps(c) == before


def test_without_a_reference_step_and_command_say_to_use_step_with():
    c = controller(reference=False)
    for call in (lambda: c.step(0.01, [0.0, 0.0], 0.1), lambda: c.command(0.01, 0.0, 0.0, 0.1)):
        with pytest.raises(ValueError, match="made without one; use step_with"):
            call()


def test_a_subclass_whose_init_did_not_run_raises_instead_of_crashing():
    class Lazy(uc.Controller):
        def __init__(self):  # never calls the base __init__
            pass

    with pytest.raises(TypeError):
        Lazy().command(0.01, 0.0, 0.0, 0.0)


def test_the_methods_keep_their_documentation_and_signature():
    for name, signature in [("step", "step(self, t: float, position"), ("command", "command(self, t: float, x: float"),
                            ("step_with", "step_with(self, position")]:
        doc = getattr(uc.Controller, name).__doc__
        assert doc.startswith(signature), doc
