"""How much of the TMS the vehicle carries and powers (paper Sec. IV.B's "TMS effect" study)."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["TMSAccounting"]


class TMSAccounting(om.ExplicitComponent):
    """TMS mass and power as counted by the vehicle: ``mass_counted = weight_factor * mass`` and
    ``power_counted = power_factor * power_draw``.

    Both factors are 1 for the model as built. The paper's Sec. IV.B compares the all-electric range
    with the TMS as modelled (32.5 nmi), with its weight neglected (33.7) and with the TMS neglected
    entirely (33.8): weight_factor = 0, then also power_factor = 0. Inputs, not options, so the same
    Problem runs all three.

    Inputs
    ------
    mass : lbm;  power_draw : (num_nodes,) kW;  weight_factor, power_factor : - in [0, 1]
    Outputs
    -------
    mass_counted : lbm;  power_counted : (num_nodes,) kW
    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("mass", val=0.0, units="lbm")
        self.add_input("power_draw", val=np.zeros(nn), units="kW")
        self.add_input("weight_factor", val=1.0)
        self.add_input("power_factor", val=1.0)
        self.add_output("mass_counted", val=0.0, units="lbm")
        self.add_output("power_counted", val=np.zeros(nn), units="kW")
        ar = np.arange(nn)
        self.declare_partials("mass_counted", ["mass", "weight_factor"])
        self.declare_partials("power_counted", "power_draw", rows=ar, cols=ar)
        self.declare_partials("power_counted", "power_factor", rows=ar, cols=np.zeros(nn, dtype=int))

    def compute(self, inputs, outputs):
        for f in ("weight_factor", "power_factor"):
            v = inputs[f][0]
            if not np.iscomplexobj(v) and not 0.0 <= v <= 1.0:
                raise om.AnalysisError(f"{self.msginfo}: {f} must be in [0, 1], got {v:g}")
        outputs["mass_counted"] = inputs["weight_factor"] * inputs["mass"]
        outputs["power_counted"] = inputs["power_factor"] * inputs["power_draw"]

    def compute_partials(self, inputs, J):
        J["mass_counted", "mass"] = inputs["weight_factor"]
        J["mass_counted", "weight_factor"] = inputs["mass"]
        J["power_counted", "power_draw"] = inputs["power_factor"]
        J["power_counted", "power_factor"] = inputs["power_draw"]
