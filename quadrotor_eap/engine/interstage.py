"""InterstagePressure: the free-turbine engine's interstage pressure from the split of the expansion."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class InterstagePressure(om.ExplicitComponent):
    """Interstage (gas-generator turbine exit) pressure of a free-turbine engine, written through the
    fraction ``x`` of the logarithmic expansion taken by the gas-generator turbine::

        P45 = P4 * (P5 / P4) ** x,   P5 = P_back * exhaust_pressure_ratio,   0 < x < 1

    so that both turbines expand for every ``x`` the Newton may try (bounded in (0, 1)); ``x`` is the
    Newton unknown the spool balance sets. No paper equation (a change of variable only).

    Inputs
    ------
    P4 : gas-generator turbine inlet total pressure (vector, psi)
    P_back, exhaust_pressure_ratio : power-turbine exit pressure = P_back * ratio (vector; psi, -)
    x : expansion fraction of the gas-generator turbine (vector)

    Outputs
    -------
    P45 : interstage total pressure (vector, psi)

    Options
    -------
    num_nodes : number of analysis points
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        o = np.ones(nn)
        self.add_input("P4", val=80.0 * o, units="psi")
        self.add_input("P_back", val=10.1 * o, units="psi")
        self.add_input("exhaust_pressure_ratio", val=1.04 * o)
        self.add_input("x", val=0.6 * o)
        self.add_output("P45", val=25.0 * o, units="psi")
        th.declare_diag(self, "P45", ["P4", "P_back", "exhaust_pressure_ratio", "x"], nn)

    def _state(self, i):
        P5 = i["P_back"] * i["exhaust_pressure_ratio"]
        if np.any(th.real(P5) <= 0.0) or np.any(th.real(i["P4"]) <= th.real(P5)):
            raise om.AnalysisError(
                f"{self.pathname}: inlet pressure P4 = {th.real(i['P4'])} psi must exceed the "
                f"exit pressure {th.real(P5)} psi"
            )
        r = P5 / i["P4"]
        return P5, r, i["P4"] * r ** i["x"]

    def compute(self, inputs, outputs):
        outputs["P45"] = self._state(inputs)[2]

    def compute_partials(self, inputs, J):
        i = inputs
        P5, r, P45 = self._state(i)
        x = i["x"]
        J["P45", "P4"] = P45 / i["P4"] * (1.0 - x)
        J["P45", "P_back"] = P45 * x / i["P_back"]
        J["P45", "exhaust_pressure_ratio"] = P45 * x / i["exhaust_pressure_ratio"]
        J["P45", "x"] = P45 * np.log(r)
