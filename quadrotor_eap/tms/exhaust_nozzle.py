"""Exhaust nozzle of a cooling loop's air side (NPSS default nozzle)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties import gas
from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import (
    CP_FT2_PER_BTU,
    FT2_PER_IN2,
    P_MASS_PER_PSI,
    any_ge,
    any_le,
    critical_pressure_ratio,
    nozzle_flow_function,
    real,
)


class ExhaustNozzle(MemoizedCompute, om.ExplicitComponent):
    """Convergent exhaust nozzle discharging to ambient: the mass flow its throat passes,
    ``W = Cd A Pt f(Ps/Pt, g) / sqrt(R Tt)`` with the subsonic isentropic flow function ``f``
    (``_common.nozzle_flow_function``), dry-air R and gamma at ``Tt``.

    On design the loop group finds the throat area ``A`` with ``W = W_air`` (a balance); off design
    ``A`` is the design value and the balance finds ``W_air = W``: the throat area fixes the flow.
    Reverse or stagnant flow (``Pt <= Ps``) and a choked nozzle (``Ps/Pt`` below critical, far
    outside a TMS duct's range) raise ``om.AnalysisError``.

    Inputs
    ------
    Pt : total pressure at the nozzle (vector, psi)
    Tt : total temperature (vector, degR)
    P_amb : ambient (exit static) pressure (vector, psi)
    A : throat area (vector, inch**2)
    Cd : discharge coefficient (vector)

    Outputs
    -------
    W : mass flow the throat passes (vector, lbm/s)
    pressure_ratio : Pt/P_amb (vector)

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        self.add_input("Pt", val=10.2 * one, units="psi", desc="total pressure")
        self.add_input("Tt", val=560.0 * one, units="degR", desc="total temperature")
        self.add_input("P_amb", val=10.0 * one, units="psi", desc="ambient pressure")
        self.add_input("A", val=10.0 * one, units="inch**2", desc="throat area")
        self.add_input("Cd", val=0.98 * one, desc="discharge coefficient")
        self.add_output("W", val=one, units="lbm/s", desc="mass flow")
        self.add_output("pressure_ratio", val=1.02 * one, desc="Pt/P_amb")
        ar = np.arange(nn)
        self.declare_partials("W", ["Pt", "Tt", "P_amb", "A", "Cd"], rows=ar, cols=ar)
        self.declare_partials("pressure_ratio", ["Pt", "P_amb"], rows=ar, cols=ar)
        self._R = gas.R_gas(0.0) * CP_FT2_PER_BTU  # ft^2/(s^2 degR)

    def _parts(self, i):
        Pt, Tt, Ps = i["Pt"], i["Tt"], i["P_amb"]
        try:
            _c, _dc, g, dg = gas.cp_gamma(Tt)
        except gas.PropertyRangeError as err:
            raise om.AnalysisError(f"{self.msginfo}: input 'Tt': {err}") from None
        pr = Ps / Pt
        if any_ge(pr, 1.0) or any_le(Ps, 0.0):
            raise om.AnalysisError(
                f"{self.msginfo}: nozzle total pressure {real(Pt)} psi not above ambient "
                f"{real(Ps)} psi: no exhaust flow (fan off at low speed?)"
            )
        if np.any(real(pr) <= real(critical_pressure_ratio(g))):
            raise om.AnalysisError(
                f"{self.msginfo}: nozzle pressure ratio {real(1 / pr)} above critical (choked flow is not modelled)"
            )
        f, df_dpr, df_dg = nozzle_flow_function(pr, g)
        k0 = P_MASS_PER_PSI * FT2_PER_IN2 / np.sqrt(self._R * Tt)
        k = i["Cd"] * i["A"] * k0
        return Pt, Tt, Ps, pr, f, df_dpr, df_dg, dg, k, k0

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        Pt, Tt, Ps, pr, f, *_, k, _k0 = self._memo_state(inputs, self._parts)
        outputs["W"] = k * Pt * f
        outputs["pressure_ratio"] = Pt / Ps
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        Pt, Tt, Ps, pr, f, df_dpr, df_dg, dg, k, k0 = self._memo_state(inputs, self._parts)
        W = k * Pt * f
        J["W", "Pt"] = k * f + k * Pt * df_dpr * (-Ps / Pt**2)
        J["W", "P_amb"] = k * Pt * df_dpr / Pt
        J["W", "Tt"] = -0.5 * W / Tt + k * Pt * df_dg * dg
        J["W", "A"] = inputs["Cd"] * k0 * Pt * f
        J["W", "Cd"] = inputs["A"] * k0 * Pt * f
        J["pressure_ratio", "Pt"] = 1.0 / Ps
        J["pressure_ratio", "P_amb"] = -Pt / Ps**2
