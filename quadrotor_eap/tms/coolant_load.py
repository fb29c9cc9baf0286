"""Coolant load (cold plate of an electrical component): paper Eqs. 4-8."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.coolant import load_table
from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import BTU_S_PER_KW, add_coolant_inlet, any_gt, any_le, coolant_outlet, declare_coolant_table, real


class CoolantLoad(MemoizedCompute, om.ExplicitComponent):
    """Heat load cooled by the liquid loop, constant effectiveness and pressure drop (paper Eqs. 4-8).

    Steady state (used by the loop groups): the coolant takes the whole electrical loss,
    ``Q_coolant = Q_load``; Eq. 7 ``ht_out = ht_in + Q_load/W`` with ht the coolant enthalpy of the
    table (``properties.coolant``, exact integral of its cp) gives ``T_out = T(h(T_in) + Q_load/W)``
    (NPSS ``setTotal_hP``), Eq. 6 ``P_out = P_in - dP``, and Eqs. 4-5 inverted, with the coolant's
    cp at the inlet ``cp_in = cp(T_in)``, give the steady surface temperature
    ``T_surface_ss = T_in + Q_load/(eps W cp_in)``.

    Transient (for a dynamic mission): at a given component surface temperature ``T_surface``,
    Eqs. 4-5 give ``Q_coolant = eps W cp_in (T_surface - T_in)`` and Eq. 8
    ``dT_dt = (Q_load - Q_coolant)/(m cp_thermal)``; integrate ``dT_dt`` for ``T_surface``.
    (``T_out`` stays the steady value; a dynamic model would use ``Q_coolant`` instead.)

    Inputs
    ------
    W : coolant mass flow (vector, lbm/s), > 0
    T_in : coolant inlet temperature (vector, degR)
    P_in : coolant inlet total pressure (vector, psi)
    Q_load : heat from the electrical component (its loss) (vector, kW)
    effectiveness : load effectiveness eps (vector, dimensionless), in (0, 1]
    dP : pressure drop (vector, psi)
    T_surface : component surface temperature for the transient form (vector, degR)
    thermal_mass : component mass for Eq. 8 (vector, lbm), > 0
    cp_thermal : component specific heat for Eq. 8 (vector, Btu/(lbm*degR)), > 0

    Outputs
    -------
    T_out : coolant outlet temperature, Eq. 7 (vector, degR)
    P_out : coolant outlet pressure (vector, psi)
    T_surface_ss : steady-state component surface temperature (vector, degR)
    Q_coolant : heat into the coolant at ``T_surface`` (Eqs. 4-5) (vector, kW)
    dT_dt : surface temperature rate, Eq. 8 (vector, degR/s)
    heat_loss : heat put into the coolant in steady state, = Q_load (vector, kW)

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
        self.add_input("Q_load", val=one, units="kW", desc="heat from the component (its loss)")
        self.add_input("effectiveness", val=0.9 * one, desc="load effectiveness (Eq. 5)")
        self.add_input("dP", val=one, units="psi", desc="load pressure drop (Eq. 6)")
        self.add_input("T_surface", val=560.0 * one, units="degR", desc="surface temperature (Eq. 8)")
        self.add_input("thermal_mass", val=one, units="lbm", desc="component mass (Eq. 8)")
        self.add_input("cp_thermal", val=0.2 * one, units="Btu/(lbm*degR)", desc="component cp (Eq. 8)")
        self.add_output("T_out", val=560.0 * one, units="degR", desc="coolant outlet temperature")
        self.add_output("P_out", val=29.0 * one, units="psi", desc="coolant outlet pressure")
        self.add_output("T_surface_ss", val=560.0 * one, units="degR", desc="steady surface temperature")
        self.add_output("Q_coolant", val=one, units="kW", desc="heat into coolant at T_surface (Eqs. 4-5)")
        self.add_output("dT_dt", val=0.0 * one, units="degR/s", desc="Eq. 8 surface temperature rate")
        self.add_output("heat_loss", val=one, units="kW", desc="heat put into the coolant (steady)")
        ar = np.arange(nn)
        self.declare_partials("T_out", ["T_in", "Q_load", "W"], rows=ar, cols=ar)
        self.declare_partials("P_out", ["P_in", "dP"], rows=ar, cols=ar)
        self.declare_partials("T_surface_ss", ["T_in", "Q_load", "W", "effectiveness"], rows=ar, cols=ar)
        self.declare_partials("Q_coolant", ["effectiveness", "W", "T_surface", "T_in"], rows=ar, cols=ar)
        self.declare_partials(
            "dT_dt",
            ["Q_load", "effectiveness", "W", "T_surface", "T_in", "thermal_mass", "cp_thermal"],
            rows=ar,
            cols=ar,
        )
        self.declare_partials("heat_loss", "Q_load", rows=ar, cols=ar, val=1.0)

    def _check(self, inputs):
        for name in ("W", "effectiveness", "thermal_mass", "cp_thermal"):
            if any_le(inputs[name], 0.0):
                raise om.AnalysisError(f"{self.msginfo}: input '{name}' = {real(inputs[name])} must be > 0")
        if any_gt(inputs["effectiveness"], 1.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'effectiveness' must be in (0, 1]")

    def _state(self, inputs):
        self._check(inputs)
        q = inputs["Q_load"] * BTU_S_PER_KW  # Btu/s
        T_out, cp_in, dcp_in, cp_out, _h = coolant_outlet(self, self._tab, inputs["T_in"], q / inputs["W"])
        return q, T_out, cp_in, dcp_in, cp_out

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        q, T_out, cp, _d, _c = self._memo_state(inputs, self._state)
        W, eps = inputs["W"], inputs["effectiveness"]
        C = W * cp  # Eq. 4: cp at the coolant inlet
        outputs["T_out"] = T_out
        outputs["P_out"] = inputs["P_in"] - inputs["dP"]
        outputs["T_surface_ss"] = inputs["T_in"] + q / (eps * C)
        qc = eps * C * (inputs["T_surface"] - inputs["T_in"])
        outputs["Q_coolant"] = qc / BTU_S_PER_KW
        outputs["dT_dt"] = (q - qc) / (inputs["thermal_mass"] * inputs["cp_thermal"])
        outputs["heat_loss"] = inputs["Q_load"]
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        q, _T, cp, dcp, cp_out = self._memo_state(inputs, self._state)
        W, eps = inputs["W"], inputs["effectiveness"]
        K = BTU_S_PER_KW
        C = W * cp
        dC_dTin = W * dcp
        dT = inputs["T_surface"] - inputs["T_in"]
        mc = inputs["thermal_mass"] * inputs["cp_thermal"]
        J["T_out", "T_in"] = cp / cp_out
        J["T_out", "Q_load"] = K / (W * cp_out)
        J["T_out", "W"] = -q / (W**2 * cp_out)
        J["P_out", "P_in"] = 1.0
        J["P_out", "dP"] = -1.0
        J["T_surface_ss", "T_in"] = 1.0 - q / (eps * C**2) * dC_dTin
        J["T_surface_ss", "Q_load"] = K / (eps * C)
        J["T_surface_ss", "W"] = -q / (eps * C**2) * cp
        J["T_surface_ss", "effectiveness"] = -q / (eps**2 * C)
        dqc = {"effectiveness": C * dT, "W": eps * cp * dT, "T_surface": eps * C, "T_in": eps * (dC_dTin * dT - C)}
        for k, v in dqc.items():
            J["Q_coolant", k] = v / K
            J["dT_dt", k] = -v / mc
        qc = eps * C * dT
        J["dT_dt", "Q_load"] = K / mc
        J["dT_dt", "thermal_mass"] = -(q - qc) / mc**2 * inputs["cp_thermal"]
        J["dT_dt", "cp_thermal"] = -(q - qc) / mc**2 * inputs["thermal_mass"]
