"""What Python costs per controller update, against the C++ call (docs/python.md, "Overhead"):

  (c) C++:           a C++ controller's update() in a C++ loop (robosmc.time_update)
  (b) C++ from Py:   the same controller's update() called from Python, one call at a time
  (a) Py in the sim: a controller written in Python (a robosmc.Controller subclass) run by the
                     C++ simulator: (its run's time - the C++ controller's run's time) / samples,
                     and its update() alone from the C++ loop (robosmc.time_update)

on the two-link planar arm with a PD law (kp = [400, 200], kd = [40, 20]), the C++ one being
`type: pd`; (c) and (b) also for FFOTSMCSPO with its defaults. Each figure is the median of `repeats` measurements. Usage: python3
update_overhead.py [--quick]"""
import statistics
import sys
import time

import numpy as np

import robosmc

QUICK = "--quick" in sys.argv
CALLS = 2_000 if QUICK else 200_000
REPEATS = 3 if QUICK else 7
DURATION = 1.0 if QUICK else 20.0  # s of simulated time at h = 1 ms

PLANAR2 = {"type": "planar_arm", "lengths": [1.0, 0.8], "masses": [2.0, 1.5],
           "torque_limit": [60.0, 30.0]}
KP, KD = [400.0, 200.0], [40.0, 20.0]


class PythonPd(robosmc.Controller):
    def __init__(self):
        super().__init__(2, [], "python_pd")
        self.kp, self.kd = np.array(KP), np.array(KD)

    def compute(self, t, q, qdot, ref):
        return self.kp * (ref.q - q) + self.kd * (ref.qdot - qdot)


def median(f):
    return statistics.median(f() for _ in range(REPEATS))


model = robosmc.Model(PLANAR2)
cpp = robosmc.Pd(model, kp=KP, kd=KD)
py = PythonPd()
q, qd = np.array([0.1, -0.2]), np.array([0.3, 0.4])
ref = robosmc.Reference([0.5, 0.25], [1.0, -1.0])
for c in (cpp, py):
    c.reset(q)
# the two laws agree
assert np.allclose(cpp.update(0.0, q, qd, ref)[0], py.update(0.0, q, qd, ref)[0], rtol=1e-14)

c_ns = median(lambda: robosmc.time_update(cpp, 0.0, q, qd, ref, CALLS)[0])


def from_python(ctrl, calls):
    # increasing sample times: a repeated one would only time the guard that holds it
    update, t = ctrl.update, from_python.t
    start = time.perf_counter_ns()
    for _ in range(calls):
        t += 1.0
        update(t, q, qd, ref)
    elapsed = time.perf_counter_ns() - start
    from_python.t = t
    return elapsed / calls


from_python.t = 1e6  # after every time time_update used


b_ns = median(lambda: from_python(cpp, CALLS // 4))
py_in_cpp_loop_ns = median(lambda: robosmc.time_update(py, 0.0, q, qd, ref, CALLS // 10)[0])

scenario = {"name": "overhead", "plant": PLANAR2, "initial_state": {"q": [-np.pi / 2, 0.0]},
            "trajectory": {"type": "quintic", "q1": [0.0, np.pi / 2], "t0": 0.5, "duration": 2.0},
            "sample_time": 1e-3, "duration": DURATION, "integrator": {"type": "rk4"},
            "seed": 1, "controllers": [{"name": "pd", "type": "pd", "kp": KP, "kd": KD}]}
sc = robosmc.Scenario(scenario)
samples = sc.samples
c_run = sc.controller("pd")


def run_ns(ctrl):
    start = time.perf_counter_ns()
    r = robosmc.run(sc, ctrl)
    assert r.status == "ok"
    return (time.perf_counter_ns() - start) / samples


cpp_sample_ns = median(lambda: run_ns(c_run))

# the same two C++ figures for a heavier law: FFOTSMCSPO (fractional operators, the SPO)
spo = robosmc.FfotsmcSpo(model)
spo.reset(q)
spo_c_ns = median(lambda: robosmc.time_update(spo, 0.0, q, qd, ref, CALLS // 10)[0])
spo_b_ns = median(lambda: from_python(spo, CALLS // 10))
py_sample_ns = median(lambda: run_ns(py))

print(f"robosmc {robosmc.__version__}, PD on planar_arm(2), medians of {REPEATS}"
      f"{' (--quick)' if QUICK else ''}")
print(f"(c) C++ update() in a C++ loop:                 {c_ns:10.1f} ns per call")
print(f"(b) C++ update() called from Python:            {b_ns:10.1f} ns per call "
      f"(+{b_ns - c_ns:.1f} ns)")
print(f"(a) Python update() called from the C++ loop:   {py_in_cpp_loop_ns:10.1f} ns per call "
      f"(+{py_in_cpp_loop_ns - c_ns:.1f} ns)")
print(f"    ffotsmc_spo: C++ loop {spo_c_ns:8.1f} ns, from Python {spo_b_ns:8.1f} ns per call "
      f"(+{spo_b_ns - spo_c_ns:.1f} ns)")
print(f"    simulator, C++ pd:        {cpp_sample_ns:10.1f} ns per sample ({samples} samples, rk4)")
print(f"    simulator, Python pd:     {py_sample_ns:10.1f} ns per sample "
      f"(+{py_sample_ns - cpp_sample_ns:.1f} ns per update)")
