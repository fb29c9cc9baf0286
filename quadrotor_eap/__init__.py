"""quadrotor-eap: equation-oriented OpenMDAO model of NASA's six-passenger parallel-hybrid quadrotor
powertrain and its liquid-cooled thermal management system (TMS).

Reproduces and extends "Development and Integration of a Thermal Management Simulation for a
Quadrotor Parallel Hybrid Propulsion System" (NPSS). See README.md.
"""

__version__ = "0.1.0"

from importlib.resources import files as _files
from pathlib import Path as _Path


def maps_path(name: str) -> _Path:
    """Path of a data file shipped in ``maps/`` (installed as ``quadrotor_eap.maps``), or ``name``
    itself when it is an existing file path. Raises ``FileNotFoundError`` naming both places."""
    p = _Path(name)
    if p.is_file():
        return p
    cand = _Path(str(_files("quadrotor_eap.maps").joinpath(name)))
    if cand.is_file():
        return cand
    raise FileNotFoundError(f"map/data file {name!r} not found (looked in the working directory and {cand.parent})")
