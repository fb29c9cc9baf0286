"""Well-mixed coolant inventory of a cooling loop, with an on/off HX bypass (paper Eq. 8 form)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.coolant import load_table
from quadrotor_eap.tms import BTU_S_PER_KW, declare_coolant_table, real

__all__ = ["CoolantReservoir"]


class CoolantReservoir(om.ExplicitComponent):
    """The loop's coolant inventory (plus the HX core metal) lumped as one well-mixed thermal mass at
    the pump inlet: the transient counterpart of the steady loop closure (HX exit = pump inlet).

    The coolant returning from the HX (a fraction ``bypass`` of the flow routed around the HX core)
    mixes into the inventory at temperature ``T``; every heat flow is an enthalpy difference (paper
    Eq. 7, ``h`` of the coolant table, ``properties.coolant``), so it closes with the enthalpy
    balances of the loop's elements:

    * adiabatic mixing ``h_return = (1 - bypass) h(T_hx_out) + bypass h(T_hx_in)``,
      ``T_return = T(h_return)``
    * ``heat_capacity = coolant_mass cp(T) + hx_mass hx_cp`` (d(enthalpy)/dT of the inventory)
    * Eq. 8: ``dT_dt = Q_net / heat_capacity``
    * ``Q_net = W (h_return - h(T))`` (heat into the inventory),
      ``Q_rejected = W (h(T_hx_in) - h_return)`` (heat the HX passes to the air).

    ``T_hx_out`` is the HX outlet computed with the whole coolant flow, so the bypass is exact for the
    on/off states 0 (normal) and 1 (HX isolated, nothing rejected); intermediate values are a
    mixing approximation. In steady state ``T = T_return``: the steady loop closure.

    Inputs
    ------
    W : coolant mass flow (vector, lbm/s), > 0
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
    table : str, coolant property table (file in ``maps/`` or path; default PGW30)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        declare_coolant_table(self)

    def setup(self):
        nn = self.options["num_nodes"]
        self._tab = load_table(self.options["table"])
        one = np.ones(nn)
        self.add_input("W", val=one, units="lbm/s", desc="coolant mass flow")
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
        self.declare_partials("heat_capacity", ["coolant_mass", "T", "hx_mass", "hx_cp"], rows=ar, cols=ar)
        wrt = ["W", "T", "T_hx_in", "T_hx_out", "bypass"]
        self.declare_partials("Q_net", wrt, rows=ar, cols=ar)
        self.declare_partials("Q_rejected", ["W", "T_hx_in", "T_hx_out", "bypass"], rows=ar, cols=ar)
        self.declare_partials("dT_dt", wrt + ["coolant_mass", "hx_mass", "hx_cp"], rows=ar, cols=ar)

    def _check(self, inputs):
        if np.any(real(inputs["W"]) <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'W' = {real(inputs['W'])} must be > 0")
        for name in ("coolant_mass", "hx_mass", "hx_cp"):
            if np.any(real(inputs[name]) < 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' must be >= 0")
        b = real(inputs["bypass"])
        if np.any(b < 0.0) or np.any(b > 1.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'bypass' must be in [0, 1] (got {b.min():g}..{b.max():g})")
        for name in ("T", "T_hx_in", "T_hx_out"):
            if not np.all(np.isfinite(real(inputs[name]))) or np.any(real(inputs[name]) <= 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' = {real(inputs[name])} degR must be > 0")

    def _state(self, inputs):
        self._check(inputs)
        tab, b = self._tab, inputs["bypass"]
        h, cp, dcp = tab.enthalpy(inputs["T"])
        hi, cpi, _di = tab.enthalpy(inputs["T_hx_in"])
        ho, cpo, _do = tab.enthalpy(inputs["T_hx_out"])
        hr = (1.0 - b) * ho + b * hi
        try:
            Tr, cpr = tab.temperature(hr, T_guess=real((1.0 - b) * inputs["T_hx_out"] + b * inputs["T_hx_in"]))
        except ValueError as err:
            raise om.AnalysisError(f"{self.msginfo}: {err}") from None
        C = inputs["coolant_mass"] * cp + inputs["hx_mass"] * inputs["hx_cp"]
        if np.any(real(C) <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: heat capacity must be > 0 (inputs 'coolant_mass', 'hx_mass')")
        return dict(h=h, cp=cp, dcp=dcp, hi=hi, cpi=cpi, ho=ho, cpo=cpo, hr=hr, Tr=Tr, cpr=cpr, C=C)

    def compute(self, inputs, outputs):
        s = self._state(inputs)
        W = inputs["W"]
        q = W * (s["hr"] - s["h"])
        outputs["T_return"] = s["Tr"]
        outputs["heat_capacity"] = s["C"]
        outputs["dT_dt"] = q / s["C"]
        outputs["Q_net"] = q / BTU_S_PER_KW
        outputs["Q_rejected"] = W * (s["hi"] - s["hr"]) / BTU_S_PER_KW

    def compute_partials(self, inputs, J):
        K = BTU_S_PER_KW
        s = self._state(inputs)
        W, b = inputs["W"], inputs["bypass"]
        mc, mh, ch = inputs["coolant_mass"], inputs["hx_mass"], inputs["hx_cp"]
        C, cp, cpi, cpo, cpr = s["C"], s["cp"], s["cpi"], s["cpo"], s["cpr"]
        dhi = s["hi"] - s["ho"]
        # h_return and its derivatives
        dhr = {"T_hx_in": b * cpi, "T_hx_out": (1.0 - b) * cpo, "bypass": dhi}
        for k, v in dhr.items():
            J["T_return", k] = v / cpr
        J["heat_capacity", "coolant_mass"] = cp
        J["heat_capacity", "T"] = mc * s["dcp"]
        J["heat_capacity", "hx_mass"] = ch
        J["heat_capacity", "hx_cp"] = mh
        q = W * (s["hr"] - s["h"])
        # Q_net = W (h_return - h(T))
        dq = {
            "W": s["hr"] - s["h"],
            "T": -W * cp,
            "T_hx_in": W * dhr["T_hx_in"],
            "T_hx_out": W * dhr["T_hx_out"],
            "bypass": W * dhi,
        }
        for k, v in dq.items():
            J["Q_net", k] = v / K
            J["dT_dt", k] = v / C
        J["dT_dt", "T"] = -W * cp / C - q * mc * s["dcp"] / C**2
        J["dT_dt", "coolant_mass"] = -q * cp / C**2
        J["dT_dt", "hx_mass"] = -q * ch / C**2
        J["dT_dt", "hx_cp"] = -q * mh / C**2
        # Q_rejected = W (h_in - h_return) = W (1 - b)(h_in - h_out)
        J["Q_rejected", "W"] = (1.0 - b) * dhi / K
        J["Q_rejected", "T_hx_in"] = W * (1.0 - b) * cpi / K
        J["Q_rejected", "T_hx_out"] = -W * (1.0 - b) * cpo / K
        J["Q_rejected", "bypass"] = -W * dhi / K
