"""Coolant pump: paper Eqs. 1-3."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.coolant import load_table
from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import (
    BTU_S_PER_KW,
    IN3_PER_FT3,
    KW_PER_PSI_FT3_S,
    add_coolant_inlet,
    any_le,
    any_lt,
    coolant_outlet,
    declare_coolant_table,
    real,
)

# Empirical pump correlation constants, paper Eqs. 2-3 (mdot lbm/s, rho lbm/in^3, displacement
# in^3/rev, weight lbm).
DISP_COEF = 0.0092
DISP_EXP = 1.3857
WEIGHT_SLOPE = 8.5942
WEIGHT_OFFSET = 2.4229


class CoolantPump(MemoizedCompute, om.ExplicitComponent):
    """Coolant pump (paper Eqs. 1-3).

    ``power_draw = W dP / (rho eta)`` (Eq. 1; eta = 1 is the paper's ideal pump). All shaft power
    ends as heat in the coolant (friction in the loop), so it is added here by the enthalpy balance
    (Eq. 7 form, NPSS ``setTotal_hP``): ``h_out = h(T_in) + power/W = h(T_in) + dP/(rho eta)``,
    ``T_out = T(h_out)`` on the coolant table, and ``heat_loss = power_draw``.
    ``displacement = 0.0092 (W/rho)^1.3857`` with W in lbm/s and rho in lbm/in^3 (Eq. 2),
    ``mass = 8.5942 displacement + 2.4229`` (Eq. 3, lbm).

    Inputs
    ------
    W : coolant mass flow (vector, lbm/s), > 0
    T_in : inlet temperature (vector, degR)
    P_in : inlet pressure (vector, psi)
    rho : coolant density (vector, lbm/ft**3), > 0
    dP : pressure rise (vector, psi)
    efficiency : pump efficiency (vector), in (0, 1]

    Outputs
    -------
    T_out : outlet temperature (vector, degR)
    P_out : outlet pressure (vector, psi)
    power_draw : shaft power (vector, kW)
    heat_loss : heat put into the coolant, = power_draw (vector, kW)
    displacement : Eq. 2 (vector, inch**3, per revolution)
    mass : Eq. 3 (vector, lbm)

    Options
    -------
    num_nodes : int
    table : str, coolant property table (file in ``maps/`` or path; default PGW30)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        declare_coolant_table(self)

    def setup(self):
        nn = self.options["num_nodes"]
        self._tab = load_table(self.options["table"])
        one = np.ones(nn)
        add_coolant_inlet(self, nn)
        self.add_input("rho", val=64.0 * one, units="lbm/ft**3", desc="coolant density")
        self.add_input("dP", val=5.0 * one, units="psi", desc="pressure rise")
        self.add_input("efficiency", val=one, desc="pump efficiency")
        self.add_output("T_out", val=550.0 * one, units="degR", desc="outlet temperature")
        self.add_output("P_out", val=35.0 * one, units="psi", desc="outlet pressure")
        self.add_output("power_draw", val=0.01 * one, units="kW", desc="shaft power (Eq. 1)")
        self.add_output("heat_loss", val=0.01 * one, units="kW", desc="heat into the coolant")
        self.add_output("displacement", val=0.1 * one, units="inch**3", desc="displacement per rev (Eq. 2)")
        self.add_output("mass", val=3.0 * one, units="lbm", desc="pump weight (Eq. 3)")
        ar = np.arange(nn)
        self.declare_partials("T_out", ["T_in", "dP", "rho", "efficiency"], rows=ar, cols=ar)
        self.declare_partials("P_out", ["P_in", "dP"], rows=ar, cols=ar, val=1.0)
        for out in ("power_draw", "heat_loss"):
            self.declare_partials(out, ["W", "dP", "rho", "efficiency"], rows=ar, cols=ar)
        for out in ("displacement", "mass"):
            self.declare_partials(out, ["W", "rho"], rows=ar, cols=ar)

    def _outlet(self, inputs):
        """``(T_out, cp_in, cp_out, specific work)``; work = dP/(rho eta) in Btu/lbm."""
        W, rho, eta = inputs["W"], inputs["rho"], inputs["efficiency"]
        if any_lt(W, 0.0):  # zero flow is a pump that does not exist (no electrical system)
            raise om.AnalysisError(f"{self.msginfo}: input 'W' = {real(W)} must be >= 0")
        for name in ("rho", "efficiency"):
            if any_le(inputs[name], 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' = {real(inputs[name])} must be > 0")
        work = inputs["dP"] * KW_PER_PSI_FT3_S * BTU_S_PER_KW / (rho * eta)
        T_out, cp_in, _d, cp_out, _h = coolant_outlet(self, self._tab, inputs["T_in"], work)
        return T_out, cp_in, cp_out, work

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        W, rho, eta = inputs["W"], inputs["rho"], inputs["efficiency"]
        T_out, _ci, _co, _w = self._memo_state(inputs, self._outlet)
        power = W * inputs["dP"] / (rho * eta) * KW_PER_PSI_FT3_S
        outputs["power_draw"] = power
        outputs["heat_loss"] = power
        outputs["T_out"] = T_out
        outputs["P_out"] = inputs["P_in"] + inputs["dP"]
        disp = DISP_COEF * (W / rho * IN3_PER_FT3) ** DISP_EXP
        outputs["displacement"] = disp
        outputs["mass"] = WEIGHT_SLOPE * disp + WEIGHT_OFFSET
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        W, rho, eta, dP = inputs["W"], inputs["rho"], inputs["efficiency"], inputs["dP"]
        K = KW_PER_PSI_FT3_S
        _T, cp_in, cp_out, work = self._memo_state(inputs, self._outlet)
        J["T_out", "T_in"] = cp_in / cp_out
        J["T_out", "dP"] = K * BTU_S_PER_KW / (rho * eta * cp_out)
        J["T_out", "rho"] = -work / (rho * cp_out)
        J["T_out", "efficiency"] = -work / (eta * cp_out)
        for out in ("power_draw", "heat_loss"):
            J[out, "W"] = dP / (rho * eta) * K
            J[out, "dP"] = W / (rho * eta) * K
            J[out, "rho"] = -W * dP / (rho**2 * eta) * K
            J[out, "efficiency"] = -W * dP / (rho * eta**2) * K
        x = W / rho * IN3_PER_FT3
        dd_dx = DISP_COEF * DISP_EXP * x ** (DISP_EXP - 1.0)
        J["displacement", "W"] = dd_dx * IN3_PER_FT3 / rho
        J["displacement", "rho"] = -dd_dx * x / rho
        J["mass", "W"] = WEIGHT_SLOPE * dd_dx * IN3_PER_FT3 / rho
        J["mass", "rho"] = -WEIGHT_SLOPE * dd_dx * x / rho
