"""Well-mixed coolant inventory of a cooling loop, with an on/off HX bypass (paper Eq. 8 form)."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.tms._common import BTU_S_PER_KW, real

__all__ = ["CoolantReservoir"]


class CoolantReservoir(om.ExplicitComponent):
    """The loop's coolant inventory (plus the HX core metal) lumped as one well-mixed thermal mass at
    the pump inlet: the transient counterpart of the steady loop closure (HX exit = pump inlet).

    The coolant returning from the HX (a fraction ``bypass`` of the flow routed around the HX core)
    mixes into the inventory at temperature ``T``:

    * ``T_return = (1 - bypass) T_hx_out + bypass T_hx_in``
    * ``heat_capacity = coolant_mass cp + hx_mass hx_cp``
    * Eq. 8: ``dT_dt = W cp (T_return - T) / heat_capacity``
    * ``Q_net = W cp (T_return - T)`` (heat into the inventory),
      ``Q_rejected = W cp (T_hx_in - T_return)`` (heat the HX passes to the air).

    ``T_hx_out`` is the HX outlet computed with the whole coolant flow, so the bypass is exact for the
    on/off states 0 (normal) and 1 (HX isolated, nothing rejected); intermediate values are a
    mixing approximation. In steady state ``T = T_return``: the steady loop closure.

    Inputs
    ------
    W : coolant mass flow (vector, lbm/s), > 0
    cp : coolant specific heat (vector, Btu/(lbm*degR)), > 0
    T : inventory (pump-inlet) temperature (vector, degR)
    T_hx_in, T_hx_out : coolant at the HX inlet and outlet (vector, degR)
    bypass : fraction of the coolant bypassing the HX (vector, -), in [0, 1]
    coolant_mass : coolant inventory (vector, lbm), >= 0
    hx_mass : HX core mass lumped with the coolant (vector, lbm), >= 0
    hx_cp : HX core specific heat (vector, Btu/(lbm*degR)), >= 0

    Outputs
    -------
    T_return : coolant entering the inventory (vector, degR)
    heat_capacity : coolant + HX core heat capacity (vector, Btu/degR), > 0 required
    dT_dt : Eq. 8 rate of T (vector, degR/s)
    Q_net : heat into the inventory (vector, kW)
    Q_rejected : heat passed to the air (vector, kW)

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        self.add_input("W", val=one, units="lbm/s", desc="coolant mass flow")
        self.add_input("cp", val=0.9 * one, units="Btu/(lbm*degR)", desc="coolant specific heat")
        self.add_input("T", val=550.0 * one, units="degR", desc="inventory temperature (pump inlet)")
        self.add_input("T_hx_in", val=570.0 * one, units="degR", desc="coolant at the HX inlet")
        self.add_input("T_hx_out", val=550.0 * one, units="degR", desc="coolant at the HX outlet")
        self.add_input("bypass", val=0.0 * one, desc="fraction of the coolant bypassing the HX")
        self.add_input("coolant_mass", val=one, units="lbm", desc="coolant inventory")
        self.add_input("hx_mass", val=0.0 * one, units="lbm", desc="HX core mass")
        self.add_input("hx_cp", val=0.2 * one, units="Btu/(lbm*degR)", desc="HX core specific heat")
        self.add_output("T_return", val=550.0 * one, units="degR", desc="coolant entering the inventory")
        self.add_output("heat_capacity", val=one, units="Btu/degR", desc="coolant + HX core heat capacity")
        self.add_output("dT_dt", val=0.0 * one, units="degR/s", desc="Eq. 8 rate of T")
        self.add_output("Q_net", val=0.0 * one, units="kW", desc="heat into the inventory")
        self.add_output("Q_rejected", val=one, units="kW", desc="heat passed to the air")
        ar = np.arange(nn)
        self.declare_partials("T_return", ["T_hx_in", "T_hx_out", "bypass"], rows=ar, cols=ar)
        self.declare_partials("heat_capacity", ["coolant_mass", "cp", "hx_mass", "hx_cp"], rows=ar, cols=ar)
        wrt = ["W", "cp", "T", "T_hx_in", "T_hx_out", "bypass"]
        self.declare_partials("Q_net", wrt, rows=ar, cols=ar)
        self.declare_partials("Q_rejected", ["W", "cp", "T_hx_in", "T_hx_out", "bypass"], rows=ar, cols=ar)
        self.declare_partials("dT_dt", wrt + ["coolant_mass", "hx_mass", "hx_cp"], rows=ar, cols=ar)

    def _check(self, inputs):
        for name in ("W", "cp"):
            if np.any(real(inputs[name]) <= 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' = {real(inputs[name])} must be > 0")
        for name in ("coolant_mass", "hx_mass", "hx_cp"):
            if np.any(real(inputs[name]) < 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' must be >= 0")
        b = real(inputs["bypass"])
        if np.any(b < 0.0) or np.any(b > 1.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'bypass' must be in [0, 1] (got {b.min():g}..{b.max():g})")

    def compute(self, inputs, outputs):
        self._check(inputs)
        W, cp, b = inputs["W"], inputs["cp"], inputs["bypass"]
        Tr = (1.0 - b) * inputs["T_hx_out"] + b * inputs["T_hx_in"]
        C = inputs["coolant_mass"] * cp + inputs["hx_mass"] * inputs["hx_cp"]
        if np.any(real(C) <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: heat capacity must be > 0 (inputs 'coolant_mass', 'hx_mass')")
        q = W * cp * (Tr - inputs["T"])
        outputs["T_return"] = Tr
        outputs["heat_capacity"] = C
        outputs["dT_dt"] = q / C
        outputs["Q_net"] = q / BTU_S_PER_KW
        outputs["Q_rejected"] = W * cp * (inputs["T_hx_in"] - Tr) / BTU_S_PER_KW

    def compute_partials(self, inputs, J):
        K = BTU_S_PER_KW
        W, cp, b = inputs["W"], inputs["cp"], inputs["bypass"]
        Ti, To, T = inputs["T_hx_in"], inputs["T_hx_out"], inputs["T"]
        mc, mh, ch = inputs["coolant_mass"], inputs["hx_mass"], inputs["hx_cp"]
        Tr = (1.0 - b) * To + b * Ti
        C = mc * cp + mh * ch
        dTr = {"T_hx_in": b, "T_hx_out": 1.0 - b, "bypass": Ti - To}
        for k, v in dTr.items():
            J["T_return", k] = v
        J["heat_capacity", "coolant_mass"] = cp
        J["heat_capacity", "cp"] = mc
        J["heat_capacity", "hx_mass"] = ch
        J["heat_capacity", "hx_cp"] = mh
        d = Tr - T
        WC = W * cp
        q = WC * d
        # Q_net = W cp (Tr - T)
        dq = {"W": cp * d, "cp": W * d, "T": -WC, "T_hx_in": WC * b, "T_hx_out": WC * (1.0 - b),
              "bypass": WC * (Ti - To)}
        for k, v in dq.items():
            J["Q_net", k] = v / K
            J["dT_dt", k] = v / C
        J["dT_dt", "cp"] = W * d / C - q * mc / C ** 2
        J["dT_dt", "coolant_mass"] = -q * cp / C ** 2
        J["dT_dt", "hx_mass"] = -q * ch / C ** 2
        J["dT_dt", "hx_cp"] = -q * mh / C ** 2
        # Q_rejected = W cp (Ti - Tr) = W cp (1 - b)(Ti - To)
        e = (1.0 - b) * (Ti - To)
        J["Q_rejected", "W"] = cp * e / K
        J["Q_rejected", "cp"] = W * e / K
        J["Q_rejected", "T_hx_in"] = WC * (1.0 - b) / K
        J["Q_rejected", "T_hx_out"] = -WC * (1.0 - b) / K
        J["Q_rejected", "bypass"] = -WC * (Ti - To) / K
