"""Thermal management system (paper Sec. II and III.B): map-based heat exchanger, coolant loads,
pump, air path, cooling loops (design and off design) and the TMS assembly.

Shared with the dynamic (time-domain) loops: ``real`` (the real part of a possibly complex-step
value), ``BTU_S_PER_KW`` (unit factor) and ``declare_coolant_table`` (the PGW30 property table
option of a coolant element).
"""

from ._common import BTU_S_PER_KW, declare_coolant_table, real
from .coolant_load import CoolantLoad
from .coolant_pump import CoolantPump
from .cooling_loop import MOTOR_LOOP, CoolingLoop, CoolingLoopDesign, CoolingLoopOffDesign, battery_loop_limits
from .duct import Duct
from .exhaust_nozzle import ExhaustNozzle
from .heat_exchanger import HeatExchanger, HeatExchangerCore, HeatExchangerSurface
from .inlet import Inlet
from .loop_closure import LoopClosure
from .puller_fan import PullerFan
from .temperature_limits import TemperatureLimits
from .tms import TMS, TMSTotals

__all__ = [
    "CoolantLoad",
    "CoolantPump",
    "CoolingLoop",
    "CoolingLoopDesign",
    "CoolingLoopOffDesign",
    "Duct",
    "ExhaustNozzle",
    "HeatExchanger",
    "HeatExchangerCore",
    "HeatExchangerSurface",
    "Inlet",
    "LoopClosure",
    "MOTOR_LOOP",
    "PullerFan",
    "TMS",
    "TMSTotals",
    "TemperatureLimits",
    "battery_loop_limits",
    "BTU_S_PER_KW",
    "declare_coolant_table",
    "real",
]
