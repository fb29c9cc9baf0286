"""Shaft power demand of the mission nodes."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["PowerDemand"]


class PowerDemand(om.ExplicitComponent):
    """Total rotor shaft power demanded at each node: the NDARC (Table 2) power times ``power_scale``.

    Paper Sec. III.A ("the powertrain simulation is run to the required power levels as described by
    the NDARC model") and Table 5 (design power sensitivity: every power request scaled)::

        shaft_power = power_scale * base_power

    Inputs
    ------
    base_power : float (num_nodes,)  [hp]   Table 1/2 demand of each node (``MissionProfile`` node power)
    power_scale : float  [-]                sensitivity factor (config ``power.power_scale``)

    Outputs
    -------
    shaft_power : float (num_nodes,)  [hp]

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("base_power", val=np.ones(nn), units="hp")
        self.add_input("power_scale", val=1.0)
        self.add_output("shaft_power", val=np.ones(nn), units="hp")
        ar = np.arange(nn)
        self.declare_partials("shaft_power", "base_power", rows=ar, cols=ar)
        self.declare_partials("shaft_power", "power_scale", rows=ar, cols=np.zeros(nn, dtype=int))

    def compute(self, inputs, outputs):
        if np.real(inputs["power_scale"]) <= 0.0:
            raise om.AnalysisError(f"{self.pathname}: power_scale must be > 0, got {np.real(inputs['power_scale'])}")
        outputs["shaft_power"] = inputs["power_scale"] * inputs["base_power"]

    def compute_partials(self, inputs, J):
        J["shaft_power", "base_power"] = inputs["power_scale"] * np.ones_like(inputs["base_power"])
        J["shaft_power", "power_scale"] = inputs["base_power"]
