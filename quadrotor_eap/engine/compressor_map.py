"""CompressorMap: constant-speed characteristic of the radial compressor (off design)."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


def linear_combination(*terms):
    """Sum of (coefficient, partial-dict) pairs into one partial dict."""
    out = {}
    for c, d in terms:
        for k, v in d.items():
            out[k] = out.get(k, 0.0) + c * v
    return out


class CompressorMap(th.CachedState, om.ExplicitComponent):
    """Stated constant-speed compressor characteristic for off-design operation (no paper
    equation; the paper uses NPSS default maps, which it does not publish).

    The rotors turn at constant speed and the single spool is geared to them, so the mechanical
    speed is fixed (``N_rel = 1``); the corrected speed varies only with the inlet temperature. Off
    design the operating point moves along that speed line (single-shaft matching, Saravanamuttoo,
    Rogers & Cohen, *Gas Turbine Theory*, ch. 8). The characteristic, scaled to the design point::

        Nc = N_rel * sqrt(Tt_in_des / Tt_in)                        corrected speed / design
        PR_bb - 1 = (PR_des - 1) * Nc ** speed_exponent             speed-line "backbone"
        y = 1 - (PR - 1) / (PR_bb - 1)                              position below the backbone
        Wc_rel = Nc * (1 + speedline_slope * y)                     corrected flow / design
        W_rel = Wc_rel * (Pt_in / Pt_in_des) * sqrt(Tt_in_des / Tt_in)
        eff = eff_des * (1 - loss_flow * y**2 - loss_speed * (Nc - 1)**2)

    i.e. corrected flow proportional to corrected speed at design incidence, a pressure rise
    growing with the square of blade speed (work coefficient constant, ``speed_exponent`` = 2), a
    steep, linearised radial-compressor speed line, and an efficiency falling quadratically with the
    incidence change (flow-coefficient departure) and the speed departure. Coefficients are
    EngineConfig assumptions (stated there). At the design point every ratio is 1 and
    ``eff = eff_des``, so off design at design conditions reproduces the design.

    Inputs
    ------
    Tt_in, Pt_in : compressor-face total temperature (vector, degR) and pressure (vector, psi)
    PR : pressure ratio (vector; the off-design Newton unknown)
    Tt_in_des, Pt_in_des, PR_des, eff_des : design values (vector)
    N_rel : mechanical speed / design (vector, 1 for constant rotor speed)
    speedline_slope, speed_exponent, loss_flow, loss_speed : characteristic coefficients (vector)

    Outputs
    -------
    Nc_rel : corrected speed / design (vector)
    Wc_rel : corrected flow / design (vector)
    W_rel : air mass flow / design (vector)
    eff : isentropic efficiency (vector)

    Options
    -------
    num_nodes : number of analysis points
    """

    _INPUTS = ("Tt_in", "Pt_in", "PR", "Tt_in_des", "Pt_in_des", "PR_des", "eff_des", "N_rel",
               "speedline_slope", "speed_exponent", "loss_flow", "loss_speed")

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        o = np.ones(nn)
        self.add_input("Tt_in", val=510.0 * o, units="degR")
        self.add_input("Pt_in", val=10.0 * o, units="psi")
        self.add_input("PR", val=8.5 * o)
        self.add_input("Tt_in_des", val=510.0 * o, units="degR")
        self.add_input("Pt_in_des", val=10.0 * o, units="psi")
        self.add_input("PR_des", val=8.5 * o)
        self.add_input("eff_des", val=0.8 * o)
        self.add_input("N_rel", val=o)
        self.add_input("speedline_slope", val=0.1 * o)
        self.add_input("speed_exponent", val=2.0 * o)
        self.add_input("loss_flow", val=0.5 * o)
        self.add_input("loss_speed", val=0.5 * o)
        self.add_output("Nc_rel", val=o)
        self.add_output("Wc_rel", val=o)
        self.add_output("W_rel", val=o)
        self.add_output("eff", val=0.8 * o)
        th.declare_diag(self, "Nc_rel", ["Tt_in", "Tt_in_des", "N_rel"], nn)
        th.declare_diag(self, "Wc_rel", ["Tt_in", "Tt_in_des", "N_rel", "PR", "PR_des", "speed_exponent",
                                         "speedline_slope"], nn)
        th.declare_diag(self, "W_rel", ["Tt_in", "Tt_in_des", "N_rel", "PR", "PR_des", "speed_exponent",
                                        "speedline_slope", "Pt_in", "Pt_in_des"], nn)
        th.declare_diag(self, "eff", ["Tt_in", "Tt_in_des", "N_rel", "PR", "PR_des", "speed_exponent",
                                      "eff_des", "loss_flow", "loss_speed"], nn)

    def _state(self, i):
        if np.any(th.real(i["PR"]) <= 1.0):
            raise om.AnalysisError(f"{self.pathname}: input PR = {th.real(i['PR'])} must be > 1")
        if np.any(th.real(i["PR_des"]) <= 1.0):
            raise om.AnalysisError(f"{self.pathname}: input PR_des = {th.real(i['PR_des'])} must be > 1")
        r = np.sqrt(i["Tt_in_des"] / i["Tt_in"])
        Nc = i["N_rel"] * r
        A = (i["PR_des"] - 1.0) * Nc ** i["speed_exponent"]
        y = 1.0 - (i["PR"] - 1.0) / A
        s = i["speedline_slope"]
        Wc = Nc * (1.0 + s * y)
        Wrel = Wc * (i["Pt_in"] / i["Pt_in_des"]) * r
        eff = i["eff_des"] * (1.0 - i["loss_flow"] * y ** 2 - i["loss_speed"] * (Nc - 1.0) ** 2)
        if np.any(th.real(eff) <= 0.0) or np.any(th.real(Wc) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: operating point PR = {th.real(i['PR'])} is off the "
                                   f"characteristic (efficiency {th.real(eff)}, flow {th.real(Wc)})")
        return r, Nc, A, y, Wc, Wrel, eff

    def compute(self, inputs, outputs):
        r, Nc, A, y, Wc, Wrel, eff = self._cached_state(inputs)
        outputs["Nc_rel"] = Nc
        outputs["Wc_rel"] = Wc
        outputs["W_rel"] = Wrel
        outputs["eff"] = eff

    def compute_partials(self, inputs, J):
        i = inputs
        r, Nc, A, y, Wc, Wrel, eff = self._cached_state(i)
        T, Td, b, s = i["Tt_in"], i["Tt_in_des"], i["speed_exponent"], i["speedline_slope"]
        dr = {"Tt_in": -r / (2.0 * T), "Tt_in_des": r / (2.0 * Td)}
        dNc = linear_combination((i["N_rel"], dr), (1.0, {"N_rel": r}))
        dA = linear_combination((b * A / Nc, dNc), (1.0, {"PR_des": Nc ** b, "speed_exponent": A * np.log(Nc)}))
        dy = linear_combination(((i["PR"] - 1.0) / A ** 2, dA), (1.0, {"PR": -1.0 / A}))
        dWc = linear_combination((1.0 + s * y, dNc), (Nc * s, dy), (1.0, {"speedline_slope": Nc * y}))
        pr = i["Pt_in"] / i["Pt_in_des"]
        dW = linear_combination((pr * r, dWc), (pr * Wc, dr),
                  (1.0, {"Pt_in": Wc * r / i["Pt_in_des"], "Pt_in_des": -Wrel / i["Pt_in_des"]}))
        kc, kn, ed = i["loss_flow"], i["loss_speed"], i["eff_des"]
        de = linear_combination((-2.0 * ed * kc * y, dy), (-2.0 * ed * kn * (Nc - 1.0), dNc),
                  (1.0, {"eff_des": eff / ed, "loss_flow": -ed * y ** 2, "loss_speed": -ed * (Nc - 1.0) ** 2}))
        for name, d in (("Nc_rel", dNc), ("Wc_rel", dWc), ("W_rel", dW), ("eff", de)):
            for k, v in d.items():
                J[name, k] = v
