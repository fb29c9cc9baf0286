"""Nozzle: exhaust of the turboshaft, expanded to ambient pressure."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th


class Nozzle(th.CachedState, om.ExplicitComponent):
    """Exhaust nozzle (paper Sec. III.A: NPSS default ``Nozzle``). Ideal (isentropic) expansion from
    the turbine exit total state to the ambient static pressure::

        phi(Ts) = phi(Tt_in) + R ln(P_amb / Pt_in),   V_exit = sqrt(2 (h(Tt_in) - h(Ts)))

    The exhaust kinetic energy is part of the exhaust total enthalpy (counted as exhaust energy,
    not as shaft power; residual thrust is reported as ``V_exit`` only, it is not credited).

    Inputs
    ------
    Tt_in : total temperature (vector, degR)
    Pt_in : total pressure (vector, psi), must exceed P_amb
    far : fuel-air ratio of the gas (vector)
    P_amb : ambient static pressure (vector, psi)

    Outputs
    -------
    V_exit : exit velocity (vector, ft/s)
    T_exit : exit static temperature (vector, degR)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("Tt_in", val=1400.0 * np.ones(nn), units="degR")
        self.add_input("Pt_in", val=10.6 * np.ones(nn), units="psi")
        self.add_input("far", val=0.02 * np.ones(nn))
        self.add_input("P_amb", val=10.1 * np.ones(nn), units="psi")
        self.add_output("V_exit", val=400.0 * np.ones(nn), units="ft/s")
        self.add_output("T_exit", val=1400.0 * np.ones(nn), units="degR")
        wrt = ["Tt_in", "Pt_in", "far", "P_amb"]
        th.declare_diag(self, "V_exit", wrt, nn)
        th.declare_diag(self, "T_exit", wrt, nn)

    def _state(self, inputs):
        T, Pt, f, Pa = inputs["Tt_in"], inputs["Pt_in"], inputs["far"], inputs["P_amb"]
        if np.any(th.real(Pt) <= th.real(Pa)):
            raise om.AnalysisError(f"{self.pathname}: input Pt_in = {th.real(Pt)} psi must exceed P_amb = "
                                   f"{th.real(Pa)} psi")
        Ts, d = th.isentropic_T(T, f, np.log(Pa / Pt), self.pathname)
        V = np.sqrt(2.0 * th.FT2_S2_PER_BTU_LBM * (gas.h(T, f) - gas.h(Ts, f)))
        return T, Pt, f, Pa, Ts, d, V

    def compute(self, inputs, outputs):
        T, Pt, f, Pa, Ts, d, V = self._cached_state(inputs)
        outputs["V_exit"] = V
        outputs["T_exit"] = Ts

    def compute_partials(self, inputs, J):
        T, Pt, f, Pa, Ts, d, V = self._cached_state(inputs)
        cps = gas.cp(Ts, f)
        dTs = {"Tt_in": d["T"], "Pt_in": -d["lnpr"] / Pt, "P_amb": d["lnpr"] / Pa, "far": d["far"]}
        dh0 = {"Tt_in": gas.cp(T, f), "far": gas.dh_dfar(T, f)}
        c = th.FT2_S2_PER_BTU_LBM / V
        for k, v in dTs.items():
            J["T_exit", k] = v
            ddh = dh0.get(k, 0.0) - cps * v - (gas.dh_dfar(Ts, f) if k == "far" else 0.0)
            J["V_exit", k] = c * ddh
