"""robusthunt — robust hunting stability of high-speed trains.

Reproduces "Suspension Parameters Matching Design for Robust Hunting Stability of
High-speed Train": a 25-coordinate linear lateral model, the hunting stability index
ζ, the four robust indices of Table 1, and the design search of Sections 2.3–3.

Public interface (designs in the paper's units, speeds in km/h; every compute function takes
the model as ``setup=``, default ``None``: the default model)::

    load(name="physical")                               -> Setup (vehicle, hunting rule, index settings, Table 1)
    models                                              the named models (robusthunt.models: load, names, Setup)
    load_vehicle(path)                                  -> Vehicle (SI)
    hunting_zeta(designs, speed_kmh, conicity, *, setup=None)   -> ζ
    robust_indices(designs, setup=None)                 -> DataFrame
    critical_speed(designs, conicity, *, setup=None)    -> km/h
    wheelset_critical_speed(...)                        -> m/s
"""
from . import models  # rh.models.load(name) -> Setup; no model is "in use"
from .analysis.indices import robust_indices
from .analysis.models import Setup, load
from .model.stability import critical_speed, hunting_zeta, wheelset_critical_speed
from .model.vehicle import Vehicle, VehicleFileError, load_vehicle

__version__ = "0.1.0"
__all__ = ["load", "Setup", "models", "load_vehicle", "hunting_zeta", "robust_indices", "critical_speed",
           "wheelset_critical_speed", "Vehicle", "VehicleFileError", "__version__"]
