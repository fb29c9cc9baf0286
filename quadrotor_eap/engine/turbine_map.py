"""TurbineMap: the turbine's performance map (NPSS syntax, ``maps/``), scaled NPSS-style."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th
from ._map_table import MapTables, load_map
from .compressor_map import linear_combination


class TurbineMap(th.CachedState, om.ExplicitComponent):
    """Turbine off-design performance from a published map (no paper equation). Map read from an
    NPSS-syntax file (tables ``TB_WpMap`` flow parameter and ``TB_effMap`` vs corrected speed ``NpMap``
    and pressure ratio ``PRmap``; scalars ``NpMapDes``, ``PRmapDes``), scaled NPSS-style at the design
    point (``s_Np = Np_des/NpMapDes``, ``s_PR = (PR_des-1)/(PRmapDes-1)``, ``s_Wp = Wp_des/WpMapDes``,
    ``s_eff = eff_des/effMapDes``; pyCycle ``turbine_map.py``), as ratios to the design state::

        PR     = Pt_in / Pt_out,   Pt_out = P_back * exhaust_pressure_ratio
        NpMap  = NpMapDes * N_rel * sqrt(Tt_in_des / Tt_in)
        PRmap  = 1 + (PR - 1) * (PRmapDes - 1) / (PR_des - 1),   PR_des = Pt_in_des / Pt_out_des
        flow_error = W_rel (1+far)/(1+far_des) sqrt(Tt_in/Tt_in_des) (Pt_in_des/Pt_in)
                     / (WpMap(NpMap, PRmap) / WpMapDes) - 1          (driven to 0 by the Newton)
        eff    = eff_des * effMap(NpMap, PRmap) / effMapDes

    The flow parameter ``W sqrt(T)/P`` of the gas (``W (1 + far)``) is matched to the map: nearly
    constant where the nozzle guide vanes choke, falling at low pressure ratio. ``P_back`` and
    ``exhaust_pressure_ratio`` are the same inputs as :class:`Turbine` (for a gas-generator turbine
    ``P_back`` is the interstage pressure and the ratio 1).

    Inputs
    ------
    Tt_in, Pt_in, far : turbine inlet state (vector; degR, psi, -)
    W_rel : air flow / design air flow (vector)
    P_back, exhaust_pressure_ratio : exit pressure = P_back * ratio (vector; psi, -)
    N_rel : mechanical speed / design (vector)
    Tt_in_des, Pt_in_des, Pt_out_des, far_des, eff_des : design values (vector)

    Outputs
    -------
    flow_error : flow-compatibility residual (vector)
    Np_rel : corrected speed / design (vector)
    PR : total pressure ratio (vector)
    eff : isentropic efficiency (vector)

    Options
    -------
    num_nodes : number of analysis points
    map : NPSS map file name in ``maps/`` (or a path, or an NpssMap)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)
        self.options.declare("map", default="turbine_ax3.map")

    def setup(self):
        nn = self.options["num_nodes"]
        m = load_map(self.options["map"])
        self._t = MapTables(m, ("WpMap", "effMap"), ("NpMap", "PRmap"), self.msginfo)
        try:
            self._np0, self._pr0 = m.scalars["NpMapDes"], m.scalars["PRmapDes"]
        except KeyError as err:
            raise ValueError(f"{self.msginfo}: turbine map lacks scalar {err}") from None
        self._des = {n: float(np.real(self._t(n, [self._np0], [self._pr0])[0][0])) for n in ("WpMap", "effMap")}
        o = np.ones(nn)
        self.add_input("Tt_in", val=2200.0 * o, units="degR")
        self.add_input("Pt_in", val=80.0 * o, units="psi")
        self.add_input("far", val=0.02 * o)
        self.add_input("W_rel", val=o)
        self.add_input("P_back", val=10.1 * o, units="psi")
        self.add_input("exhaust_pressure_ratio", val=1.04 * o)
        self.add_input("N_rel", val=o)
        self.add_input("Tt_in_des", val=2200.0 * o, units="degR")
        self.add_input("Pt_in_des", val=80.0 * o, units="psi")
        self.add_input("Pt_out_des", val=10.5 * o, units="psi")
        self.add_input("far_des", val=0.02 * o)
        self.add_input("eff_des", val=0.85 * o)
        self.add_output("flow_error", val=0.0 * o)
        self.add_output("Np_rel", val=o)
        self.add_output("PR", val=7.6 * o)
        self.add_output("eff", val=0.85 * o)
        sp = ["Tt_in", "Tt_in_des", "N_rel"]
        pr = ["Pt_in", "P_back", "exhaust_pressure_ratio", "Pt_in_des", "Pt_out_des"]
        th.declare_diag(self, "Np_rel", sp, nn)
        th.declare_diag(self, "PR", ["Pt_in", "P_back", "exhaust_pressure_ratio"], nn)
        th.declare_diag(self, "eff", sp + pr + ["eff_des"], nn)
        th.declare_diag(self, "flow_error", sp + pr + ["W_rel", "far", "far_des"], nn)

    def _state(self, i):
        for n in ("Tt_in", "Tt_in_des", "Pt_in", "Pt_in_des", "Pt_out_des", "N_rel", "P_back"):
            if np.any(th.real(i[n]) <= 0.0):
                raise om.AnalysisError(f"{self.pathname}: input {n} = {th.real(i[n])} must be > 0")
        Pout = i["P_back"] * i["exhaust_pressure_ratio"]
        PR = i["Pt_in"] / Pout
        PRd = i["Pt_in_des"] / i["Pt_out_des"]
        if np.any(th.real(PR) <= 1.0) or np.any(th.real(PRd) <= 1.0):
            raise om.AnalysisError(
                f"{self.pathname}: exit pressure {th.real(Pout)} psi >= Pt_in = "
                f"{th.real(i['Pt_in'])} psi (no expansion possible)"
            )
        r = np.sqrt(i["Tt_in_des"] / i["Tt_in"])
        x = self._np0 * i["N_rel"] * r
        kp = (self._pr0 - 1.0) / (PRd - 1.0)
        y = 1.0 + (PR - 1.0) * kp
        self._t.check_range(x, y)
        wp, ef = self._t("WpMap", x, y), self._t("effMap", x, y)
        eff = i["eff_des"] * ef[0] / self._des["effMap"]
        if np.any(th.real(wp[0]) <= 0.0) or np.any(th.real(eff) <= 0.0) or np.any(th.real(eff) > 1.0):
            raise om.AnalysisError(
                f"{self.pathname}: operating point (Np {th.real(x)}, PRmap {th.real(y)}) is off "
                f"the turbine map (efficiency {th.real(eff)})"
            )
        q = (1.0 + i["far"]) / (1.0 + i["far_des"]) / r * i["Pt_in_des"] / i["Pt_in"]
        return Pout, PR, PRd, r, x, kp, y, wp, ef, eff, q

    def compute(self, inputs, outputs):
        Pout, PR, PRd, r, x, kp, y, wp, ef, eff, q = self._cached_state(inputs)
        outputs["flow_error"] = inputs["W_rel"] * q * self._des["WpMap"] / wp[0] - 1.0
        outputs["Np_rel"] = inputs["N_rel"] * r
        outputs["PR"] = PR
        outputs["eff"] = eff

    def compute_partials(self, inputs, J):
        i = inputs
        Pout, PR, PRd, r, x, kp, y, wp, ef, eff, q = self._cached_state(i)
        T, Td = i["Tt_in"], i["Tt_in_des"]
        dr = {"Tt_in": -r / (2.0 * T), "Tt_in_des": r / (2.0 * Td)}
        dNp = linear_combination((i["N_rel"], dr), (1.0, {"N_rel": r}))
        dx = linear_combination((self._np0, dNp))
        dPR = {
            "Pt_in": 1.0 / Pout,
            "P_back": -PR / i["P_back"],
            "exhaust_pressure_ratio": -PR / i["exhaust_pressure_ratio"],
        }
        dPRd = {"Pt_in_des": 1.0 / i["Pt_out_des"], "Pt_out_des": -PRd / i["Pt_out_des"]}
        dy = linear_combination((kp, dPR), (-(PR - 1.0) * kp / (PRd - 1.0), dPRd))
        dwp = linear_combination((wp[1], dx), (wp[2], dy))
        def_ = linear_combination((ef[1], dx), (ef[2], dy))
        de = linear_combination((i["eff_des"] / self._des["effMap"], def_), (1.0, {"eff_des": eff / i["eff_des"]}))
        F = i["W_rel"] * q * self._des["WpMap"] / wp[0]
        dq = linear_combination(
            (-q / r, dr),
            (
                1.0,
                {
                    "far": q / (1.0 + i["far"]),
                    "far_des": -q / (1.0 + i["far_des"]),
                    "Pt_in_des": q / i["Pt_in_des"],
                    "Pt_in": -q / i["Pt_in"],
                },
            ),
        )
        dF = linear_combination((F / q, dq), (-F / wp[0], dwp), (1.0, {"W_rel": q * self._des["WpMap"] / wp[0]}))
        for name, d in (("Np_rel", dNp), ("PR", dPR), ("eff", de), ("flow_error", dF)):
            for kk, v in d.items():
                J[name, kk] = v
