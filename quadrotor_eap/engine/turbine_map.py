"""TurbineMap: choked-flow and blade-speed-ratio characteristic of the turbine (off design)."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..properties import gas
from . import _thermo as th
from .compressor_map import linear_combination


class TurbineMap(th.CachedState, om.ExplicitComponent):
    """Stated turbine characteristic for off-design operation (no paper equation).

    * **Flow:** the turbine nozzle guide vanes are choked over the working range of a PR-8.5
      single-spool engine, so the flow function is that of the design point (Saravanamuttoo et
      al., *Gas Turbine Theory*, ch. 8, turbine flow compatibility)::

          flow_error = W_rel * (1 + far) / (1 + far_des) * sqrt(Tt_in / Tt_in_des)
                       * (Pt_in_des / Pt_in) - 1                      (driven to 0 by the Newton)

      (the weak change of R and gamma with temperature in the choked flow function is neglected).
    * **Efficiency:** constant mechanical speed with a varying isentropic drop changes the blade
      speed ratio ``nu = U / C0``, ``C0 = sqrt(2 dh_is)``; relative to design
      ``nu_rel = N_rel * sqrt(dh_is_des / dh_is)``. Efficiency follows the blade-speed-ratio parabola
      of a turbine stage, ``eff = eff_des * (1 - loss_velocity_ratio * (nu_rel - 1)**2)``; with
      ``loss_velocity_ratio = 1`` this is exactly the impulse-stage result
      ``eta / eta_max = 4 nu (cos a - nu) / cos**2 a`` (S. L. Dixon & C. A. Hall, *Fluid Mechanics
      and Thermodynamics of Turbomachinery*, axial turbine stage, blade speed ratio).

    ``dh_is`` is evaluated with the same isentropic relation as :class:`Turbine`
    (``_thermo.isentropic_T``) for the pressure ratio ``Pt_in / (exhaust_pressure_ratio * P_back)``.

    Inputs
    ------
    Tt_in, Pt_in, far : turbine inlet state (vector; degR, psi, -)
    W_rel : air flow / design air flow (vector)
    P_back, exhaust_pressure_ratio : exhaust back pressure (vector, psi) and ratio (vector)
    Tt_in_des, Pt_in_des, far_des, dh_is_des, eff_des : design values (vector)
    N_rel : mechanical speed / design (vector)
    loss_velocity_ratio : curvature of the efficiency parabola (vector)

    Outputs
    -------
    flow_error : choked-flow residual (vector)
    velocity_ratio : blade speed ratio / design (vector)
    eff : isentropic efficiency (vector)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        o = np.ones(nn)
        self.add_input("Tt_in", val=2200.0 * o, units="degR")
        self.add_input("Pt_in", val=80.0 * o, units="psi")
        self.add_input("far", val=0.02 * o)
        self.add_input("W_rel", val=o)
        self.add_input("P_back", val=10.1 * o, units="psi")
        self.add_input("exhaust_pressure_ratio", val=1.05 * o)
        self.add_input("Tt_in_des", val=2200.0 * o, units="degR")
        self.add_input("Pt_in_des", val=80.0 * o, units="psi")
        self.add_input("far_des", val=0.02 * o)
        self.add_input("dh_is_des", val=220.0 * o, units="Btu/lbm")
        self.add_input("eff_des", val=0.88 * o)
        self.add_input("N_rel", val=o)
        self.add_input("loss_velocity_ratio", val=o)
        self.add_output("flow_error", val=0.0 * o)
        self.add_output("velocity_ratio", val=o)
        self.add_output("eff", val=0.88 * o)
        th.declare_diag(self, "flow_error", ["W_rel", "far", "far_des", "Tt_in", "Tt_in_des", "Pt_in",
                                             "Pt_in_des"], nn)
        vw = ["Tt_in", "Pt_in", "far", "P_back", "exhaust_pressure_ratio", "dh_is_des", "N_rel"]
        th.declare_diag(self, "velocity_ratio", vw, nn)
        th.declare_diag(self, "eff", vw + ["eff_des", "loss_velocity_ratio"], nn)

    def _state(self, i):
        T, P, f = i["Tt_in"], i["Pt_in"], i["far"]
        Pout = i["P_back"] * i["exhaust_pressure_ratio"]
        if np.any(th.real(Pout) >= th.real(P)):
            raise om.AnalysisError(f"{self.pathname}: exit pressure {th.real(Pout)} psi >= Pt_in = "
                                   f"{th.real(P)} psi")
        Ts, d = th.isentropic_T(T, f, np.log(Pout / P), self.pathname)
        dh = gas.h(T, f) - gas.h(Ts, f)
        nu = i["N_rel"] * np.sqrt(i["dh_is_des"] / dh)
        eff = i["eff_des"] * (1.0 - i["loss_velocity_ratio"] * (nu - 1.0) ** 2)
        if np.any(th.real(eff) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: blade speed ratio {th.real(nu)} x design is off the "
                                   f"turbine characteristic (efficiency {th.real(eff)})")
        q = (1.0 + f) / (1.0 + i["far_des"]) * np.sqrt(T / i["Tt_in_des"]) * i["Pt_in_des"] / P
        return T, P, f, Ts, d, dh, nu, eff, q

    def compute(self, inputs, outputs):
        T, P, f, Ts, d, dh, nu, eff, q = self._cached_state(inputs)
        outputs["flow_error"] = inputs["W_rel"] * q - 1.0
        outputs["velocity_ratio"] = nu
        outputs["eff"] = eff

    def compute_partials(self, inputs, J):
        i = inputs
        T, P, f, Ts, d, dh, nu, eff, q = self._cached_state(i)
        F = i["W_rel"] * q
        dF = {"W_rel": q, "far": F / (1.0 + f), "far_des": -F / (1.0 + i["far_des"]),
              "Tt_in": F / (2.0 * T), "Tt_in_des": -F / (2.0 * i["Tt_in_des"]), "Pt_in": -F / P,
              "Pt_in_des": F / i["Pt_in_des"]}
        for k, v in dF.items():
            J["flow_error", k] = v
        cps = gas.cp(Ts, f)
        ddh = {"Tt_in": gas.cp(T, f) - cps * d["T"], "Pt_in": cps * d["lnpr"] / P,
               "P_back": -cps * d["lnpr"] / i["P_back"],
               "exhaust_pressure_ratio": -cps * d["lnpr"] / i["exhaust_pressure_ratio"],
               "far": gas.dh_dfar(T, f) - cps * d["far"] - gas.dh_dfar(Ts, f)}
        dnu = linear_combination((-nu / (2.0 * dh), ddh), (1.0, {"dh_is_des": nu / (2.0 * i["dh_is_des"]),
                                                    "N_rel": nu / i["N_rel"]}))
        ed, kt = i["eff_des"], i["loss_velocity_ratio"]
        de = linear_combination((-2.0 * ed * kt * (nu - 1.0), dnu),
                  (1.0, {"eff_des": eff / ed, "loss_velocity_ratio": -ed * (nu - 1.0) ** 2}))
        for k, v in dnu.items():
            J["velocity_ratio", k] = v
        for k, v in de.items():
            J["eff", k] = v
