"""Fluid properties: ideal-gas air / Jet-A combustion products (:mod:`.gas`, :class:`AirProperties`)
and the liquid coolant PGW30 from a table in ``maps/`` (:class:`CoolantProperties`,
:func:`coolant_props`, enthalpy :func:`coolant_enthalpy` and its inverse :func:`coolant_temperature`)."""

from . import gas
from .air import AirProperties
from .coolant import CoolantProperties, coolant_enthalpy, coolant_props, coolant_temperature
from .gas import PropertyRangeError

__all__ = [
    "gas",
    "AirProperties",
    "CoolantProperties",
    "coolant_props",
    "coolant_enthalpy",
    "coolant_temperature",
    "PropertyRangeError",
]
