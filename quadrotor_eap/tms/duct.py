"""Duct (coolant piping or air ducting) with a stated pressure drop (paper Sec. II)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute


class Duct(MemoizedCompute, om.ExplicitComponent):
    """Duct with a stated total-pressure drop, adiabatic (temperature passes unchanged, so it is not
    an output). Used on both sides of the TMS: coolant piping and air ducting. Its weight (piping or
    ducting, and for the coolant side the coolant inventory) scales with the design flow:
    ``mass = mass_per_flow * W_rated``.

    Inputs
    ------
    P_in : inlet total pressure (vector, psi)
    dP : stated pressure drop (vector, psi)
    W_rated : design mass flow (vector, lbm/s)
    mass_per_flow : weight per unit design flow (vector, s = lbm/(lbm/s))

    Outputs
    -------
    P_out : outlet total pressure (vector, psi)
    mass : duct (+ contents) weight (vector, lbm)

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        self.add_input("P_in", val=14.7 * one, units="psi", desc="inlet total pressure")
        self.add_input("dP", val=0.0 * one, units="psi", desc="stated pressure drop")
        self.add_input("W_rated", val=one, units="lbm/s", desc="design mass flow")
        self.add_input("mass_per_flow", val=0.0 * one, units="s", desc="weight per unit design flow")
        self.add_output("P_out", val=14.7 * one, units="psi", desc="outlet total pressure")
        self.add_output("mass", val=0.0 * one, units="lbm", desc="duct weight")
        ar = np.arange(nn)
        self.declare_partials("P_out", "P_in", rows=ar, cols=ar, val=1.0)
        self.declare_partials("P_out", "dP", rows=ar, cols=ar, val=-1.0)
        self.declare_partials("mass", ["W_rated", "mass_per_flow"], rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        outputs["P_out"] = inputs["P_in"] - inputs["dP"]
        outputs["mass"] = inputs["mass_per_flow"] * inputs["W_rated"]
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        J["mass", "W_rated"] = inputs["mass_per_flow"]
        J["mass", "mass_per_flow"] = inputs["W_rated"]
