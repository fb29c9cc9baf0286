"""Electrical power system (paper Fig. 6, Table 3; issue 4), analytic partials throughout.

Architecture: battery (1000 V open circuit, R sized for 0.944 at design) -> battery breaker -> DC bus
-> n = 4 identical rotor branches in parallel, each: breaker -> 5 m copper cable -> motor driver
(inverter) -> motor -> gearbox/shaft (not here).

Elements (one per file):

- :class:`Battery` (battery.py): Thevenin pack; chemical/terminal power, heat, C-rate, smooth-max mass.
- :class:`Breaker` (breaker.py): series resistance sized for 0.995 at design; 250 kW/kg.
- :class:`Cable` (cable.py): copper conductor, area from a current density, mass with insulation.
- :class:`MotorDriver` (motor_driver.py), :class:`Motor` (motor.py): fixed + linear + quadratic losses
  calibrated to 0.95 / 0.96 at the rating; 9 / 13 kW/kg.
- :class:`DCBus` (dc_bus.py): implicit; bus voltage and per-unit current (Newton).
- :class:`ElectricalRatings` (ratings.py): design-point ratings of every element.
- :class:`ElectricalTotals` (totals.py): sums of losses and masses.

Groups: :class:`ElectricalSizing` (design instance: ratings and masses), :class:`ElectricalPerformance`
(``num_nodes`` mission points, ratings as inputs, ``RATING_NAMES``) and :class:`ElectricalSystem`
(both, ratings connected explicitly).
"""

from .battery import Battery
from .breaker import Breaker
from .cable import Cable
from .dc_bus import DCBus
from .motor import Motor
from .motor_driver import MotorDriver
from .performance import CONFIG_INPUTS, SIZING_OUTPUTS, ElectricalPerformance
from .ratings import RATING_NAMES, ElectricalRatings
from .sizing import ElectricalSizing
from .system import ElectricalSystem
from .totals import ElectricalTotals

__all__ = [
    "Battery",
    "Breaker",
    "Cable",
    "DCBus",
    "Motor",
    "MotorDriver",
    "ElectricalRatings",
    "ElectricalTotals",
    "ElectricalPerformance",
    "ElectricalSizing",
    "ElectricalSystem",
    "RATING_NAMES",
    "CONFIG_INPUTS",
    "SIZING_OUTPUTS",
]
