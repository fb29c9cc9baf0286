"""Fluid properties: ideal-gas air / Jet-A combustion products (:mod:`.gas`, :class:`AirProperties`)
and the liquid coolant PGW30 from a table in ``maps/`` (:class:`CoolantProperties`,
:func:`coolant_props`)."""
from . import gas
from .air import AirProperties
from .coolant import CoolantProperties, coolant_props
from .gas import PropertyRangeError

__all__ = ["gas", "AirProperties", "CoolantProperties", "coolant_props", "PropertyRangeError"]
