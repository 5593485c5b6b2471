"""Galicki 2015, experiment 1 (EDDA stand-in): the terminal sliding-mode controller with the
implicit u_r and the first-order SMC baseline, their tracking errors and torques drawn with
matplotlib (Agg) into a PNG. Usage: python3 galicki_plot.py [OUT_DIR] (default: a temp dir)"""
import pathlib
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import robosmc  # noqa: E402

out_dir = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp())
scenario = robosmc.Scenario(robosmc.bundled_path("scenarios/galicki2015/experiment1.yaml"),
                            controllers=["tsm_implicit_exact", "first_order_smc"])
runs = robosmc.run(scenario)

fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
for name, r in runs.items():
    for j in range(r.dof):
        axes[0].semilogy(r.t, abs(r.e[:, j]) + 1e-12, label=f"{name} |e_{j + 1}|")
        axes[1].plot(r.t, r.tau[:, j], label=f"{name} tau_{j + 1}")
axes[0].set_ylabel("|e| [rad]")
axes[1].set_ylabel("tau [N m]")
axes[1].set_xlabel("t [s]")
for ax in axes:
    ax.legend(fontsize=7)
fig.suptitle(scenario.name)
png = out_dir / "galicki_experiment1.png"
fig.savefig(png, dpi=80)
for name, r in runs.items():
    print(f"{name}: rms|e| = {r.metrics['rms_norm']:.4e} rad, final |e| = "
          f"{max(r.metrics['final_abs']):.3e} rad")
print(f"wrote {png}")
