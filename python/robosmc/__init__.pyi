# Type stubs of the robosmc package (python/robosmc/__init__.py): robosmc._core's names, and the
# named controller classes, one per registered controller type (tests/python/test_api.py checks
# this list against robosmc.controller_types()). Calling one returns a robosmc.Controller.
from os import PathLike
from typing import Any, Optional, Union

from ._core import *  # noqa: F401,F403
from ._core import Controller, Model

load_scenario = Scenario  # noqa: F405

CONTROLLER_CLASSES: dict[str, type]

def class_name(type_name: str) -> str: ...

class ZeroTorque:
    """The 'zero_torque' controller (robosmc list zero_torque): ZeroTorque(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class Pd:
    """The 'pd' controller (robosmc list pd): Pd(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class ComputedTorque:
    """The 'computed_torque' controller (robosmc list computed_torque): ComputedTorque(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class SuperTwisting:
    """The 'super_twisting' controller (robosmc list super_twisting): SuperTwisting(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class AdaptiveSuperTwisting:
    """The 'adaptive_super_twisting' controller (robosmc list adaptive_super_twisting): AdaptiveSuperTwisting(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class BoundaryLayerSmc:
    """The 'boundary_layer_smc' controller (robosmc list boundary_layer_smc): BoundaryLayerSmc(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class AdaptiveSmc:
    """The 'adaptive_smc' controller (robosmc list adaptive_smc): AdaptiveSmc(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class Switch:
    """The 'switch' controller (robosmc list switch): Switch(model, sample_time, base_dir, first={...}, then={...}, at=...)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class FfotsmcSpo:
    """The 'ffotsmc_spo' controller (robosmc list ffotsmc_spo): FfotsmcSpo(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class GalickiTsm:
    """The 'galicki_tsm' controller (robosmc list galicki_tsm): GalickiTsm(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class FirstOrderSmc:
    """The 'first_order_smc' controller (robosmc list first_order_smc): FirstOrderSmc(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class InnerLoopPd:
    """The 'inner_loop_pd' controller (robosmc list inner_loop_pd): InnerLoopPd(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class Ssosm:
    """The 'ssosm' controller (robosmc list ssosm): Ssosm(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...

class Issosm:
    """The 'issosm' controller (robosmc list issosm): Issosm(model, sample_time, base_dir, **keys)."""
    type_name: str
    def __new__(cls, model: Union[Model, dict[str, Any]], sample_time: float = 1e-3,
                base_dir: Optional[Union[str, PathLike[str]]] = None, **params: Any) -> Controller: ...
