"""AirProperties: ideal-gas cp, gamma and enthalpy of air or Jet-A combustion products."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import gas
from .memo import MemoizedCompute


class AirProperties(MemoizedCompute, om.ExplicitComponent):
    """Ideal-gas properties of dry air (``far = 0``) or of its Jet-A combustion products, from the
    Walsh & Fletcher polynomials in :mod:`quadrotor_eap.properties.gas` (no paper equation; the
    paper's NPSS model uses its own thermodynamic package). Enthalpy is zero at 518.67 degR.

    Inputs
    ------
    T : float
        Static or total temperature (vector, degR), valid 360-4000 degR.
    far : float
        Fuel-air ratio (vector, dimensionless, default 0 = air), valid 0-0.068.

    Outputs
    -------
    cp : float
        Specific heat at constant pressure (vector, Btu/(lbm*degR)).
    gamma : float
        Ratio of specific heats (vector, dimensionless).
    h : float
        Specific enthalpy, zero at 518.67 degR (vector, Btu/lbm).

    Options
    -------
    num_nodes : int
        Number of analysis points (default 1).

    Out-of-range inputs raise ``om.AnalysisError`` naming the component and the range.
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="number of analysis points")

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("T", val=np.full(nn, 518.67), units="degR", desc="temperature")
        self.add_input("far", val=np.zeros(nn), desc="fuel-air ratio (0 for air)")
        self.add_output("cp", val=np.full(nn, 0.24), units="Btu/(lbm*degR)", desc="specific heat at constant pressure")
        self.add_output("gamma", val=np.full(nn, 1.4), desc="ratio of specific heats")
        self.add_output("h", val=np.zeros(nn), units="Btu/lbm", desc="specific enthalpy (0 at 518.67 degR)")
        ar = np.arange(nn)
        for out in ("cp", "gamma", "h"):
            self.declare_partials(out, ["T", "far"], rows=ar, cols=ar)

    def _guard(self, inputs):
        try:
            gas.check_range(inputs["T"], inputs["far"])
        except gas.PropertyRangeError as err:
            raise om.AnalysisError(f"{self.msginfo}: inputs 'T' / 'far': {err}") from None

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        self._guard(inputs)
        T, far = inputs["T"], inputs["far"]
        outputs["cp"] = gas.cp(T, far)
        outputs["gamma"] = gas.gamma(T, far)
        outputs["h"] = gas.h(T, far)
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        self._guard(inputs)
        T, far = inputs["T"], inputs["far"]
        J["cp", "T"] = gas.dcp_dT(T, far)
        J["cp", "far"] = gas.dcp_dfar(T, far)
        J["gamma", "T"] = gas.dgamma_dT(T, far)
        J["gamma", "far"] = gas.dgamma_dfar(T, far)
        J["h", "T"] = gas.cp(T, far)
        J["h", "far"] = gas.dh_dfar(T, far)
