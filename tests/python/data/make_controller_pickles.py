"""Writes controller_pickles_v1.pkl: Controllers pickled mid-run by the release that wrote the
state as a tuple (version 1), each with the commands it gives over its next 50 steps, and a
configuration. Kept to show how the stored pickles were made; run with that release installed."""

import pickle

import unicycle as uc


def _run(config, reference, steps=120):
    controller = uc.Controller(config, reference)
    controller.reset([0.05, -0.1], 0.3)
    for k in range(1, steps):
        controller.step(0.01 * k, [0.05 + 0.0011 * k, -0.1 + 0.0007 * k], 0.3 + 0.002 * k)
    return controller


def _configs():
    delayed, ltv, dfl, lag = (uc.ControllerConfig() for _ in range(4))
    delayed.input_delay = 2
    ltv.law = uc.Law.LTV
    dfl.law = uc.Law.DYNAMIC_FEEDBACK_LINEARIZATION
    model = lag.estimator_model
    model.actuator_lag = True
    lag.estimator_model = model
    return {"default": uc.ControllerConfig(), "paper": uc.ControllerConfig.paper(), "delayed": delayed, "ltv": ltv,
            "dfl": dfl, "lag": lag}


def main():
    cases = {}
    for name, config in _configs().items():
        controller = _run(config, uc.circle([0.0, 0.0], 1.0, 0.15))
        blob = pickle.dumps(controller)
        steps = []
        for k in range(120, 170):
            out = controller.step(0.01 * k, [0.05 + 0.0011 * k, -0.1 + 0.0007 * k], 0.3 + 0.002 * k)
            steps.append((out.speed, out.yaw_rate, int(out.status)))
        cases[name] = {"pickle": blob, "state_length": len(controller.__getstate__()), "steps": steps,
                       "state": controller.__getstate__()}
    lag = _configs()["lag"]
    cases["config"] = {"pickle": pickle.dumps(lag), "repr": repr(lag)}
    with open("tests/python/data/controller_pickles_v1.pkl", "wb") as f:
        pickle.dump({"release": uc.__version__, "cases": cases}, f, protocol=4)


if __name__ == "__main__":
    main()
