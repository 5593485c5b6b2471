"""The bindings' behaviour: closed forms, the CLI's messages, shape and dtype checks, numpy views
and their lifetime, Python controllers in the C++ simulator, the docstrings."""

import gc
import subprocess
import threading

import numpy as np
import pytest

import robosmc

from conftest import SOURCE_DIR

PLANAR2 = {"type": "planar_arm", "lengths": [1.0, 0.8], "masses": [2.0, 1.5],
           "torque_limit": [60.0, 30.0]}
BASICS = SOURCE_DIR / "scenarios" / "basics"


def short_scenario(duration=0.2, **controller):
    """The PD scenario of the basics, cut short (plumbing tests)."""
    sc = {"name": "short", "plant": PLANAR2, "initial_state": {"q": [-np.pi / 2, 0.0]},
          "trajectory": {"type": "quintic", "q1": [0.0, np.pi / 2], "t0": 0.0,
                         "duration": 1.0},
          "sample_time": 1e-3, "duration": duration, "seed": 1,
          "controllers": [{"name": "pd", "type": "pd", "kp": [400.0, 200.0],
                           "kd": [40.0, 20.0], **controller}]}
    return sc


# ---- controllers --------------------------------------------------------------------------

def test_pd_update_is_the_closed_form():
    model = robosmc.Model(PLANAR2)
    pd = robosmc.make_controller("pd", {"kp": [400.0, 200.0], "kd": [40.0, 20.0]}, model=model)
    pd.reset([0.1, -0.2])
    q, qd = np.array([0.1, -0.2]), np.array([0.3, 0.4])
    ref = robosmc.Reference([0.5, 0.25], [1.0, -1.0])
    tau, status = pd.update(0.0, q, qd, ref)
    assert status == robosmc.Status.ok
    np.testing.assert_allclose(tau, [400 * 0.4 + 40 * 0.7, 200 * 0.45 + 20 * -1.4], rtol=1e-15)
    # the reference as a tuple, and q_d alone (derivatives zero)
    tau2, _ = pd.update(0.001, q, qd, ([0.5, 0.25], [1.0, -1.0]))
    assert np.array_equal(tau, tau2)
    tau3, _ = pd.update(0.002, q, qd, [0.5, 0.25])
    np.testing.assert_allclose(tau3, [400 * 0.4 - 40 * 0.3, 200 * 0.45 - 20 * 0.4], rtol=1e-15)


def test_gravity_compensation_adds_the_models_gravity():
    model = robosmc.Model(PLANAR2)
    plain = robosmc.Pd(model, kp=100.0, kd=0.0)
    grav = robosmc.Pd(model, kp=100.0, kd=0.0, gravity_compensation=True)
    q = np.array([0.3, -0.6])
    for c in (plain, grav):
        c.reset(q)
    a, _ = plain.update(0.0, q, [0, 0], [0.4, -0.5])
    b, _ = grav.update(0.0, q, [0, 0], [0.4, -0.5])
    np.testing.assert_allclose(b - a, model.gravity(q), rtol=1e-12, atol=1e-12)


def test_named_classes_and_isinstance():
    model = robosmc.Model(PLANAR2)
    c = robosmc.FfotsmcSpo(model)
    assert isinstance(c, robosmc.Controller) and isinstance(c, robosmc.FfotsmcSpo)
    assert not isinstance(c, robosmc.Pd)
    assert c.type == "ffotsmc_spo" and c.dof == 2
    assert len(c.signal_names) > 0 and c.signals().shape == (len(c.signal_names),)
    assert set(robosmc.CONTROLLER_CLASSES) == {t["type"] for t in robosmc.controller_types()}


def test_help_shows_the_cli_key_table(cli):
    listed = subprocess.run([cli, "list", "ffotsmc_spo"], check=True, capture_output=True,
                            text=True).stdout
    doc = robosmc.FfotsmcSpo.__doc__
    table = [line for line in listed.splitlines() if not line.startswith("  (also:")]
    for line in table:
        assert line in doc, line
    import pydoc
    text = pydoc.render_doc(robosmc.FfotsmcSpo, renderer=pydoc.plaintext)
    assert "eta" in text and "1/s" in text  # a parameter and its unit


def test_bad_parameter_is_the_registrys_message():
    model = robosmc.Model(PLANAR2)
    with pytest.raises(robosmc.ScenarioError, match=r"phi = 0 must be > 0") as e:
        robosmc.make_controller("boundary_layer_smc", {"phi": 0}, model=model)
    assert isinstance(e.value, ValueError)
    with pytest.raises(ValueError, match=r"kp\[1\] = -1 must be > 0"):
        robosmc.Pd(model, kp=[1.0, -1.0])
    with pytest.raises(ValueError, match=r"unknown key 'kpp'|kpp"):
        robosmc.Pd(model, kpp=1.0)
    with pytest.raises(ValueError, match=r"no controller type 'pdd' \(known: .*pd"):
        robosmc.make_controller("pdd", {}, model=model)


