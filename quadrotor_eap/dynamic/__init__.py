"""Dynamic (time-domain) thermal mission with thermal masses, paper Eq. 8 (issue 11)."""

from .backward_euler import BackwardEulerIntegrator
from .coolant_reservoir import CoolantReservoir
from .mission import (
    DynamicMission,
    DynamicResult,
    DynamicThermalMission,
    LoopSizing,
    SizedDesign,
    ThermalMissionHistory,
    build_history,
    simulate,
    simulate_with_thermostat,
    thermostat_schedule,
)
from .transient_cooling_loop import TransientCoolingLoop

__all__ = [
    "BackwardEulerIntegrator",
    "CoolantReservoir",
    "DynamicMission",
    "DynamicResult",
    "DynamicThermalMission",
    "LoopSizing",
    "SizedDesign",
    "ThermalMissionHistory",
    "TransientCoolingLoop",
    "build_history",
    "simulate",
    "simulate_with_thermostat",
    "thermostat_schedule",
]
