"""Turbine: expansion of the combustion products to the exhaust pressure."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th


class Turbine(th.CachedState, om.ExplicitComponent):
    """Turbine of the single-spool turboshaft (paper Sec. III.A; NPSS default ``Turbine``).

    The turbine expands to the exhaust total pressure set by the exhaust duct,
    ``Pt_out = exhaust_pressure_ratio * P_back`` (single-shaft turboshaft practice: the turbine
    exit pressure is ambient plus the exhaust loss, Saravanamuttoo, Rogers & Cohen, *Gas Turbine
    Theory*, single-shaft off-design matching). With ``ln_pr = ln(Pt_out / Pt_in)``::

        phi(Ts, far) = phi(Tt_in, far) + R(far) ln_pr
        dh_is = h(Tt_in, far) - h(Ts, far)
        work = eff * dh_is,  h_out = h_in - work       (per unit mass of gas, far-dependent)

    Inputs
    ------
    Tt_in : inlet total temperature T4 (vector, degR)
    Pt_in : inlet total pressure (vector, psi)
    far : fuel-air ratio of the gas (vector)
    P_back : static pressure the exhaust discharges to (vector, psi)
    exhaust_pressure_ratio : turbine exit total pressure / P_back (vector, >= 1)
    eff : isentropic (total-to-total) efficiency (vector, in (0, 1])

    Outputs
    -------
    Tt_out : exit total temperature (vector, degR)
    Pt_out : exit total pressure (vector, psi)
    work : specific work delivered per unit gas mass (vector, Btu/lbm)
    dh_is : isentropic enthalpy drop (vector, Btu/lbm); its design value feeds the turbine map

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("Tt_in", val=2200.0 * np.ones(nn), units="degR")
        self.add_input("Pt_in", val=80.0 * np.ones(nn), units="psi")
        self.add_input("far", val=0.02 * np.ones(nn))
        self.add_input("P_back", val=10.1 * np.ones(nn), units="psi")
        self.add_input("exhaust_pressure_ratio", val=1.05 * np.ones(nn))
        self.add_input("eff", val=0.88 * np.ones(nn))
        self.add_output("Tt_out", val=1400.0 * np.ones(nn), units="degR", lower=100.0)
        self.add_output("Pt_out", val=10.6 * np.ones(nn), units="psi", lower=1e-3)
        self.add_output("work", val=200.0 * np.ones(nn), units="Btu/lbm")
        self.add_output("dh_is", val=220.0 * np.ones(nn), units="Btu/lbm")
        wrt = ["Tt_in", "Pt_in", "far", "P_back", "exhaust_pressure_ratio", "eff"]
        for o in ("Tt_out", "work"):
            th.declare_diag(self, o, wrt, nn)
        th.declare_diag(self, "dh_is", wrt[:-1], nn)
        th.declare_diag(self, "Pt_out", ["P_back", "exhaust_pressure_ratio"], nn)

    def _state(self, inputs):
        T, Pin, f, eff = inputs["Tt_in"], inputs["Pt_in"], inputs["far"], inputs["eff"]
        Pout = inputs["P_back"] * inputs["exhaust_pressure_ratio"]
        if np.any(th.real(eff) <= 0.0) or np.any(th.real(eff) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input eff = {th.real(eff)} outside (0, 1]")
        if np.any(th.real(Pout) >= th.real(Pin)):
            raise om.AnalysisError(
                f"{self.pathname}: exit pressure {th.real(Pout)} psi >= inlet pressure "
                f"Pt_in = {th.real(Pin)} psi (no expansion possible)"
            )
        Ts, d = th.isentropic_T(T, f, np.log(Pout / Pin), self.pathname)
        hin = gas.h(T, f)
        dh_is = hin - gas.h(Ts, f)
        work = eff * dh_is
        Tout = th.T_from_h(hin - work, f, self.pathname, T0=th.real(T - eff * (T - Ts)))
        return T, Pin, Pout, f, eff, Ts, d, dh_is, work, Tout

    def compute(self, inputs, outputs):
        T, Pin, Pout, f, eff, Ts, d, dh_is, work, Tout = self._cached_state(inputs)
        outputs["Tt_out"] = Tout
        outputs["Pt_out"] = Pout
        outputs["work"] = work
        outputs["dh_is"] = dh_is

    def compute_partials(self, inputs, J):
        T, Pin, Pout, f, eff, Ts, d, dh_is, work, Tout = self._cached_state(inputs)
        cps, cpin, cpo = gas.cp(Ts, f), gas.cp(T, f), gas.cp(Tout, f)
        pb, npr = inputs["P_back"], inputs["exhaust_pressure_ratio"]
        ddh = {
            "Tt_in": cpin - cps * d["T"],
            "Pt_in": cps * d["lnpr"] / Pin,
            "P_back": -cps * d["lnpr"] / pb,
            "exhaust_pressure_ratio": -cps * d["lnpr"] / npr,
            "far": gas.dh_dfar(T, f) - cps * d["far"] - gas.dh_dfar(Ts, f),
            "eff": 0.0 * T,
        }
        dhin = {"Tt_in": cpin, "far": gas.dh_dfar(T, f)}
        for k, v in ddh.items():
            dw = eff * v + (dh_is if k == "eff" else 0.0)
            if k != "eff":
                J["dh_is", k] = v
            J["work", k] = dw
            dTo = (dhin.get(k, 0.0) - dw) / cpo
            if k == "far":
                dTo = dTo - gas.dh_dfar(Tout, f) / cpo
            J["Tt_out", k] = dTo
        J["Pt_out", "P_back"] = npr
        J["Pt_out", "exhaust_pressure_ratio"] = pb