def test_scenario_errors_are_the_clis_word_for_word(cli, tmp_path):
    file = BASICS / "planar2_super_twisting.yaml"
    sets = ["controllers.sta_implicit.k1=15", "controllers.sta_implicit.k2=[110,300]"]
    cmd = [cli, "run", str(file), "--out", str(tmp_path / "o")]
    for s in sets:
        cmd += ["--set", s]
    err = subprocess.run(cmd, capture_output=True, text=True)
    assert err.returncode == 2
    with pytest.raises(robosmc.ScenarioError) as e:
        robosmc.Scenario(file, overrides=sets)
    assert "robosmc: " + str(e.value) == err.stderr.strip()
    assert "k2[0] = 110 must be > 117.013888889" in str(e.value)


def test_scenario_dict_errors_name_the_key():
    sc = short_scenario()
    sc["sample_time"] = -1.0
    with pytest.raises(robosmc.ScenarioError, match=r"sample_time = -1 must be > 0"):
        robosmc.Scenario(sc)
    sc = short_scenario()
    sc["controllers"][0]["kd"] = [1.0, 2.0, 3.0]
    with pytest.raises(robosmc.ScenarioError, match=r"^<scenario dict>: controllers\[0\]\.kd: expected 2 values \(one per joint\) or one number, got 3$"):
        robosmc.Scenario(sc)
    with pytest.raises(TypeError, match=r"scenario.plant.lengths\[0\]: cannot be written as YAML"):
        robosmc.Scenario({**short_scenario(), "plant": {**PLANAR2, "lengths": [object(), 1]}})


# ---- shapes and dtypes ------------------------------------------------------------------

@pytest.mark.parametrize("q", [[0.0], [0.0, 0.0, 0.0], [[0.0, 0.0]], np.zeros((2, 1)), 1.0])
def test_wrong_shape_is_a_value_error(q):
    pd = robosmc.Pd(robosmc.Model(PLANAR2))
    with pytest.raises(ValueError, match=r"q: expected shape \(2,\)"):
        pd.update(0.0, q, [0.0, 0.0], [0.0, 0.0])


@pytest.mark.parametrize("q", [np.array([1j, 0]), ["a", "b"], np.array([None, None]),
                               [{"x": 1}, 2]])
def test_wrong_dtype_is_a_value_error(q):
    pd = robosmc.Pd(robosmc.Model(PLANAR2))
    with pytest.raises(ValueError, match=r"q: "):
        pd.update(0.0, q, [0.0, 0.0], [0.0, 0.0])


def test_model_checks_shapes_and_accepts_array_likes():
    m = robosmc.Model(PLANAR2)
    with pytest.raises(ValueError, match=r"q: expected shape \(2,\), got \(3,\)"):
        m.mass_matrix([0.0, 0.0, 0.0])
    a = m.mass_matrix(np.array([0.1, 0.2], dtype=np.float32))  # converted
    b = m.mass_matrix([0.1, 0.2])
    assert a.shape == (2, 2) and not np.array_equal(a, b)  # float32 rounding of q
    c = m.mass_matrix(np.array([0.1, 0.2, 9.0])[:2])  # a view, any strides
    assert np.array_equal(b, c)
    c = m.mass_matrix(np.array([0.1, 5.0, 0.2])[::2])
    assert np.array_equal(b, c)


