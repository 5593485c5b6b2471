"""Ferrara & Incremona 2015, Table I setting on the COMAU SMART3 stand-in: every controller of
the bundled scenario, its RMS tracking error and chattering, as a table (the robosmc objects, run
from Python). Usage: python3 ferrara_table.py"""
import numpy as np

import robosmc

scenario = robosmc.Scenario(robosmc.bundled_path("scenarios/ferrara2015/comau_table1_held_noise.yaml"))
runs = robosmc.run(scenario)  # {controller: Result}, the C++ loop with the GIL released

print(f"{scenario.name}: {scenario.plant_name}, h = {scenario.sample_time} s, "
      f"{scenario.duration} s")
print(f"{'controller':<22}{'status':<10}{'rms|e| rad':>12}{'max|e| rad':>12}{'chatter Nm/s':>14}")
for name, r in runs.items():
    m = r.metrics
    print(f"{name:<22}{r.status:<10}{m['rms_norm']:>12.4e}{np.max(m['max_abs']):>12.4e}"
          f"{np.max(m['chattering']):>14.4e}")
best = min(runs, key=lambda n: runs[n].metrics["rms_norm"])
print(f"lowest rms|e|: {best}")
