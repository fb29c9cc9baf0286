"""Compressor: single-stage radial compressor thermodynamics (pressure ratio and efficiency given)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th


class Compressor(th.CachedState, om.ExplicitComponent):
    """Single-stage radial compressor (paper Sec. III.A: PR 8.5; NPSS default ``Compressor``).

    Isentropic exit ``phi(Ts) = phi(Tt_in) + R ln PR``; work per unit air mass
    ``work = (h(Ts) - h(Tt_in)) / eff`` (isentropic efficiency); ``h_out = h_in + work``;
    ``Pt_out = PR * Pt_in``. Air, temperature-dependent properties (``properties.gas``).
    On design ``PR`` and ``eff`` come from the configuration (and the size effect); off design
    from :class:`~quadrotor_eap.engine.compressor_map.CompressorMap` and the engine Newton solve.

    Inputs
    ------
    Tt_in : inlet total temperature (vector, degR)
    Pt_in : inlet total pressure (vector, psi)
    PR : total pressure ratio (vector, > 1)
    eff : isentropic efficiency (vector, in (0, 1])

    Outputs
    -------
    Tt_out : exit total temperature (vector, degR)
    Pt_out : exit total pressure (vector, psi)
    work : specific work absorbed, per unit air mass (vector, Btu/lbm)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("Tt_in", val=510.0 * np.ones(nn), units="degR")
        self.add_input("Pt_in", val=10.0 * np.ones(nn), units="psi")
        self.add_input("PR", val=8.5 * np.ones(nn))
        self.add_input("eff", val=0.8 * np.ones(nn))
        self.add_output("Tt_out", val=1000.0 * np.ones(nn), units="degR", lower=100.0)
        self.add_output("Pt_out", val=85.0 * np.ones(nn), units="psi", lower=1e-3)
        self.add_output("work", val=120.0 * np.ones(nn), units="Btu/lbm")
        th.declare_diag(self, "Tt_out", ["Tt_in", "PR", "eff"], nn)
        th.declare_diag(self, "work", ["Tt_in", "PR", "eff"], nn)
        th.declare_diag(self, "Pt_out", ["Pt_in", "PR"], nn)

    def _state(self, inputs):
        T, PR, eff = inputs["Tt_in"], inputs["PR"], inputs["eff"]
        if np.any(th.real(PR) <= 1.0):
            raise om.AnalysisError(f"{self.pathname}: input PR = {th.real(PR)} must be > 1")
        if np.any(th.real(eff) <= 0.0) or np.any(th.real(eff) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input eff = {th.real(eff)} outside (0, 1]")
        Ts, d = th.isentropic_T(T, 0.0 * T, np.log(PR), self.pathname)
        hin = gas.h(T, 0.0)
        work = (gas.h(Ts, 0.0) - hin) / eff
        Tout = th.T_from_h(hin + work, 0.0 * T, self.pathname, T0=th.real(T + (Ts - T) / eff))
        return T, PR, eff, Ts, d, work, Tout

    def compute(self, inputs, outputs):
        T, PR, eff, Ts, d, work, Tout = self._cached_state(inputs)
        outputs["Tt_out"] = Tout
        outputs["Pt_out"] = inputs["Pt_in"] * PR
        outputs["work"] = work

    def compute_partials(self, inputs, J):
        T, PR, eff, Ts, d, work, Tout = self._cached_state(inputs)
        cps, cpin, cpout = gas.cp(Ts, 0.0), gas.cp(T, 0.0), gas.cp(Tout, 0.0)
        dw_dT = (cps * d["T"] - cpin) / eff
        dw_dPR = cps * d["lnpr"] / PR / eff
        dw_de = -work / eff
        J["work", "Tt_in"] = dw_dT
        J["work", "PR"] = dw_dPR
        J["work", "eff"] = dw_de
        J["Tt_out", "Tt_in"] = (cpin + dw_dT) / cpout
        J["Tt_out", "PR"] = dw_dPR / cpout
        J["Tt_out", "eff"] = dw_de / cpout
        J["Pt_out", "Pt_in"] = PR
        J["Pt_out", "PR"] = inputs["Pt_in"]