def test_model_dynamics_are_consistent():
    m = robosmc.Model(PLANAR2)
    q, qd, tau = np.array([0.3, -0.7]), np.array([1.2, -0.4]), np.array([5.0, -2.0])
    M = m.mass_matrix(q)
    assert np.allclose(M, M.T) and np.all(np.linalg.eigvalsh(M) > 0)
    qdd = m.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(M @ qdd + m.coriolis(q, qd) + m.gravity(q) + m.friction(qd), tau,
                               rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(m.inverse_dynamics(q, qd, qdd), tau, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(m.bias(q, qd), m.coriolis(q, qd) + m.gravity(q), atol=1e-12)
    np.testing.assert_allclose(m.coriolis(q, qd), m.coriolis_matrix(q, qd) @ qd, atol=1e-12)
    # Mdot - 2C is skew-symmetric: along qd, d/dt M = sum_k dM/dq_k qd_k (central difference)
    h = 1e-6
    Mdot = (m.mass_matrix(q + h * qd) - m.mass_matrix(q - h * qd)) / (2 * h)
    N = Mdot - 2 * m.coriolis_matrix(q, qd)
    np.testing.assert_allclose(N, -N.T, atol=1e-6)


def test_mjcf_model_loads_and_matches_the_analytic_arm():
    m = robosmc.Model.load(SOURCE_DIR / "robots" / "planar2.xml")
    assert m.dof == 2
    q = np.array([0.3, -0.7])
    np.testing.assert_allclose(m.mass_matrix(q), robosmc.Model(PLANAR2).mass_matrix(q),
                               rtol=1e-6)
    with pytest.raises(ValueError):
        robosmc.Model.load(SOURCE_DIR / "robots" / "no_such_file.xml")


# ---- estimators and fractional operators -------------------------------------------------

def test_gl_first_order_is_the_backward_difference():
    h = 1e-3
    gl = robosmc.GrunwaldLetnikov(order=1.0, sample_time=h, terms=10)
    assert np.allclose(gl.weights[:3], [1.0, -1.0, 0.0])
    x = np.sin(np.arange(100) * h * 7.0)
    y = gl.apply(x)
    np.testing.assert_allclose(y[1:], np.diff(x) / h, rtol=1e-9)


def test_gl_half_derivative_of_t_and_the_fast_operator():
    # D^0.5 t = t^0.5 / Gamma(1.5)
    h, N = 1e-3, 2000
    t = np.arange(N) * h
    full = robosmc.GrunwaldLetnikov(order=0.5, sample_time=h, max_duration=N * h)
    fast = robosmc.SoeOperator(order=0.5, sample_time=h, tolerance=1e-8, max_history=N)
    yf, ys = full.apply(t), fast.apply(t)
    exact = np.sqrt(t[-1]) / 0.886226925452758
    assert abs(yf[-1] - exact) < 1e-3 * exact
    np.testing.assert_allclose(ys, yf, rtol=1e-6, atol=1e-9)
    # the vectorised apply is update() sample by sample
    g2 = robosmc.GrunwaldLetnikov(order=0.5, sample_time=h, max_duration=N * h)
    assert all(g2.update(v) == yf[k] for k, v in enumerate(t[:50]))
    with pytest.raises(ValueError, match=r"order"):
        robosmc.GrunwaldLetnikov(order=20.0)
    with pytest.raises(ValueError, match=r"x: expected shape \(n,\), got \(2, 2\)"):
        full.apply(np.zeros((2, 2)))


def test_levant_differentiator_is_exact_on_polynomials():
    h = 1e-3
    d = robosmc.LevantDifferentiator(order=2, lipschitz=1.0, sample_time=h)
    t = np.arange(3000) * h
    f = 0.5 * t ** 2 + t
    d.reset(f[0], [f[0], 1.0, 1.0])
    z = d.apply(f)
    assert z.shape == (3000, 3)
    np.testing.assert_allclose(z[-1, :2], [f[-1], t[-1] + 1.0], rtol=2e-6)
    assert abs(z[-1, 2] - 1.0) < 5e-3  # f'' = 1
    # apply() is update() sample by sample
    d2 = robosmc.LevantDifferentiator(order=2, lipschitz=1.0, sample_time=h)
    d2.reset(f[0], [f[0], 1.0, 1.0])
    for k in range(100):
        assert d2.update(f[k]) == robosmc.Status.ok
        assert [d2.z(i) for i in range(3)] == list(z[k])
    with pytest.raises(robosmc.ValidationError, match=r"lipschitz"):
        robosmc.LevantDifferentiator(lipschitz=-1.0)


def test_spo_estimates_a_constant_perturbation():
    # the SPO's plant x1'' = eta ubar + psi; with ubar = 0 and psi = 2: psi_hat -> 2
    h = 1e-3
    o = robosmc.SlidingPerturbationObserver(sample_time=h)
    o.reset(0.0)
    t = np.arange(5000) * h
    est = o.apply(0.5 * 2.0 * t ** 2, np.zeros_like(t))
    assert est.shape == (5000, 3)
    assert est[-1, 2] == o.psi_hat
    assert abs(o.psi_hat - 2.0) < 1e-3
    np.testing.assert_allclose(est[-1, 0], 0.5 * 2.0 * t[-1] ** 2, rtol=1e-6)
    with pytest.raises(ValueError, match=r"feed = 'cubic' must be one of hold, linear, quadratic"):
        robosmc.SlidingPerturbationObserver(feed="cubic")


def test_trajectory_from_a_dict():
    tr = robosmc.Trajectory({"type": "quintic", "q1": [1.0, 2.0], "t0": 0.0, "duration": 2.0},
                            [0.0, 0.0])
    assert tr.dof == 2 and tr.duration == 2.0
    r = tr.evaluate(1.0)
    np.testing.assert_allclose(r.q, [0.5, 1.0], rtol=1e-14)
    q, qd, qdd, qddd = tr.sample(np.linspace(0, 2, 5))
    assert q.shape == (5, 2) and np.allclose(q[-1], [1, 2]) and np.allclose(qd[0], 0)
    with pytest.raises(robosmc.ScenarioError, match=r"duration"):
        robosmc.Trajectory({"type": "quintic", "q1": [1.0, 2.0], "duration": -1.0}, [0, 0])


# ---- runs, results, views ----------------------------------------------------------------

def test_result_views_share_the_log_and_outlive_the_result():
    sc = robosmc.Scenario(short_scenario())
    result = robosmc.run(sc)["pd"]
    n = result.samples
    assert n == 200 and result.t.shape == (n,) and result.q.shape == (n, 2)
    data = result.data
    for name in ("t", "q", "q_d", "e", "tau", "signals"):
        a = getattr(result, name)
        assert a.size == 0 or np.shares_memory(a, data), name  # a view, not a copy
        assert not a.flags.writeable, name
    assert np.array_equal(result.q[:, 1], result.column("q_2"))
    assert np.array_equal(result.e, result.q_d - result.q)  # e = q_d - q, the same bits
    np.testing.assert_allclose(np.diff(result.t), 1e-3, rtol=1e-9)
    q, t = result.q, result.t
    copy = q.copy()
    del result, data, sc
    gc.collect()
    junk = [np.ones(10000) for _ in range(50)]  # reuse freed memory, if any was freed
    assert np.array_equal(q, copy) and t[-1] == pytest.approx(0.199)
    del junk


def test_metrics_of_the_arrays_equal_the_runs():
    r = robosmc.run(robosmc.Scenario(short_scenario()))["pd"]
    m = robosmc.compute_metrics(r.t, r.e, r.tau, r.sample_time)
    for key in ("rms_norm", "control_energy"):
        assert m[key] == pytest.approx(r.metrics[key], rel=1e-12)
    for key in ("mae", "max_abs", "final_abs", "chattering"):
        np.testing.assert_allclose(m[key], r.metrics[key], rtol=1e-12)
    assert r.metrics["rms_norm"] == pytest.approx(np.sqrt(np.mean(np.sum(r.e ** 2, axis=1))),
                                                  rel=1e-12)
    with pytest.raises(ValueError, match=r"tau: expected shape \(200, 2\)"):
        robosmc.compute_metrics(r.t, r.e, r.tau[:, :1], r.sample_time)


class PythonPd(robosmc.Controller):
    """tau = kp (q_d - q) + kd (qdot_d - qdot), in Python."""

    def __init__(self, kp, kd):
        super().__init__(2, ["e_1"], "python_pd")
        self.kp, self.kd = np.asarray(kp), np.asarray(kd)
        self.resets = 0
        self.e = np.zeros(2)

    def do_reset(self, q0, qdot0, t0):
        self.resets += 1

    def compute(self, t, q, qdot, ref):
        self.e = ref.q - q
        return self.kp * self.e + self.kd * (ref.qdot - qdot)

    def signals(self):
        return [self.e[0]]


def test_python_controller_runs_in_the_simulator():
    sc = robosmc.Scenario(short_scenario(duration=0.5))
    cpp = robosmc.run(sc)["pd"]
    py_pd = PythonPd([400.0, 200.0], [40.0, 20.0])
    ours = robosmc.run(sc, py_pd)
    assert py_pd.resets == 1 and ours.controller == "python_pd"
    assert ours.signal_names == ["e_1"]
    np.testing.assert_allclose(ours.signals[:, 0], ours.e[:, 0], rtol=0, atol=0)
    np.testing.assert_allclose(ours.tau, cpp.tau, rtol=1e-12, atol=1e-9)
    assert ours.metrics["rms_norm"] == pytest.approx(cpp.metrics["rms_norm"], rel=1e-9)


def test_python_controller_exceptions_surface():
    class Broken(robosmc.Controller):
        def __init__(self):
            super().__init__(2)
            self.calls = 0

        def compute(self, t, q, qdot, ref):
            self.calls += 1
            if self.calls == 3:
                raise ZeroDivisionError("law broke at call 3")
            return np.zeros(2)

    sc = robosmc.Scenario(short_scenario())
    b = Broken()
    with pytest.raises(ZeroDivisionError, match="call 3"):
        robosmc.run(sc, b)
    assert b.calls == 3  # not called again once it raised

    class WrongSize(robosmc.Controller):
        def __init__(self):
            super().__init__(2)

        def compute(self, t, q, qdot, ref):
            return np.zeros(3)

    with pytest.raises(ValueError, match=r"compute\(\)'s tau: expected shape \(2,\)"):
        robosmc.run(sc, WrongSize())

    class NoLaw(robosmc.Controller):
        def __init__(self):
            super().__init__(2)

    with pytest.raises(TypeError, match="must define compute"):
        robosmc.run(sc, NoLaw())
    with pytest.raises(ValueError, match="dof 3 is not the scenario's 2"):
        robosmc.run(sc, robosmc.Pd(robosmc.Model({"type": "planar_arm",
                                                  "lengths": [1, 1, 1], "masses": [1, 1, 1]})))


def test_run_releases_the_gil():
    sc = robosmc.Scenario(BASICS / "panda_computed_torque_via_points.yaml")  # about 0.4 s
    done = threading.Event()
    ticks = 0

    def work():
        robosmc.run(sc)
        done.set()

    th = threading.Thread(target=work)
    th.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    th.join()
    assert ticks > 20  # the main thread ran while the C++ loop did


# ---- campaigns and the install ------------------------------------------------------------

def test_campaign_writes_the_clis_statistics(cli, tmp_path):
    file = tmp_path / "c.yaml"
    file.write_text(f"""name: py_campaign
scenario: {BASICS / 'planar2_pd_vs_computed_torque.yaml'}
seed: 1
draws: 3
vary:
  - key: controllers.pd.kp
    set: {{uniform: [300.0, 500.0]}}
""")
    subprocess.run([cli, "campaign", str(file), "--out", str(tmp_path / "cli"), "--quiet"],
                   check=True)
    path = robosmc.campaign(file, tmp_path / "py", jobs=2)
    import json
    ours = json.loads(open(path).read())
    theirs = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert ours == theirs  # statistics, comparisons, per dimension: every number
    with pytest.raises(robosmc.ScenarioError, match=r"campaign.sqlite: exists already"):
        robosmc.campaign(file, tmp_path / "py")


def test_tune_writes_the_clis_result(cli, tmp_path):
    import json
    scenario = BASICS / "planar2_pd_vs_computed_torque.yaml"
    args = ["tune", str(scenario), "--controller", "pd", "--budget", "16", "--quiet"]
    subprocess.run([cli, *args, "--out", str(tmp_path / "cli")], check=True,
                   stdout=subprocess.DEVNULL)
    path = robosmc.tune(scenario, "pd", 16, tmp_path / "py", jobs=2)
    ours = json.loads(open(path).read())
    theirs = json.loads((tmp_path / "cli" / "tune.json").read_text())
    for key in ("gains", "start", "tuned", "convergence", "budget"):
        assert ours[key] == theirs[key]  # the same search, bit for bit (threads do not matter)
    with pytest.raises(robosmc.ScenarioError, match=r"--budget 0: must be in \[1, 1000000\]"):
        robosmc.tune(scenario, "pd", 0, tmp_path / "bad")


def test_cmake_install_puts_an_importable_package_under_the_prefix(tmp_path):
    import os
    import sys
    build = os.environ.get("ROBOSMC_BUILD_DIR")
    if not build:
        pytest.skip("ROBOSMC_BUILD_DIR not set (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix), "--component",
                    "Unspecified"], check=True, stdout=subprocess.DEVNULL)
    site = list(prefix.glob("lib/python3*/*-packages"))
    assert len(site) == 1 and (site[0] / "robosmc" / "__init__.py").is_file()
    code = ("import robosmc, sys; sc = robosmc.Scenario(robosmc.bundled_path("
            "'scenarios/basics/planar2_super_twisting.yaml')); r = robosmc.run(sc);"
            "print(robosmc.__file__); print(sorted(r))")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site[0])
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True, env=env, cwd=tmp_path).stdout
    assert out.splitlines()[0].startswith(str(site[0]))


def test_the_type_stubs_name_every_controller_class():
    import ast
    stub = SOURCE_DIR / "python" / "robosmc" / "__init__.pyi"
    classes = {n.name for n in ast.parse(stub.read_text()).body if isinstance(n, ast.ClassDef)}
    assert classes == {c.__name__ for c in robosmc.CONTROLLER_CLASSES.values()}
    core = ast.parse((SOURCE_DIR / "python" / "robosmc" / "_core.pyi").read_text())
    names = {n.name for n in core.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n in dir(robosmc._core) if not n.startswith("_")}
    assert public <= names | {"ArrayLike"}, public - names
