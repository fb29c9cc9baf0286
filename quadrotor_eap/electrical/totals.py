"""Bookkeeping sums of the electrical system (not a physical element)."""

import numpy as np
import openmdao.api as om

HEATS = (
    "battery_heat",
    "main_breaker_heat",
    "branch_breaker_heat",
    "cable_heat",
    "driver_heat_total",
    "motor_heat_total",
)
MASSES = ("motor_mass", "driver_mass", "cable_mass", "main_breaker_mass", "branch_breaker_mass")


class ElectricalTotals(om.ExplicitComponent):
    """Sums the element losses and masses.

    Options: ``num_nodes``.

    Inputs: ``battery_heat``, ``main_breaker_heat``, ``branch_breaker_heat``, ``cable_heat``,
    ``driver_heat_total``, ``motor_heat_total`` (kW, nn); ``motor_mass``, ``driver_mass``,
    ``cable_mass``, ``main_breaker_mass``, ``branch_breaker_mass`` (lbm); ``battery_chem_power`` (kW, nn).

    Outputs: ``heat_loss`` (kW, nn, every loss including the battery's); ``breaker_mass`` (lbm, all
    breakers); ``mass`` (lbm, electrical system without the battery); ``battery_power`` (kW, nn, the
    battery power used for energy: its chemical power, a copy under the integrator's name).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")

    def setup(self):
        nn = self.options["num_nodes"]
        ar = np.arange(nn)
        for name in HEATS:
            self.add_input(name, val=np.zeros(nn), units="kW")
        for name in MASSES:
            self.add_input(name, val=0.0, units="lbm")
        self.add_input("battery_chem_power", val=np.zeros(nn), units="kW")
        self.add_output("battery_power", val=np.zeros(nn), units="kW", desc="= battery chemical power")
        self.declare_partials("battery_power", "battery_chem_power", rows=ar, cols=ar, val=1.0)
        self.add_output("heat_loss", val=np.zeros(nn), units="kW", desc="all electrical losses")
        self.add_output("breaker_mass", val=0.0, units="lbm", desc="all breakers")
        self.add_output("mass", val=0.0, units="lbm", desc="electrical system without battery")
        for name in HEATS:
            self.declare_partials("heat_loss", name, rows=ar, cols=ar, val=1.0)
        self.declare_partials("mass", MASSES, val=1.0)
        self.declare_partials("breaker_mass", ["main_breaker_mass", "branch_breaker_mass"], val=1.0)

    def compute(self, inputs, outputs):
        outputs["heat_loss"] = sum(inputs[n] for n in HEATS)
        outputs["mass"] = sum(inputs[n] for n in MASSES)
        outputs["battery_power"] = inputs["battery_chem_power"]
        outputs["breaker_mass"] = inputs["main_breaker_mass"] + inputs["branch_breaker_mass"]
