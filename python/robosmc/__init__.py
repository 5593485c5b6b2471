"""robosmc from Python: the library's C++ objects (controllers, models, differentiators, the
sliding perturbation observer, fractional operators, trajectories, metrics) and the app's
scenario loader, simulator runs and campaigns, through pybind11 (robosmc._core).

Nothing here re-implements a control law: every class is the C++ one, every validation the
CLI's (robosmc.ScenarioError / robosmc.ValidationError, both ValueError). docs/python.md has
the overview; help(robosmc.FfotsmcSpo) and the like list each controller's keys.

    import robosmc
    sc = robosmc.Scenario(robosmc.bundled_path("scenarios/basics/planar2_super_twisting.yaml"))
    runs = robosmc.run(sc)                 # {controller name: Result}
    r = runs["sta_implicit"]; r.t, r.e, r.tau, r.metrics["rms_norm"]
"""

import os as _os
from pathlib import Path as _Path

# An installed package (<prefix>/lib/pythonX.Y/dist-packages/robosmc) finds the bundled
# scenarios and robots in <prefix>/share/robosmc when nothing else says where they are
# (app/scenario/bundled_data.hpp reads ROBOSMC_DATA_DIR after the source tree).
if "ROBOSMC_DATA_DIR" not in _os.environ:
    for _up in (3, 4):
        _data = _Path(__file__).resolve().parents[_up] / "share" / "robosmc"
        if (_data / "scenarios").is_dir():
            _os.environ["ROBOSMC_DATA_DIR"] = str(_data)
            break

from ._core import (  # noqa: E402
    Controller,
    GrunwaldLetnikov,
    LevantDifferentiator,
    Model,
    Reference,
    Result,
    Scenario,
    ScenarioError,
    SlidingPerturbationObserver,
    SoeOperator,
    Status,
    Trajectory,
    ValidationError,
    __version__,
    bundled_path,
    campaign,
    compute_metrics,
    controller_types,
    gl_weights,
    key_table,
    make_controller,
    plant_types,
    run,
    time_update,
    trajectory_types,
    tune,
)

load_scenario = Scenario  # robosmc.load_scenario(path_or_dict, ...) reads as the CLI's loader


def class_name(type_name):
    """The class of a controller type: 'ffotsmc_spo' -> 'FfotsmcSpo'."""
    return "".join(part[:1].upper() + part[1:] for part in type_name.split("_"))


class _ControllerType(type):
    """The metaclass of the named controller classes: calling one builds the C++ controller of
    its type through make_controller (the registry's factory); isinstance checks the type."""

    def __call__(cls, model, sample_time=1e-3, base_dir=None, **params):
        return make_controller(cls.type_name, params, model=model, sample_time=sample_time,
                               base_dir=base_dir)

    def __instancecheck__(cls, obj):
        return isinstance(obj, Controller) and obj.type == cls.type_name


def _named_class(entry):
    t = entry["type"]
    doc = (
        f"{class_name(t)}(model, sample_time=1e-3, base_dir=None, **params) -> Controller\n\n"
        f"The '{t}' controller built by the registry's factory, as a scenario's\n"
        f"`controllers: - type: {t}` entry (the same validation; a bad value raises\n"
        f"robosmc.ScenarioError naming the key, index and rule). model: a robosmc.Model or a\n"
        f"plant dict (the nominal model); sample_time [s]; params: the keys below\n"
        f"(per-joint ones take a list or one number). As `robosmc list {t}` prints them:\n\n"
        + entry["table"]
    )
    return _ControllerType(class_name(t), (), {"type_name": t, "__doc__": doc,
                                               "__module__": __name__})


CONTROLLER_CLASSES = {}
for _entry in controller_types():
    _cls = _named_class(_entry)
    CONTROLLER_CLASSES[_entry["type"]] = _cls
    globals()[_cls.__name__] = _cls
del _entry, _cls

__all__ = [
    "Controller", "GrunwaldLetnikov", "LevantDifferentiator", "Model", "Reference", "Result",
    "Scenario", "ScenarioError", "SlidingPerturbationObserver", "SoeOperator", "Status",
    "Trajectory", "ValidationError", "bundled_path", "campaign", "compute_metrics",
    "controller_types", "gl_weights", "key_table", "load_scenario", "make_controller",
    "plant_types", "run", "time_update", "trajectory_types", "tune", "class_name",
    "CONTROLLER_CLASSES",
] + [c.__name__ for c in CONTROLLER_CLASSES.values()]
