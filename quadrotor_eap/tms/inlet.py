"""TMS air inlet with ram recovery."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties import gas
from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import CP_FT2_PER_BTU, any_le, real


class Inlet(MemoizedCompute, om.ExplicitComponent):
    """Air inlet of a cooling loop (paper Fig. 1, NPSS default inlet). Adiabatic:
    ``Tt = T_amb + V^2/(2 cp)``; free-stream total pressure ``Pt0 = P_amb (Tt/T_amb)^(g/(g-1))``;
    the inlet recovers a fraction ``eta`` of the dynamic pressure: ``Pt = P_amb + eta (Pt0 - P_amb)``
    (no loss at hover). cp and gamma of dry air at ``T_amb`` (Walsh & Fletcher, ``properties.gas``).

    Inputs
    ------
    T_amb : ambient static temperature (vector, degR)
    P_amb : ambient static pressure (vector, psi)
    V : flight speed (vector, ft/s; connect kn, OpenMDAO converts)
    ram_recovery : eta (vector, dimensionless, 0-1)

    Outputs
    -------
    Tt : total temperature (vector, degR)
    Pt : recovered total pressure (vector, psi)

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        self.add_input("T_amb", val=518.67 * one, units="degR", desc="ambient temperature")
        self.add_input("P_amb", val=14.696 * one, units="psi", desc="ambient pressure")
        self.add_input("V", val=0.0 * one, units="ft/s", desc="flight speed")
        self.add_input("ram_recovery", val=0.9 * one, desc="fraction of dynamic pressure recovered")
        self.add_output("Tt", val=518.67 * one, units="degR", desc="total temperature")
        self.add_output("Pt", val=14.696 * one, units="psi", desc="total pressure")
        ar = np.arange(nn)
        self.declare_partials("Tt", ["T_amb", "V"], rows=ar, cols=ar)
        self.declare_partials("Pt", ["T_amb", "P_amb", "V", "ram_recovery"], rows=ar, cols=ar)

    def _parts(self, i):
        T, P, V, eta = i["T_amb"], i["P_amb"], i["V"], i["ram_recovery"]
        try:
            cp, dcp, g, dg = gas.cp_gamma(T)
        except gas.PropertyRangeError as err:
            raise om.AnalysisError(f"{self.msginfo}: input 'T_amb': {err}") from None
        if any_le(P, 0.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'P_amb' = {real(P)} must be > 0")
        c = cp * CP_FT2_PER_BTU
        dc = dcp * CP_FT2_PER_BTU
        k = g / (g - 1.0)
        dk = -dg / (g - 1.0) ** 2
        s = V**2 / (2.0 * c * T)  # Tt/T - 1
        r = 1.0 + s
        rk = r**k
        return T, P, V, eta, c, dc, k, dk, s, r, rk

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        T, P, V, eta, c, dc, k, dk, s, r, rk = self._memo_state(inputs, self._parts)
        outputs["Tt"] = T + V**2 / (2.0 * c)
        outputs["Pt"] = P + eta * (P * rk - P)
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        T, P, V, eta, c, dc, k, dk, s, r, rk = self._memo_state(inputs, self._parts)
        J["Tt", "T_amb"] = 1.0 - V**2 * dc / (2.0 * c**2)
        J["Tt", "V"] = V / c
        ds_dT = -s * (1.0 / T + dc / c)
        ds_dV = V / (c * T)
        drk_dT = rk * (dk * np.log(r) + k / r * ds_dT)
        drk_dV = rk * k / r * ds_dV
        J["Pt", "P_amb"] = 1.0 + eta * (rk - 1.0)
        J["Pt", "T_amb"] = eta * P * drk_dT
        J["Pt", "V"] = eta * P * drk_dV
        J["Pt", "ram_recovery"] = P * (rk - 1.0)
