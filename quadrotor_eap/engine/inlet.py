"""Inlet: ram compression with a total-pressure recovery."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th


class Inlet(th.CachedState, om.ExplicitComponent):
    """Engine inlet (paper Sec. III.A: NPSS default ``Inlet`` element; no paper equation number).

    Free-stream total enthalpy ``ht = h(T_amb) + V**2/2``, ``Tt = T(ht)``; isentropic total
    pressure ``Pt0 = P_amb * exp((phi(Tt) - phi(T_amb)) / R)``; delivered ``Pt = ram_recovery * Pt0``.
    Air (far = 0) with the temperature-dependent properties of ``properties.gas``.

    Inputs
    ------
    T_amb : ambient static temperature (vector, degR)
    P_amb : ambient static pressure (vector, psi)
    V : flight speed (vector, kn)
    ram_recovery : total-pressure recovery Pt/Pt0 (vector, dimensionless, in (0, 1])

    Outputs
    -------
    Tt : total temperature at the compressor face (vector, degR)
    Pt : total pressure at the compressor face (vector, psi)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("T_amb", val=510.0 * np.ones(nn), units="degR")
        self.add_input("P_amb", val=10.1 * np.ones(nn), units="psi")
        self.add_input("V", val=0.0 * np.ones(nn), units="kn")
        self.add_input("ram_recovery", val=np.ones(nn))
        self.add_output("Tt", val=510.0 * np.ones(nn), units="degR", lower=100.0)
        self.add_output("Pt", val=10.1 * np.ones(nn), units="psi", lower=1e-3)
        th.declare_diag(self, "Tt", ["T_amb", "V"], nn)
        th.declare_diag(self, "Pt", ["T_amb", "P_amb", "V", "ram_recovery"], nn)

    def _state(self, inputs):
        rr = inputs["ram_recovery"]
        if np.any(th.real(rr) <= 0.0) or np.any(th.real(rr) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input ram_recovery = {th.real(rr)} outside (0, 1]")
        T, P, V = inputs["T_amb"], inputs["P_amb"], inputs["V"]
        if np.any(th.real(P) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: input P_amb = {th.real(P)} psi must be > 0")
        Vf = V * th.FT_S_PER_KN
        dh = 0.5 * Vf**2 / th.FT2_S2_PER_BTU_LBM
        ht = th.guard(self.pathname, gas.h, T, 0.0) + dh
        Tt = th.T_from_h(ht, 0.0 * T, self.pathname, T0=th.real(T + dh / gas.cp(T, 0.0)))
        R = gas.R_gas(0.0)
        ex = np.exp((gas.phi(Tt, 0.0) - gas.phi(T, 0.0)) / R)
        return T, P, Vf, rr, Tt, ex, R

    def compute(self, inputs, outputs):
        T, P, Vf, rr, Tt, ex, R = self._cached_state(inputs)
        outputs["Tt"] = Tt
        outputs["Pt"] = rr * P * ex

    def compute_partials(self, inputs, J):
        T, P, Vf, rr, Tt, ex, R = self._cached_state(inputs)
        cpT, cpt = gas.cp(T, 0.0), gas.cp(Tt, 0.0)
        dTt_dT = cpT / cpt
        dTt_dV = Vf * th.FT_S_PER_KN / th.FT2_S2_PER_BTU_LBM / cpt
        Pt = rr * P * ex
        J["Tt", "T_amb"] = dTt_dT
        J["Tt", "V"] = dTt_dV
        J["Pt", "T_amb"] = Pt * (cpt / Tt * dTt_dT - cpT / T) / R
        J["Pt", "V"] = Pt * cpt / Tt * dTt_dV / R
        J["Pt", "P_amb"] = rr * ex
        J["Pt", "ram_recovery"] = P * ex
