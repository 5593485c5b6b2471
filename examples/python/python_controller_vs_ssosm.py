"""A control law written in Python, run by the C++ simulator on the COMAU SMART3 stand-in of
Ferrara & Incremona 2015 (Table I setting), beside the bundled SSOSM: computed torque on the
scenario's plant model plus a boundary-layer sliding term. Usage: python3
python_controller_vs_ssosm.py"""
import numpy as np

import robosmc


class BoundaryLayerCtc(robosmc.Controller):
    """tau = M(q) (qdd_d + lam edot + k sat(s / phi)) + C(q, qd) qd + g(q) + friction,
    s = edot + lam e, e = q_d - q: the model is a copy of the plant's (robosmc.Model)."""

    def __init__(self, model, lam=10.0, k=50.0, phi=0.05):
        super().__init__(model.dof, [f"s_{i + 1}" for i in range(model.dof)], "bl_ctc_python")
        self.model, self.lam, self.k, self.phi = model, lam, k, phi
        self.s = np.zeros(model.dof)

    def compute(self, t, q, qdot, ref):
        e, edot = ref.q - q, ref.qdot - qdot
        self.s = edot + self.lam * e
        v = ref.qddot + self.lam * edot + self.k * np.clip(self.s / self.phi, -1.0, 1.0)
        m = self.model
        return m.mass_matrix(q) @ v + m.bias(q, qdot) + m.friction(qdot)

    def signals(self):
        return self.s


file = robosmc.bundled_path("scenarios/ferrara2015/comau_table1_held_noise.yaml")
scenario = robosmc.Scenario(file, controllers=["ssosm"])
results = dict(robosmc.run(scenario))
results["bl_ctc_python"] = robosmc.run(scenario, BoundaryLayerCtc(scenario.model()))

print(f"{scenario.name} ({scenario.plant_name}), {scenario.samples} samples")
print(f"{'controller':<16}{'status':<10}{'rms|e| rad':>12}{'final|e| rad':>14}{'chatter Nm/s':>14}")
for name, r in results.items():
    m = r.metrics
    print(f"{name:<16}{r.status:<10}{m['rms_norm']:>12.4e}{max(m['final_abs']):>14.4e}"
          f"{max(m['chattering']):>14.4e}")
