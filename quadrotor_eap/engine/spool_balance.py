"""SpoolBalance: power balance of a free gas-generator spool (free-turbine turboshaft)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class SpoolBalance(om.ExplicitComponent):
    """Gas-generator spool of a free-power-turbine turboshaft: its turbine drives only the compressor
    (Saravanamuttoo, Rogers & Cohen, *Gas Turbine Theory*, free-turbine engine; the spool speed is
    free), so per unit air mass::

        spool_error = eff_mech (1 + far) work_t / work_c - 1        (driven to 0 by the Newton)

    Inputs
    ------
    work_c : compressor work per unit air mass (vector, Btu/lbm)
    work_t : gas-generator turbine work per unit gas mass (vector, Btu/lbm)
    far : fuel-air ratio (vector)
    eff_mech : mechanical efficiency (vector)

    Outputs
    -------
    spool_error : residual (vector)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        o = np.ones(nn)
        self.add_input("work_c", val=120.0 * o, units="Btu/lbm")
        self.add_input("work_t", val=120.0 * o, units="Btu/lbm")
        self.add_input("far", val=0.02 * o)
        self.add_input("eff_mech", val=0.98 * o)
        self.add_output("spool_error", val=0.0 * o)
        th.declare_diag(self, "spool_error", ["work_c", "work_t", "far", "eff_mech"], nn)

    def compute(self, inputs, outputs):
        wc = inputs["work_c"]
        if np.any(th.real(wc) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: input work_c = {th.real(wc)} Btu/lbm must be > 0")
        outputs["spool_error"] = inputs["eff_mech"] * (1.0 + inputs["far"]) * inputs["work_t"] / wc - 1.0

    def compute_partials(self, inputs, J):
        wc, wt, f, em = (inputs[k] for k in ("work_c", "work_t", "far", "eff_mech"))
        J["spool_error", "work_c"] = -em * (1.0 + f) * wt / wc**2
        J["spool_error", "work_t"] = em * (1.0 + f) / wc
        J["spool_error", "far"] = em * wt / wc
        J["spool_error", "eff_mech"] = (1.0 + f) * wt / wc
