"""Combustor: Jet-A burner with combustion efficiency and total-pressure loss."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th


class Combustor(th.CachedState, om.ExplicitComponent):
    """Combustor (paper Sec. III.A: NPSS default ``Burner``; design T4 = 2200 degR).

    Energy balance per unit air mass, fuel entering at the gas-property reference temperature
    (518.67 degR, where ``h = 0`` and where the heating value is quoted; see ``properties.gas``)::

        (1 + far) * h(Tt_out, far) = h(Tt_in, 0) + far * eff * LHV
        Pt_out = (1 - dPqP) * Pt_in

    The fuel-air ratio is an input (the engine Newton solve sets it). ``(1 - eff) * far * LHV`` is
    the chemical energy leaving unburned (a loss in the engine energy balance).

    Inputs
    ------
    Tt_in : inlet total temperature (vector, degR)
    Pt_in : inlet total pressure (vector, psi)
    far : fuel-air ratio, fuel mass / air mass (vector)
    eff : combustion efficiency (vector, in (0, 1])
    dPqP : total-pressure loss fraction (vector, in [0, 1))
    LHV : fuel lower heating value (vector, Btu/lbm)
    T4_max : allowed turbine inlet temperature (vector, degR)

    Outputs
    -------
    Tt_out : exit (turbine inlet) total temperature T4 (vector, degR)
    Pt_out : exit total pressure (vector, psi)
    sizing_margin : T4_max - Tt_out (vector, degR); negative means the demanded power needs more
        than the allowed turbine inlet temperature (power-limited point)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("Tt_in", val=1000.0 * np.ones(nn), units="degR")
        self.add_input("Pt_in", val=85.0 * np.ones(nn), units="psi")
        self.add_input("far", val=0.02 * np.ones(nn))
        self.add_input("eff", val=0.99 * np.ones(nn))
        self.add_input("dPqP", val=0.04 * np.ones(nn))
        self.add_input("LHV", val=18400.0 * np.ones(nn), units="Btu/lbm")
        self.add_input("T4_max", val=2200.0 * np.ones(nn), units="degR")
        self.add_output("Tt_out", val=2200.0 * np.ones(nn), units="degR", lower=100.0)
        self.add_output("Pt_out", val=80.0 * np.ones(nn), units="psi", lower=1e-3)
        self.add_output("sizing_margin", val=np.zeros(nn), units="degR")
        wrt = ["Tt_in", "far", "eff", "LHV"]
        th.declare_diag(self, "Tt_out", wrt, nn)
        th.declare_diag(self, "sizing_margin", wrt + ["T4_max"], nn)
        th.declare_diag(self, "Pt_out", ["Pt_in", "dPqP"], nn)

    def _state(self, inputs):
        T, f, eff, lhv = inputs["Tt_in"], inputs["far"], inputs["eff"], inputs["LHV"]
        if np.any(th.real(eff) <= 0.0) or np.any(th.real(eff) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input eff = {th.real(eff)} outside (0, 1]")
        dp = th.real(inputs["dPqP"])
        if np.any(dp < 0.0) or np.any(dp >= 1.0):
            raise om.AnalysisError(f"{self.pathname}: input dPqP = {dp} outside [0, 1)")
        if np.any(th.real(f) < 0.0):
            raise om.AnalysisError(f"{self.pathname}: input far = {th.real(f)} must be >= 0")
        hin = th.guard(self.pathname, gas.h, T, 0.0)
        hout = (hin + f * eff * lhv) / (1.0 + f)
        cp_est = gas.cp(T + 0.5 * (hout - hin) / gas.cp(T, f), f)  # cp near the mean temperature
        Tout = th.T_from_h(hout, f, self.pathname, T0=th.real(T + (hout - gas.h(T, f)) / cp_est))
        return T, f, eff, lhv, hout, Tout

    def compute(self, inputs, outputs):
        T, f, eff, lhv, hout, Tout = self._cached_state(inputs)
        outputs["Tt_out"] = Tout
        outputs["Pt_out"] = inputs["Pt_in"] * (1.0 - inputs["dPqP"])
        outputs["sizing_margin"] = inputs["T4_max"] - Tout

    def compute_partials(self, inputs, J):
        T, f, eff, lhv, hout, Tout = self._cached_state(inputs)
        cpo = gas.cp(Tout, f)
        d = {
            "Tt_in": gas.cp(T, 0.0) / (1.0 + f) / cpo,
            "far": ((eff * lhv - hout) / (1.0 + f) - gas.dh_dfar(Tout, f)) / cpo,
            "eff": f * lhv / (1.0 + f) / cpo,
            "LHV": f * eff / (1.0 + f) / cpo,
        }
        for k, v in d.items():
            J["Tt_out", k] = v
            J["sizing_margin", k] = -v
        J["sizing_margin", "T4_max"] = np.ones_like(T)
        J["Pt_out", "Pt_in"] = 1.0 - inputs["dPqP"]
        J["Pt_out", "dPqP"] = -inputs["Pt_in"]
