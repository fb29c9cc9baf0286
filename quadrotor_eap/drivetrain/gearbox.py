"""Gearbox: torque-based gearbox weight and its efficiency loss."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

_KW_PER_HP = float(convert_units(1.0, "hp", "kW"))


class Gearbox(om.ExplicitComponent):
    """A set of ``n_units`` identical gearboxes sharing a rated power (paper Sec. III.A / IV.B:
    engine, motor and rotor gearboxes on the drive shaft; "gearbox weight changes little with
    changes in powertrain and is around 250 lbm").

    Weight, per gearbox, from its output torque (AFDD/RTL drive-system trend ``W ~ Q**0.8`` used in
    NDARC, paper ref. [13]); the coefficient is calibrated to the paper's ~250 lbm (DrivetrainConfig)::

        x = rated_power / (n_units * output_speed)                      [hp/rpm] ~ torque
        mass = n_units * k * ((x**2 + x_floor**2)**(e/2) - x_floor**e)

    (smooth, zero at zero torque, regular for a zero-size gearbox). Power flow through the set::

        power_out = efficiency * power_in,   heat_loss = (1 - efficiency) * power_in

    Gearbox cooling is not part of the TMS (paper Sec. III.B): ``heat_loss`` goes to the gearbox oil.

    Inputs
    ------
    rated_power : total rated (design) power through the set (hp)
    output_speed : output shaft speed (rpm)
    weight_coefficient : k (lbm), weight_exponent : e, weight_floor : x_floor (hp/rpm)
    power_in : power into the set (vector, hp), efficiency : (vector, in (0, 1])

    Outputs
    -------
    mass : total mass of the set (lbm)
    power_out : power out of the set (vector, hp)
    heat_loss : loss heat (vector, kW)

    Options
    -------
    num_nodes : number of operating points
    n_units : number of identical gearboxes in the set
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)
        self.options.declare("n_units", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("rated_power", val=100.0, units="hp")
        self.add_input("output_speed", val=6000.0, units="rpm")
        self.add_input("weight_coefficient", val=125.0, units="lbm")
        self.add_input("weight_exponent", val=0.8)
        self.add_input("weight_floor", val=1e-4, units="hp/rpm")
        self.add_input("power_in", val=np.ones(nn), units="hp")
        self.add_input("efficiency", val=0.98 * np.ones(nn))
        self.add_output("mass", val=10.0, units="lbm")
        self.add_output("power_out", val=np.ones(nn), units="hp")
        self.add_output("heat_loss", val=np.ones(nn), units="kW")
        self.declare_partials(
            "mass", ["rated_power", "output_speed", "weight_coefficient", "weight_exponent", "weight_floor"]
        )
        ar = np.arange(nn)
        for o in ("power_out", "heat_loss"):
            self.declare_partials(o, ["power_in", "efficiency"], rows=ar, cols=ar)

    def _mass_terms(self, i):
        n = self.options["n_units"]
        if np.real(i["rated_power"][0]) < 0.0:
            raise om.AnalysisError(f"{self.pathname}: input rated_power = {np.real(i['rated_power'])} hp must be >= 0")
        if np.real(i["output_speed"][0]) <= 0.0:
            raise om.AnalysisError(f"{self.pathname}: input output_speed must be > 0 rpm")
        x = i["rated_power"] / (n * i["output_speed"])
        f, e = i["weight_floor"], i["weight_exponent"]
        g = x**2 + f**2
        return n, x, f, e, g

    def compute(self, inputs, outputs):
        eff = inputs["efficiency"]
        if np.any(np.real(eff) <= 0.0) or np.any(np.real(eff) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input efficiency = {np.real(eff)} outside (0, 1]")
        n, x, f, e, g = self._mass_terms(inputs)
        outputs["mass"] = n * inputs["weight_coefficient"] * (g ** (e / 2.0) - f**e)
        outputs["power_out"] = eff * inputs["power_in"]
        outputs["heat_loss"] = (1.0 - eff) * inputs["power_in"] * _KW_PER_HP

    def compute_partials(self, inputs, J):
        n, x, f, e, g = self._mass_terms(inputs)
        k = inputs["weight_coefficient"]
        dm_dx = n * k * e * g ** (e / 2.0 - 1.0) * x
        J["mass", "rated_power"] = dm_dx / (n * inputs["output_speed"])
        J["mass", "output_speed"] = -dm_dx * x / inputs["output_speed"]
        J["mass", "weight_coefficient"] = n * (g ** (e / 2.0) - f**e)
        J["mass", "weight_exponent"] = n * k * (g ** (e / 2.0) * 0.5 * np.log(g) - f**e * np.log(f))
        J["mass", "weight_floor"] = n * k * e * (g ** (e / 2.0 - 1.0) * f - f ** (e - 1.0))
        J["power_out", "power_in"] = inputs["efficiency"]
        J["power_out", "efficiency"] = inputs["power_in"]
        J["heat_loss", "power_in"] = (1.0 - inputs["efficiency"]) * _KW_PER_HP
        J["heat_loss", "efficiency"] = -inputs["power_in"] * _KW_PER_HP
