"""Bad input from Python is an exception naming what is wrong, never a crash: a sweep over the
arguments of every bound object (a segfault would fail this file's ctest case)."""

import numpy as np
import pytest

import robosmc

from conftest import SOURCE_DIR

P = {"type": "planar_arm", "lengths": [1.0, 0.8], "masses": [2.0, 1.5]}
M = robosmc.Model(P)
SC = SOURCE_DIR / "scenarios" / "basics" / "planar2_super_twisting.yaml"


class NoSuper(robosmc.Controller):
    def __init__(self):
        pass


def pd():
    return robosmc.Pd(M)


BAD = {
    "no super().__init__": (lambda: NoSuper(), TypeError, "must be called"),
    "dof 0": (lambda: robosmc.Controller(0), ValueError, r"dof = 0 must be >= 1"),
    "ref of 5 arrays": (lambda: pd().update(0, [0, 0], [0, 0], ([0, 0],) * 5), ValueError,
                        "at most 3 derivatives"),
    "ref derivative size": (lambda: pd().update(0, [0, 0], [0, 0], ([0, 0], [0])), ValueError,
                            r"ref\[1\] \(qdot_d\): expected shape \(2,\)"),
    "ref None": (lambda: pd().update(0, [0, 0], [0, 0], None), ValueError, "dtype object"),
    "empty Reference": (lambda: pd().update(0, [0, 0], [0, 0], robosmc.Reference([])),
                        ValueError, r"ref.q: expected shape \(2,\), got \(0,\)"),
    "bool q": (lambda: pd().update(0, np.array([True, False]), [0, 0], [0, 0]), ValueError,
               "dtype bool"),
    "ragged q": (lambda: pd().update(0, [[1], [2, 3]], [0, 0], [0, 0]), ValueError,
                 "not an array of numbers"),
    "params not a dict": (lambda: robosmc.make_controller("pd", [1, 2], model=M), TypeError,
                          "expected a dict"),
    "int key": (lambda: robosmc.make_controller("pd", {1: 2}, model=M), TypeError,
                "a key must be a str"),
    "object value": (lambda: robosmc.Pd(M, kp={"a": object()}), TypeError,
                     r"params.kp.a: cannot be written as YAML"),
    "type mismatch": (lambda: robosmc.make_controller("pd", {"type": "ssosm"}, model=M),
                      ValueError, "type 'ssosm' is not 'pd'"),
    "no model": (lambda: robosmc.make_controller("pd", {}), ValueError, "nominal model"),
    "model not a model": (lambda: robosmc.make_controller("pd", {}, model=3), TypeError,
                          "expected a robosmc.Model or a plant dict"),
    "unknown plant": (lambda: robosmc.Model({"type": "nope"}), robosmc.ScenarioError,
                      "unknown plant 'nope'"),
    "kp inf": (lambda: robosmc.Pd(M, kp=float("inf")), robosmc.ScenarioError,
               r"kp\[0\] = inf must be > 0"),
    "kp 2-D": (lambda: robosmc.Pd(M, kp=np.ones((2, 2))), robosmc.ScenarioError,
               "not a number"),
    "scenario not a path": (lambda: robosmc.Scenario(123), TypeError, "PathLike"),
    "scenario missing": (lambda: robosmc.Scenario("/nonexistent.yaml"), robosmc.ScenarioError,
                         "cannot open the scenario file"),
    "scenario /dev/zero": (lambda: robosmc.Scenario("/dev/zero"), robosmc.ScenarioError,
                           "larger than the limit of 4 MiB"),
    "empty dict": (lambda: robosmc.Scenario({}), robosmc.ScenarioError,
                   "<scenario dict>: missing key 'name'"),
    "bad --set": (lambda: robosmc.Scenario(SC, overrides=["nonsense"]), robosmc.ScenarioError,
                  "--set nonsense: expected key=value"),
    "unknown controller": (lambda: robosmc.Scenario(SC, controllers=["zz"]),
                           robosmc.ScenarioError, "--controller zz: no controller"),
    "MJCF missing": (lambda: robosmc.Model.load("/nope.xml"), robosmc.ValidationError,
                     "cannot load robot model"),
    "MJCF garbage": (lambda: robosmc.Model.load("/etc/hostname"), robosmc.ValidationError,
                     "cannot load robot model"),
    "negative friction": (lambda: M.clone().set_friction([-1, 0], [0, 0]),
                          robosmc.ValidationError, r"viscous_friction\[0\] = -1 must be >= 0"),
    "GL terms 0": (lambda: robosmc.GrunwaldLetnikov(terms=0), ValueError, "terms = 0"),
    "GL huge window": (lambda: robosmc.GrunwaldLetnikov(terms=10 ** 12), ValueError,
                       r"must be in \[1, 100000000\]"),
    "GL huge memory": (lambda: robosmc.GrunwaldLetnikov(max_duration=1e12), ValueError,
                       "use SoeOperator"),
    "GL apply 2-D": (lambda: robosmc.GrunwaldLetnikov().apply(np.zeros((2, 2))), ValueError,
                     r"x: expected shape \(n,\)"),
    "SOE negative history": (lambda: robosmc.SoeOperator(max_history=-1), TypeError, ""),
    "SOE huge history": (lambda: robosmc.SoeOperator(max_history=10 ** 15), ValueError,
                         "max_history"),
    "Levant order 9": (lambda: robosmc.LevantDifferentiator(order=9), ValueError,
                       r"order = 9 must be in \[1, 7\]"),
    "Levant lambda": (lambda: robosmc.LevantDifferentiator(lambda_=[1, 2]), ValueError,
                      "expected order \\+ 1 = 3"),
    "SPO unstable": (lambda: robosmc.SlidingPerturbationObserver(eta=1000), ValueError,
                     "must be > eta\\^2"),
    "SPO sizes": (lambda: robosmc.SlidingPerturbationObserver().apply([1, 2], [1]), ValueError,
                  r"ubar: expected shape \(2,\)"),
    "trajectory type": (lambda: robosmc.Trajectory({"type": "xx"}, [0, 0]),
                        robosmc.ScenarioError, "unknown trajectory 'xx'"),
    "trajectory q0": (lambda: robosmc.Trajectory({"type": "constant"}, []), ValueError,
                      "at least one joint"),
    "metrics sample time": (lambda: robosmc.compute_metrics([0, 1], [[0], [0]], [[0], [0]], -1),
                            ValueError, "sample_time = -1 must be > 0"),
    "campaign missing": (lambda: robosmc.campaign("/nope.yaml", "/tmp/robosmc_nope"),
                         robosmc.ScenarioError, "cannot open the campaign file"),
    "time_update 0 calls": (lambda: robosmc.time_update(pd(), 0, [0, 0], [0, 0], [0, 0], 0),
                            ValueError, "calls = 0"),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_input_raises(name):
    f, kind, pattern = BAD[name]
    with pytest.raises(kind, match=pattern):
        f()


def small_scenario():
    return robosmc.Scenario({"name": "x", "plant": P, "trajectory": {"type": "constant"},
                             "sample_time": 1e-3, "duration": 0.01,
                             "controllers": [{"type": "pd"}]})


def law(compute, signals=None, names=()):
    cls = type("Law", (robosmc.Controller,), {
        "__init__": lambda self: robosmc.Controller.__init__(self, 2, list(names)),
        "compute": compute})
    if signals:
        cls.signals = signals
    return cls()


def test_python_laws_that_misbehave_raise():
    sc = small_scenario()
    with pytest.raises(ValueError, match="running in another thread"):  # run inside its own run
        robosmc.run(sc, law(lambda self, t, q, qd, ref: (robosmc.run(sc), [0, 0])[1]))
    with pytest.raises(TypeError, match=r"must be a robosmc.Status, got int"):
        robosmc.run(sc, law(lambda self, t, q, qd, ref: ([0, 0], 99)))
    with pytest.raises(ValueError, match=r"compute\(\)'s tau: expected an array of float64"):
        robosmc.run(sc, law(lambda self, t, q, qd, ref: None))
    with pytest.raises(ValueError, match=r"signals\(\): expected shape \(2,\)"):
        robosmc.run(sc, law(lambda self, t, q, qd, ref: [0, 0], lambda self: [1.0], ["a", "b"]))
    # a non-finite torque is held, as for any controller
    r = robosmc.run(sc, law(lambda self, t, q, qd, ref: [np.inf, 0]))
    assert r.output_not_finite == r.samples and np.all(r.tau == 0)


def test_non_finite_measurements_hold_the_command():
    tau, status = pd().update(0, [np.nan, 0], [0, 0], [0, 0])
    assert status == robosmc.Status.input_not_finite and np.all(np.isfinite(tau))


def test_a_scenario_controller_outlives_its_scenario():
    import gc
    sc = robosmc.Scenario(SC)
    c = sc.controller(sc.controller_names[0])
    del sc
    gc.collect()
    tau, status = c.update(0, [0, 0], [0, 0], [0.1, 0])
    assert status == robosmc.Status.ok and np.all(np.isfinite(tau))
