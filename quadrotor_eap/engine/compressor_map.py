"""CompressorMap: the compressor's performance map (NPSS syntax, ``maps/``), scaled NPSS-style."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th
from ._map_table import MapTables, load_map


def linear_combination(*terms):
    """Sum of (coefficient, partial-dict) pairs into one partial dict."""
    out = {}
    for c, d in terms:
        for k, v in d.items():
            out[k] = out.get(k, 0.0) + c * v
    return out


class CompressorMap(th.CachedState, om.ExplicitComponent):
    """Compressor off-design performance from a published map (no paper equation; the paper uses NPSS
    default maps, which it does not publish). Map read from an NPSS-syntax file (tables ``TB_WcMap``,
    ``TB_PRmap``, ``TB_effMap`` vs corrected speed ``NcMap`` and R-line ``RlineMap``; scalars
    ``NcMapDes``, ``RlineMapDes``, ``RlineStall``), scaled NPSS-style at the design point (pyCycle
    ``compressor_map.py`` / NPSS: ``s_Nc = Nc_des/NcMapDes``, ``s_PR = (PR_des-1)/(PRmapDes-1)``,
    ``s_Wc = Wc_des/WcMapDes``, ``s_eff = eff_des/effMapDes``), written as ratios to the design state
    so that a zero-size engine stays regular::

        NcMap  = NcMapDes * N_rel * sqrt(Tt_in_des / Tt_in)          corrected speed on the map
        PR     = 1 + (PR_des - 1) * (PRmap(NcMap, Rline) - 1) / (PRmapDes - 1)
        Wc_rel = WcMap(NcMap, Rline) / WcMapDes,  W_rel = Wc_rel * (Pt_in/Pt_in_des) * sqrt(Tt_in_des/Tt_in)
        eff    = eff_des * effMap(NcMap, Rline) / effMapDes

    (``*MapDes`` read at (NcMapDes, RlineMapDes)). Margins on the same speed line (NPSS/pyCycle
    definitions): ``SMN = (Wc/Wc_stall) / (PR/PR_stall) - 1`` with the stall point at
    ``RlineStall``; ``choke_margin = Wc_choke / Wc - 1`` with ``Wc_choke`` at the last R-line of the
    table (negative: beyond the map's choke side, extrapolated). At the design point every ratio is 1.

    Inputs
    ------
    Tt_in, Pt_in : compressor-face total temperature (vector, degR) and pressure (vector, psi)
    Rline : map R-line (vector; the off-design Newton unknown)
    N_rel : mechanical speed / design (vector)
    Tt_in_des, Pt_in_des, PR_des, eff_des : design values (vector; degR, psi, -, -)

    Outputs
    -------
    Nc_rel : corrected speed / design (vector)
    PR : total pressure ratio (vector)
    Wc_rel : corrected flow / design (vector)
    W_rel : air mass flow / design (vector)
    eff : isentropic efficiency (vector)
    SMN : surge (stall) margin at constant corrected speed (vector, fraction)
    choke_margin : corrected-flow margin to the map's last R-line (vector, fraction)

    Options
    -------
    num_nodes : number of analysis points
    map : NPSS map file name in ``maps/`` (or a path, or an NpssMap); EngineConfig ``compressor_map``
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)
        self.options.declare("map", default="compressor_cc2.map")

    def setup(self):
        nn = self.options["num_nodes"]
        m = load_map(self.options["map"])
        self._t = MapTables(m, ("WcMap", "PRmap", "effMap"), ("NcMap", "RlineMap"), self.msginfo)
        try:
            self._nc0, self._r0, self._rs = (m.scalars[k] for k in ("NcMapDes", "RlineMapDes", "RlineStall"))
        except KeyError as err:
            raise ValueError(f"{self.msginfo}: compressor map lacks scalar {err}") from None
        self._rc = float(self._t.grids[1][-1])
        self._des = {n: float(np.real(self._t(n, [self._nc0], [self._r0])[0][0])) for n in ("WcMap", "PRmap", "effMap")}
        o = np.ones(nn)
        self.add_input("Tt_in", val=510.0 * o, units="degR")
        self.add_input("Pt_in", val=10.0 * o, units="psi")
        self.add_input("Rline", val=self._r0 * o)
        self.add_input("N_rel", val=o)
        self.add_input("Tt_in_des", val=510.0 * o, units="degR")
        self.add_input("Pt_in_des", val=10.0 * o, units="psi")
        self.add_input("PR_des", val=8.5 * o)
        self.add_input("eff_des", val=0.8 * o)
        self.add_output("Nc_rel", val=o)
        self.add_output("PR", val=8.5 * o)
        self.add_output("Wc_rel", val=o)
        self.add_output("W_rel", val=o)
        self.add_output("eff", val=0.8 * o)
        self.add_output("SMN", val=0.2 * o)
        self.add_output("choke_margin", val=0.01 * o)
        sp = ["Tt_in", "Tt_in_des", "N_rel"]
        th.declare_diag(self, "Nc_rel", sp, nn)
        th.declare_diag(self, "PR", sp + ["Rline", "PR_des"], nn)
        th.declare_diag(self, "Wc_rel", sp + ["Rline"], nn)
        th.declare_diag(self, "W_rel", sp + ["Rline", "Pt_in", "Pt_in_des"], nn)
        th.declare_diag(self, "eff", sp + ["Rline", "eff_des"], nn)
        th.declare_diag(self, "SMN", sp + ["Rline", "PR_des"], nn)
        th.declare_diag(self, "choke_margin", sp + ["Rline"], nn)

    def _state(self, i):
        if np.any(th.real(i["PR_des"]) <= 1.0):
            raise om.AnalysisError(f"{self.pathname}: input PR_des = {th.real(i['PR_des'])} must be > 1")
        for n in ("Tt_in", "Tt_in_des", "Pt_in", "Pt_in_des", "N_rel"):
            if np.any(th.real(i[n]) <= 0.0):
                raise om.AnalysisError(f"{self.pathname}: input {n} = {th.real(i[n])} must be > 0")
        r = np.sqrt(i["Tt_in_des"] / i["Tt_in"])
        Nc = i["N_rel"] * r
        x = self._nc0 * Nc
        R = i["Rline"]
        self._t.check_range(x, R)
        Rs, Rc = self._rs + 0.0 * R, self._rc + 0.0 * R
        self._t.prefetch((x, R), (x, Rs), (x, Rc))  # all tables at the three R-lines in one evaluation
        tab = {n: self._t(n, x, R) for n in ("WcMap", "PRmap", "effMap")}
        stall = {n: self._t(n, x, Rs) for n in ("WcMap", "PRmap")}
        choke = self._t("WcMap", x, Rc)
        eff = i["eff_des"] * tab["effMap"][0] / self._des["effMap"]
        Wc = tab["WcMap"][0] / self._des["WcMap"]
        if (
            np.any(th.real(eff) <= 0.0)
            or np.any(th.real(eff) > 1.0)
            or np.any(th.real(Wc) <= 0.0)
            or np.any(th.real(tab["PRmap"][0]) <= 1.0)
        ):
            raise om.AnalysisError(
                f"{self.pathname}: operating point (Nc {th.real(Nc)} x design, Rline "
                f"{th.real(R)}) is off the compressor map (efficiency {th.real(eff)})"
            )
        return r, Nc, x, R, tab, stall, choke, eff, Wc

    def compute(self, inputs, outputs):
        i = inputs
        r, Nc, x, R, tab, stall, choke, eff, Wc = self._cached_state(i)
        k = (i["PR_des"] - 1.0) / (self._des["PRmap"] - 1.0)
        PR = 1.0 + k * (tab["PRmap"][0] - 1.0)
        PRs = 1.0 + k * (stall["PRmap"][0] - 1.0)
        outputs["Nc_rel"] = Nc
        outputs["PR"] = PR
        outputs["Wc_rel"] = Wc
        outputs["W_rel"] = Wc * (i["Pt_in"] / i["Pt_in_des"]) * r
        outputs["eff"] = eff
        outputs["SMN"] = (tab["WcMap"][0] / stall["WcMap"][0]) / (PR / PRs) - 1.0
        outputs["choke_margin"] = choke[0] / tab["WcMap"][0] - 1.0

    def compute_partials(self, inputs, J):
        i = inputs
        r, Nc, x, R, tab, stall, choke, eff, Wc = self._cached_state(i)
        T, Td = i["Tt_in"], i["Tt_in_des"]
        dr = {"Tt_in": -r / (2.0 * T), "Tt_in_des": r / (2.0 * Td)}
        dNc = linear_combination((i["N_rel"], dr), (1.0, {"N_rel": r}))
        dx = linear_combination((self._nc0, dNc))

        def dtab(v):  # partial dict of a looked-up value (value, d/dx, d/dR)
            return linear_combination((v[1], dx), (1.0, {"Rline": v[2]}))

        def dtab_x(v):  # at a fixed R-line
            return linear_combination((v[1], dx))

        den = self._des["PRmap"] - 1.0
        k = (i["PR_des"] - 1.0) / den
        PR = 1.0 + k * (tab["PRmap"][0] - 1.0)
        PRs = 1.0 + k * (stall["PRmap"][0] - 1.0)
        dPR = linear_combination((k, dtab(tab["PRmap"])), (1.0, {"PR_des": (tab["PRmap"][0] - 1.0) / den}))
        dPRs = linear_combination((k, dtab_x(stall["PRmap"])), (1.0, {"PR_des": (stall["PRmap"][0] - 1.0) / den}))
        dWc = linear_combination((1.0 / self._des["WcMap"], dtab(tab["WcMap"])))
        pr = i["Pt_in"] / i["Pt_in_des"]
        W = Wc * pr * r
        dW = linear_combination(
            (pr * r, dWc), (Wc * pr, dr), (1.0, {"Pt_in": Wc * r / i["Pt_in_des"], "Pt_in_des": -W / i["Pt_in_des"]})
        )
        de = linear_combination(
            (i["eff_des"] / self._des["effMap"], dtab(tab["effMap"])), (1.0, {"eff_des": eff / i["eff_des"]})
        )
        wm, ws = tab["WcMap"][0], stall["WcMap"][0]
        S = (wm / ws) * (PRs / PR)
        dS = linear_combination(
            (S / wm, dtab(tab["WcMap"])), (-S / ws, dtab_x(stall["WcMap"])), (S / PRs, dPRs), (-S / PR, dPR)
        )
        C = choke[0] / wm
        dC = linear_combination((1.0 / wm, dtab_x(choke)), (-C / wm, dtab(tab["WcMap"])))
        for name, d in (
            ("Nc_rel", dNc),
            ("PR", dPR),
            ("Wc_rel", dWc),
            ("W_rel", dW),
            ("eff", de),
            ("SMN", dS),
            ("choke_margin", dC),
        ):
            for kk, v in d.items():
                J[name, kk] = v
