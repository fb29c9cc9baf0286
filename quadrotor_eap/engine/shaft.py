"""Shaft: power balance of the single spool and the engine's flows."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class Shaft(th.CachedState, om.ExplicitComponent):
    """Engine shaft power balance (paper Sec. III.C: turbine and motors act on the rotor shaft).

    Per unit air mass flow (specific quantities do not depend on engine size)::

        specific_power = (eff_mech * (1 + far) * (work_t + work_pt) - work_c)   [Btu/lbm -> hp/(lbm/s)]
        W = shaft_power / specific_power                                   (air mass flow)
        psfc = far / specific_power                                        [lbm/hr/hp]
        fuel_flow = psfc * shaft_power
        heat_loss = (1 - eff_mech) * (1 + far) * (work_t + work_pt) * W   (bearings, oil, accessories)

    ``work_pt`` is the power-turbine work of a free-turbine engine (0 for the single spool); there
    the gas-generator spool balance ``eff_mech (1+far) work_t = work_c`` (:class:`SpoolBalance`)
    makes ``specific_power = eff_mech (1+far) work_pt``.

    so a zero shaft power (engine of zero size, h = 1) gives zero flows and a finite PSFC without
    any singular solve.

    Inputs
    ------
    work_c : compressor work per unit air mass (vector, Btu/lbm)
    work_t : turbine work per unit gas mass (vector, Btu/lbm)
    work_pt : power-turbine work per unit gas mass (vector, Btu/lbm; 0 for a single spool)
    far : fuel-air ratio (vector)
    eff_mech : mechanical efficiency of the spool (vector, in (0, 1])
    shaft_power : delivered shaft power (vector, hp, >= 0)

    Outputs
    -------
    specific_power : shaft power per unit air mass flow (vector, hp*s/lbm)
    W : air mass flow (vector, lbm/s)
    psfc : power-specific fuel consumption (vector, lbm/h/hp)
    fuel_flow : fuel mass flow (vector, lbm/h)
    heat_loss : mechanical loss heat (vector, kW)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("work_c", val=120.0 * np.ones(nn), units="Btu/lbm")
        self.add_input("work_t", val=200.0 * np.ones(nn), units="Btu/lbm")
        self.add_input("work_pt", val=np.zeros(nn), units="Btu/lbm")
        self.add_input("far", val=0.02 * np.ones(nn))
        self.add_input("eff_mech", val=0.98 * np.ones(nn))
        self.add_input("shaft_power", val=100.0 * np.ones(nn), units="hp")
        self.add_output("specific_power", val=100.0 * np.ones(nn), units="hp*s/lbm")
        self.add_output("W", val=1.0 * np.ones(nn), units="lbm/s")
        self.add_output("psfc", val=0.6 * np.ones(nn), units="lbm/h/hp")
        self.add_output("fuel_flow", val=60.0 * np.ones(nn), units="lbm/h")
        self.add_output("heat_loss", val=1.0 * np.ones(nn), units="kW")
        th.declare_diag(self, "specific_power", ["work_c", "work_t", "work_pt", "far", "eff_mech"], nn)
        th.declare_diag(self, "psfc", ["work_c", "work_t", "work_pt", "far", "eff_mech"], nn)
        for o in ("W", "fuel_flow", "heat_loss"):
            th.declare_diag(self, o, ["work_c", "work_t", "work_pt", "far", "eff_mech", "shaft_power"], nn)

    def _state(self, inputs):
        wc, f, em, P = (inputs[k] for k in ("work_c", "far", "eff_mech", "shaft_power"))
        wt = inputs["work_t"] + inputs["work_pt"]
        if np.any(th.real(em) <= 0.0) or np.any(th.real(em) > 1.0):
            raise om.AnalysisError(f"{self.pathname}: input eff_mech = {th.real(em)} outside (0, 1]")
        net = em * (1.0 + f) * wt - wc
        if np.any(th.real(net) <= 0.0):
            raise om.AnalysisError(
                f"{self.pathname}: turbine work does not exceed compressor work "
                f"(specific power {th.real(net) / th.BTU_S_PER_HP} hp*s/lbm <= 0)"
            )
        return wc, wt, f, em, P, net / th.BTU_S_PER_HP

    def compute(self, inputs, outputs):
        wc, wt, f, em, P, sp = self._cached_state(inputs)
        W = P / sp
        outputs["specific_power"] = sp
        outputs["W"] = W
        outputs["psfc"] = th.S_PER_HR * f / sp
        outputs["fuel_flow"] = th.S_PER_HR * f / sp * P
        outputs["heat_loss"] = (1.0 - em) * (1.0 + f) * wt * W * th.KW_PER_BTU_S

    def compute_partials(self, inputs, J):
        wc, wt, f, em, P, sp = self._cached_state(inputs)
        k = 1.0 / th.BTU_S_PER_HP
        dsp = {
            "work_c": -k + 0.0 * sp,
            "work_t": k * em * (1.0 + f),
            "work_pt": k * em * (1.0 + f),
            "far": k * em * wt,
            "eff_mech": k * (1.0 + f) * wt,
            "shaft_power": 0.0 * sp,
        }
        W = P / sp
        psfc = th.S_PER_HR * f / sp
        loss = (1.0 - em) * (1.0 + f) * wt * th.KW_PER_BTU_S
        dloss = {
            "work_c": 0.0,
            "work_t": (1.0 - em) * (1.0 + f) * th.KW_PER_BTU_S,
            "work_pt": (1.0 - em) * (1.0 + f) * th.KW_PER_BTU_S,
            "far": (1.0 - em) * wt * th.KW_PER_BTU_S,
            "eff_mech": -(1.0 + f) * wt * th.KW_PER_BTU_S,
            "shaft_power": 0.0,
        }
        for n, ds in dsp.items():
            if n != "shaft_power":
                J["specific_power", n] = ds
            dW = -W / sp * ds + (1.0 / sp if n == "shaft_power" else 0.0)
            dpsfc = -psfc / sp * ds + (th.S_PER_HR / sp if n == "far" else 0.0)
            J["W", n] = dW
            if n != "shaft_power":
                J["psfc", n] = dpsfc
            J["fuel_flow", n] = dpsfc * P + (psfc if n == "shaft_power" else 0.0)
            J["heat_loss", n] = dloss[n] * W + loss * dW
