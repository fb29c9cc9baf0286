"""FlowMatch: fixed-area flow compatibility (exhaust throat sized at the design point)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class FlowMatch(om.ExplicitComponent):
    """Flow compatibility of a fixed-area station (the exhaust throat), written as a ratio to the
    design so that the area never appears (a zero-size engine stays regular). With the exit mass
    flux ``G = W (1 + far) / A`` (``Nozzle.mass_flux``) and ``A`` fixed by the design point::

        flow_error = W_rel (1 + far) / (1 + far_des) * G_des / G - 1

    driven to 0 by the off-design Newton through the exhaust pressure ratio.

    Inputs
    ------
    W_rel : air flow / design (vector)
    far, far_des : fuel-air ratio, off design and design (vector)
    G, G_des : exit mass flux, off design and design (vector, lbm/(s*ft**2))

    Outputs
    -------
    flow_error : residual (vector)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        o = np.ones(nn)
        self.add_input("W_rel", val=o)
        self.add_input("far", val=0.02 * o)
        self.add_input("far_des", val=0.02 * o)
        self.add_input("G", val=10.0 * o, units="lbm/(s*ft**2)")
        self.add_input("G_des", val=10.0 * o, units="lbm/(s*ft**2)")
        self.add_output("flow_error", val=0.0 * o)
        th.declare_diag(self, "flow_error", ("W_rel", "far", "far_des", "G", "G_des"), nn)

    def _c(self, i):
        for n in ("G", "G_des"):
            if np.any(th.real(i[n]) <= 0.0):
                raise om.AnalysisError(f"{self.pathname}: input {n} = {th.real(i[n])} must be > 0")
        return (1.0 + i["far"]) / (1.0 + i["far_des"]) * i["G_des"] / i["G"]

    def compute(self, inputs, outputs):
        outputs["flow_error"] = inputs["W_rel"] * self._c(inputs) - 1.0

    def compute_partials(self, inputs, J):
        i = inputs
        c = self._c(i)
        q = i["W_rel"] * c
        J["flow_error", "W_rel"] = c
        J["flow_error", "far"] = q / (1.0 + i["far"])
        J["flow_error", "far_des"] = -q / (1.0 + i["far_des"])
        J["flow_error", "G"] = -q / i["G"]
        J["flow_error", "G_des"] = q / i["G_des"]
