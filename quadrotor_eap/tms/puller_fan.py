"""Puller fan of a cooling loop's air side (paper Sec. III.B, NPSS compressor element)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties import gas
from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import BTU_S_PER_KW, any_gt, any_le, any_lt, real


class PullerFan(MemoizedCompute, om.ExplicitComponent):
    """Puller fan downstream of the heat exchanger, switched on or off at each point.

    Effective pressure ratio ``PRe = 1 + fan_on (PR - 1)`` (fan_on = 1 on, 0 off: a windmilling fan
    is taken as lossless), ``Pt_out = PRe Pt_in``; temperature rise
    ``dTt = Tt_in (PRe^((g-1)/g) - 1)/eta`` with g and cp of dry air at ``Tt_in``; ``Tt_out = Tt_in +
    dTt``; ``power_draw = W cp dTt``; ``mass = specific_weight * W_rated`` (design air flow).

    Inputs
    ------
    W : air mass flow (vector, lbm/s)
    Tt_in : inlet total temperature (vector, degR)
    Pt_in : inlet total pressure (vector, psi)
    PR : pressure ratio when on (vector, >= 1)
    efficiency : isentropic efficiency (vector, 0-1]
    fan_on : 1 on / 0 off (vector; values between interpolate PR)
    W_rated : design air flow (vector, lbm/s)
    specific_weight : weight per unit design flow (vector, s = lbm/(lbm/s))

    Outputs
    -------
    Tt_out (degR), Pt_out (psi), power_draw (kW), mass (lbm) (all vector)

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        self.add_input("W", val=one, units="lbm/s", desc="air mass flow")
        self.add_input("Tt_in", val=540.0 * one, units="degR", desc="inlet total temperature")
        self.add_input("Pt_in", val=10.0 * one, units="psi", desc="inlet total pressure")
        self.add_input("PR", val=1.02 * one, desc="pressure ratio when on")
        self.add_input("efficiency", val=0.7 * one, desc="isentropic efficiency")
        self.add_input("fan_on", val=one, desc="1 on, 0 off")
        self.add_input("W_rated", val=one, units="lbm/s", desc="design air flow")
        self.add_input("specific_weight", val=0.0 * one, units="s", desc="weight per unit design flow")
        self.add_output("Tt_out", val=540.0 * one, units="degR", desc="outlet total temperature")
        self.add_output("Pt_out", val=10.0 * one, units="psi", desc="outlet total pressure")
        self.add_output("power_draw", val=one, units="kW", desc="fan power")
        self.add_output("mass", val=0.0 * one, units="lbm", desc="fan weight")
        ar = np.arange(nn)
        self.declare_partials("Pt_out", ["Pt_in", "PR", "fan_on"], rows=ar, cols=ar)
        self.declare_partials("Tt_out", ["Tt_in", "PR", "fan_on", "efficiency"], rows=ar, cols=ar)
        self.declare_partials("power_draw", ["W", "Tt_in", "PR", "fan_on", "efficiency"], rows=ar, cols=ar)
        self.declare_partials("mass", ["W_rated", "specific_weight"], rows=ar, cols=ar)

    def _parts(self, i):
        T, PR, on, eta = i["Tt_in"], i["PR"], i["fan_on"], i["efficiency"]
        if any_lt(PR, 1.0) or any_le(eta, 0.0) or any_gt(eta, 1.0):
            raise om.AnalysisError(
                f"{self.msginfo}: inputs 'PR' ({real(PR)}) must be >= 1 and 'efficiency' ({real(eta)}) in (0, 1]"
            )
        if any_lt(on, 0.0) or any_gt(on, 1.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'fan_on' = {real(on)} must be in [0, 1]")
        try:
            cp, dcp, g, dg = gas.cp_gamma(T)
        except gas.PropertyRangeError as err:
            raise om.AnalysisError(f"{self.msginfo}: input 'Tt_in': {err}") from None
        pre = 1.0 + on * (PR - 1.0)
        b = (g - 1.0) / g
        x = pre**b - 1.0
        dx_dpre = b * pre ** (b - 1.0)
        dx_dT = pre**b * np.log(pre) * dg / g**2
        return T, PR, on, eta, cp, dcp, pre, x, dx_dpre, dx_dT

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        T, PR, on, eta, cp, dcp, pre, x, _a, _b = self._memo_state(inputs, self._parts)
        dTt = T * x / eta
        outputs["Pt_out"] = inputs["Pt_in"] * pre
        outputs["Tt_out"] = T + dTt
        outputs["power_draw"] = inputs["W"] * cp * dTt / BTU_S_PER_KW
        outputs["mass"] = inputs["specific_weight"] * inputs["W_rated"]
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        T, PR, on, eta, cp, dcp, pre, x, dx_dpre, dx_dT = self._memo_state(inputs, self._parts)
        W = inputs["W"]
        dTt = T * x / eta
        J["Pt_out", "Pt_in"] = pre
        J["Pt_out", "PR"] = inputs["Pt_in"] * on
        J["Pt_out", "fan_on"] = inputs["Pt_in"] * (PR - 1.0)
        ddTt_dT = (x + T * dx_dT) / eta
        ddTt_dPR = T * dx_dpre * on / eta
        ddTt_don = T * dx_dpre * (PR - 1.0) / eta
        ddTt_deta = -dTt / eta
        J["Tt_out", "Tt_in"] = 1.0 + ddTt_dT
        J["Tt_out", "PR"] = ddTt_dPR
        J["Tt_out", "fan_on"] = ddTt_don
        J["Tt_out", "efficiency"] = ddTt_deta
        k = 1.0 / BTU_S_PER_KW
        J["power_draw", "W"] = cp * dTt * k
        J["power_draw", "Tt_in"] = W * (dcp * dTt + cp * ddTt_dT) * k
        J["power_draw", "PR"] = W * cp * ddTt_dPR * k
        J["power_draw", "fan_on"] = W * cp * ddTt_don * k
        J["power_draw", "efficiency"] = W * cp * ddTt_deta * k
        J["mass", "W_rated"] = inputs["specific_weight"]
        J["mass", "specific_weight"] = inputs["W_rated"]
