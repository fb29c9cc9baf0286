"""Fuel and battery masses of the energy storage, and the mass the fixed powertrain weight leaves."""
from __future__ import annotations

import numpy as np
import openmdao.api as om


__all__ = ["EnergyStorageMass"]


class EnergyStorageMass(om.ExplicitComponent):
    """Fuel and battery masses needed for the mission, and the mass the fixed weight leaves for them.

    Paper Sec. IV.B (fixed powertrain weight 2524 lbm = gearboxes + electrical + TMS + engine + fuel +
    battery; MODEL_NOTES.md sec. 2). The fuel mass is the mission fuel; the battery mass stores the
    energy drawn within its usable window, so both are exhausted exactly at the end of the reserve::

        fuel_mass        = fuel_used
        battery_capacity = battery_energy_used / battery_usable_fraction
        battery_mass     = battery_capacity / battery_specific_energy
        storage_mass_needed    = fuel_mass + battery_mass
        storage_mass_available = fixed_powertrain_weight - hardware_mass

    Inputs
    ------
    fuel_used : float  [lbm]                        mission fuel (flights + reserve)
    battery_energy_used : float  [kW*h]             mission energy drawn from the battery
    battery_specific_energy : float  [W*h/kg]       pack specific energy (full capacity)
    battery_usable_fraction : float  [-]            usable fraction of the capacity
    fixed_powertrain_weight : float  [lbm]
    hardware_mass : float  [lbm]                    gearboxes + electrical + TMS + engine

    Outputs
    -------
    fuel_mass : float  [lbm]
    battery_mass : float  [lbm]
    battery_capacity : float  [kW*h]                full (nameplate) capacity
    storage_mass_needed : float  [lbm]
    storage_mass_available : float  [lbm]
    """

    def setup(self):
        self.add_input("fuel_used", val=0.0, units="lbm")
        self.add_input("battery_energy_used", val=0.0, units="kW*h")
        self.add_input("battery_specific_energy", val=400.0, units="W*h/kg")
        self.add_input("battery_usable_fraction", val=1.0)
        self.add_input("fixed_powertrain_weight", val=2524.0, units="lbm")
        self.add_input("hardware_mass", val=0.0, units="lbm")
        self.add_output("fuel_mass", val=0.0, units="lbm")
        self.add_output("battery_mass", val=0.0, units="lbm")
        self.add_output("battery_capacity", val=0.0, units="kW*h")
        self.add_output("storage_mass_needed", val=0.0, units="lbm")
        self.add_output("storage_mass_available", val=2524.0, units="lbm")
        self._k = om.convert_units(1.0, "kW*h/lbm", "W*h/kg")   # lbm per (kW*h) / (W*h/kg)
        self.declare_partials("fuel_mass", "fuel_used", val=1.0)
        self.declare_partials("storage_mass_needed", "fuel_used", val=1.0)
        for out in ("battery_mass", "storage_mass_needed"):
            self.declare_partials(out, ["battery_energy_used", "battery_specific_energy", "battery_usable_fraction"])
        self.declare_partials("battery_capacity", ["battery_energy_used", "battery_usable_fraction"])
        self.declare_partials("storage_mass_available", "fixed_powertrain_weight", val=1.0)
        self.declare_partials("storage_mass_available", "hardware_mass", val=-1.0)

    def compute(self, inputs, outputs):
        e, u = inputs["battery_specific_energy"], inputs["battery_usable_fraction"]
        if np.real(e) <= 0.0:
            raise om.AnalysisError(f"{self.pathname}: battery_specific_energy must be > 0, got {np.real(e)}")
        if not 0.0 < np.real(u) <= 1.0:
            raise om.AnalysisError(f"{self.pathname}: battery_usable_fraction must be in (0, 1], got {np.real(u)}")
        cap = inputs["battery_energy_used"] / u
        mb = self._k * cap / e
        outputs["fuel_mass"] = inputs["fuel_used"]
        outputs["battery_capacity"] = cap
        outputs["battery_mass"] = mb
        outputs["storage_mass_needed"] = inputs["fuel_used"] + mb
        outputs["storage_mass_available"] = inputs["fixed_powertrain_weight"] - inputs["hardware_mass"]

    def compute_partials(self, inputs, J):
        E, e, u = inputs["battery_energy_used"], inputs["battery_specific_energy"], inputs["battery_usable_fraction"]
        k = self._k
        J["battery_capacity", "battery_energy_used"] = 1.0 / u
        J["battery_capacity", "battery_usable_fraction"] = -E / u ** 2
        for out in ("battery_mass", "storage_mass_needed"):
            J[out, "battery_energy_used"] = k / (u * e)
            J[out, "battery_specific_energy"] = -k * E / (u * e ** 2)
            J[out, "battery_usable_fraction"] = -k * E / (u ** 2 * e)
