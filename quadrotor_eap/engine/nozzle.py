"""Nozzle: exhaust of the turboshaft, expanded to ambient pressure; its throat flow function."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

from ..properties import gas
from . import _thermo as th

#: psi -> lbf/ft**2 over Btu -> ft*lbf: rho = P/(R T) in lbm/ft**3 with P in psi, R in Btu/(lbm*degR)
_FP = float(convert_units(1.0, "psi", "lbf/ft**2")) / float(convert_units(1.0, "Btu", "ft*lbf"))


class Nozzle(th.CachedState, om.ExplicitComponent):
    """Exhaust nozzle (paper Sec. III.A: NPSS default ``Nozzle``). Ideal (isentropic) expansion from
    the turbine exit total state to the ambient static pressure::

        phi(Ts) = phi(Tt_in) + R ln(P_amb / Pt_in),   V_exit = sqrt(2 (h(Tt_in) - h(Ts)))

    The exhaust kinetic energy is part of the exhaust total enthalpy (counted as exhaust energy,
    not as shaft power; residual thrust is reported as ``V_exit`` only, it is not credited).

    **Throat flow function** (fixed exhaust area, subsonic exit at ambient static pressure)::

        mass_flux = rho_exit V_exit,   rho_exit = P_amb / (R(far) T_exit)

    i.e. ``W (1 + far) / A``; the design value sizes the throat (area per unit flow) and
    off design :class:`FlowMatch` holds the area, so the exhaust pressure ratio follows the flow
    (Walsh & Fletcher, *Gas Turbine Performance*, ch. 5 and 7: nozzle flow capacity; a turboshaft
    exhaust is unchoked). The exit must be subsonic (an AnalysisError names a choked exit).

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
    mass_flux : exit mass flux W(1+far)/A (vector, lbm/(s*ft**2))
    mach : exit Mach number (vector)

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
        self.add_output("mass_flux", val=10.0 * np.ones(nn), units="lbm/(s*ft**2)")
        self.add_output("mach", val=0.3 * np.ones(nn))
        wrt = ["Tt_in", "Pt_in", "far", "P_amb"]
        for o in ("V_exit", "T_exit", "mass_flux", "mach"):
            th.declare_diag(self, o, wrt, nn)

    def _state(self, inputs):
        T, Pt, f, Pa = inputs["Tt_in"], inputs["Pt_in"], inputs["far"], inputs["P_amb"]
        if np.any(th.real(Pt) <= th.real(Pa)):
            raise om.AnalysisError(
                f"{self.pathname}: input Pt_in = {th.real(Pt)} psi must exceed P_amb = {th.real(Pa)} psi"
            )
        Ts, d = th.isentropic_T(T, f, np.log(Pa / Pt), self.pathname)
        V = np.sqrt(2.0 * th.FT2_S2_PER_BTU_LBM * (gas.h(T, f) - gas.h(Ts, f)))
        R, cps = gas.R_gas(f), gas.cp(Ts, f)
        a2 = th.FT2_S2_PER_BTU_LBM * cps / (cps - R) * R * Ts  # speed of sound squared
        if np.any(th.real(V) ** 2 >= th.real(a2)):
            raise om.AnalysisError(
                f"{self.pathname}: exhaust exit choked (Mach {np.sqrt(th.real(V**2 / a2))}); "
                f"Pt_in/P_amb = {th.real(Pt / Pa)} is beyond the subsonic exhaust model"
            )
        return T, Pt, f, Pa, Ts, d, V

    def compute(self, inputs, outputs):
        T, Pt, f, Pa, Ts, d, V = self._cached_state(inputs)
        outputs["V_exit"] = V
        outputs["T_exit"] = Ts
        R, cps = gas.R_gas(f), gas.cp(Ts, f)
        outputs["mass_flux"] = _FP * Pa * V / (R * Ts)
        outputs["mach"] = V / np.sqrt(th.FT2_S2_PER_BTU_LBM * cps / (cps - R) * R * Ts)

    def compute_partials(self, inputs, J):
        T, Pt, f, Pa, Ts, d, V = self._cached_state(inputs)
        cps = gas.cp(Ts, f)
        dTs = {"Tt_in": d["T"], "Pt_in": -d["lnpr"] / Pt, "P_amb": d["lnpr"] / Pa, "far": d["far"]}
        dh0 = {"Tt_in": gas.cp(T, f), "far": gas.dh_dfar(T, f)}
        c = th.FT2_S2_PER_BTU_LBM / V
        R, dR = gas.R_gas(f), gas.dR_dfar(f)
        FP = _FP * Pa * V / (R * Ts)
        g = cps / (cps - R)
        M = V / np.sqrt(th.FT2_S2_PER_BTU_LBM * g * R * Ts)
        dcps_dT = gas.dcp_dT(Ts, f)
        for k, v in dTs.items():
            J["T_exit", k] = v
            ddh = dh0.get(k, 0.0) - cps * v - (gas.dh_dfar(Ts, f) if k == "far" else 0.0)
            dV = c * ddh
            J["V_exit", k] = dV
            dlnFP = dV / V - v / Ts + {"Tt_in": 0.0, "Pt_in": 0.0, "P_amb": 1.0 / Pa, "far": -dR / R}[k]
            J["mass_flux", k] = FP * dlnFP
            dcp = dcps_dT * v + (gas.dcp_dfar(Ts, f) if k == "far" else 0.0)
            dRk = dR if k == "far" else 0.0
            dg = (dcp * (cps - R) - cps * (dcp - dRk)) / (cps - R) ** 2
            J["mach", k] = M * (dV / V - 0.5 * (dg / g + dRk / R + v / Ts))
