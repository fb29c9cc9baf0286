"""LoadMatch: off-design power residual written per unit of design size."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from . import _thermo as th


class LoadMatch(om.ExplicitComponent):
    """Off-design shaft-power match, normalised by the design so that it stays regular for an
    engine of zero size (h = 1). The compressor characteristic gives the air flow as a fraction
    ``W_rel = W / W_des`` of the design flow; the delivered power fraction is then
    ``W_rel * sp / sp_des`` (``sp`` = specific power) and must equal the demanded fraction::

        load = (shaft_power + power_floor) / (shaft_power_des + power_floor)
        load_error = W_rel * specific_power / specific_power_des - load_eff

    ``power_floor`` (a tiny regularisation, 1e-6 hp by default) makes a zero-size engine with zero
    demand run at its design point (load = 1) with zero flow; it is exact at the design point and
    changes the load of a real engine by at most ``power_floor / shaft_power_des`` (< 1e-8 above
    100 hp). The Shaft then gives ``W = shaft_power / specific_power`` exactly.

    **Low demand / engine off.** The cycle is matched at a smoothly floored load
    ``load_eff = (load**k + min_load**k)**(1/k)`` (``k`` = option ``floor_sharpness``, 8), so a
    demand below ``min_load`` (EngineConfig, 5 % of design power) is represented by the engine at
    ``min_load`` with its flows scaled by the demand (``W = shaft_power / specific_power``,
    ``fuel_flow = psfc * shaft_power``): zero demand means engine off, zero fuel, finite PSFC,
    no singular solve (a real idle would need an idle model the paper does not give). Above
    ``2 * min_load`` the floor changes the load by < 5e-4 relative, at 54 % load by < 1e-9, and is
    < 1e-11 at the design point.

    Inputs
    ------
    W_rel : air flow / design air flow, from the compressor characteristic (vector)
    specific_power, specific_power_des : (vector, hp*s/lbm)
    shaft_power, shaft_power_des : demanded and design shaft power (vector, hp)
    power_floor : regularisation (vector, hp)
    min_load : smallest power fraction the cycle is matched at (vector)

    Outputs
    -------
    load : demanded power fraction (vector)
    load_eff : power fraction the cycle is matched at (vector, >= min_load)
    load_error : residual driven to zero by the engine Newton solve (vector)

    Options
    -------
    num_nodes : number of analysis points
    floor_sharpness : exponent k of the smooth load floor
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)
        self.options.declare("floor_sharpness", default=8.0, types=float, lower=2.0)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("W_rel", val=np.ones(nn))
        self.add_input("specific_power", val=100.0 * np.ones(nn), units="hp*s/lbm")
        self.add_input("specific_power_des", val=100.0 * np.ones(nn), units="hp*s/lbm")
        self.add_input("shaft_power", val=100.0 * np.ones(nn), units="hp")
        self.add_input("shaft_power_des", val=100.0 * np.ones(nn), units="hp")
        self.add_input("power_floor", val=1e-6 * np.ones(nn), units="hp")
        self.add_input("min_load", val=0.05 * np.ones(nn))
        self.add_output("load", val=np.ones(nn))
        self.add_output("load_eff", val=np.ones(nn))
        self.add_output("load_error", val=np.zeros(nn))
        th.declare_diag(self, "load", ["shaft_power", "shaft_power_des", "power_floor"], nn)
        th.declare_diag(self, "load_eff", ["shaft_power", "shaft_power_des", "power_floor", "min_load"], nn)
        th.declare_diag(
            self,
            "load_error",
            [
                "W_rel",
                "specific_power",
                "specific_power_des",
                "shaft_power",
                "shaft_power_des",
                "power_floor",
                "min_load",
            ],
            nn,
        )

    def _loads(self, i):
        if np.any(th.real(i["power_floor"]) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: input power_floor must be > 0")
        if np.any(th.real(i["shaft_power"]) < 0.0) or np.any(th.real(i["shaft_power_des"]) < 0.0):
            raise om.AnalysisError(
                f"{self.pathname}: inputs shaft_power = {th.real(i['shaft_power'])} and "
                f"shaft_power_des = {th.real(i['shaft_power_des'])} hp must be >= 0"
            )
        if np.any(th.real(i["min_load"]) <= 0.0):
            raise om.AnalysisError(f"{self.pathname}: input min_load must be > 0")
        k = self.options["floor_sharpness"]
        load = (i["shaft_power"] + i["power_floor"]) / (i["shaft_power_des"] + i["power_floor"])
        m = i["min_load"]
        L = (load**k + m**k) ** (1.0 / k)
        return k, load, m, L

    def compute(self, inputs, outputs):
        i = inputs
        k, load, m, L = self._loads(i)
        outputs["load"] = load
        outputs["load_eff"] = L
        outputs["load_error"] = i["W_rel"] * i["specific_power"] / i["specific_power_des"] - L

    def compute_partials(self, inputs, J):
        i = inputs
        k, load, m, L = self._loads(i)
        dL_dl = (load / L) ** (k - 1.0)
        den = i["shaft_power_des"] + i["power_floor"]
        num = i["shaft_power"] + i["power_floor"]
        dl = {"shaft_power": 1.0 / den, "shaft_power_des": -num / den**2, "power_floor": 1.0 / den - num / den**2}
        for n, v in dl.items():
            J["load", n] = v
            J["load_eff", n] = dL_dl * v
            J["load_error", n] = -dL_dl * v
        J["load_eff", "min_load"] = (m / L) ** (k - 1.0)
        J["load_error", "min_load"] = -((m / L) ** (k - 1.0))
        J["load_error", "W_rel"] = i["specific_power"] / i["specific_power_des"]
        J["load_error", "specific_power"] = i["W_rel"] / i["specific_power_des"]
        J["load_error", "specific_power_des"] = -i["W_rel"] * i["specific_power"] / i["specific_power_des"] ** 2
