"""DC bus node: Kirchhoff balances between the battery side and the rotor branches."""

import numpy as np
import openmdao.api as om

from ..guess import NEAR_RTOL, inputs_unchanged
from ._perunit import check_positive, safe_ratio, who


class DCBus(om.ImplicitComponent):
    """The DC bus between the battery breaker and ``num_branches`` identical rotor branches in parallel
    (paper Fig. 6), with the bus voltage and the current solved by Newton.

    States, per node:

    - ``current_fraction`` ``u``: current / rated current. The four branches are identical, so one
      per-unit current is shared by the battery, its breaker (rated for the bus current
      ``I_bus,r = n I_branch,r``) and every branch: this is the bus KCL ``I_bus = n I_branch``.
    - ``bus_voltage`` (V).

    Residuals::

        R_V = V_bus - V_source                       (KVL: bus = battery-breaker output)
        R_u = u V_load / V_load,r - P_load / P_load,r    (drivers' DC power = what the cables deliver)

    ``V_load`` is the voltage at the drivers (end of the cables, a function of ``u`` and ``V_bus``);
    ``P_load,r = n V_load,r I_branch,r`` is the drivers' DC power at the design point, so the second
    residual is the power balance at the load divided by ``P_load,r`` (the ratio regularized, so a zero
    rating gives ``u = 0`` with a regular Jacobian).

    Initial guess (``guess_nonlinear``) and the voltage-collapse check use the closed form of the
    series circuit, ``V_load = V0 - u dV_series`` (``dV_series``: sum of the rated drops of battery,
    breakers and cable): the smaller root ``u = 2 lam V_load,r / (V0 + sqrt(V0^2 - 4 dV lam V_load,r))``.
    If the demand exceeds the largest power the battery can push through the circuit,
    ``V0^2 / (4 R_total)``, an AnalysisError names the battery and the power.

    Options: ``num_nodes``; ``rating_floor`` (kW).

    Inputs: ``source_voltage`` (V, nn); ``load_voltage`` (V, nn); ``load_power`` (kW, nn, total DC
    power of the drivers); ``rated_load_power`` (kW, total, design); ``rated_load_voltage`` (V,
    design); ``open_circuit_voltage`` (V); ``rated_series_drop`` (V).

    Outputs (implicit, nn): ``current_fraction`` (-, >= 0); ``bus_voltage`` (V, >= 0).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")
        self.options.declare(
            "rating_floor", default=1.0e-6, types=float, lower=0.0, desc="kW, regularization of the per-unit load ratio"
        )

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("source_voltage", val=1000.0 * np.ones(nn), units="V", desc="battery breaker output")
        self.add_input("load_voltage", val=1000.0 * np.ones(nn), units="V", desc="voltage at the drivers")
        self.add_input("load_power", val=np.ones(nn), units="kW", desc="DC power drawn by all drivers")
        self.add_input("rated_load_power", val=1.0, units="kW", desc="drivers' DC power at design")
        self.add_input("rated_load_voltage", val=1000.0, units="V", desc="driver voltage at design")
        self.add_input("open_circuit_voltage", val=1000.0, units="V", desc="battery open-circuit voltage")
        self.add_input("rated_series_drop", val=0.0, units="V", desc="battery+breakers+cable drop at rating")
        self.add_output("current_fraction", val=np.ones(nn), lower=0.0, desc="current / rated current")
        self.add_output(
            "bus_voltage",
            val=1000.0 * np.ones(nn),
            units="V",
            lower=0.0,
            ref=1000.0,
            res_ref=1000.0,
            desc="bus voltage",
        )
        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        self.declare_partials("bus_voltage", "bus_voltage", rows=ar, cols=ar, val=1.0)
        self.declare_partials("bus_voltage", "source_voltage", rows=ar, cols=ar, val=-1.0)
        self.declare_partials("current_fraction", ["current_fraction", "load_voltage", "load_power"], rows=ar, cols=ar)
        self.declare_partials("current_fraction", ["rated_load_voltage", "rated_load_power"], rows=ar, cols=z)

    def _lam(self, inputs):
        return safe_ratio(inputs["load_power"], inputs["rated_load_power"], self.options["rating_floor"])

    def _closed_form(self, inputs):
        """Small root of ``u (V0 - dV u) = lam V_load,r`` and the collapse mask (disc < 0)."""
        check_positive(self, "open_circuit_voltage", inputs["open_circuit_voltage"], "V")
        check_positive(self, "rated_load_voltage", inputs["rated_load_voltage"], "V")
        lam = self._lam(inputs)[0]
        v0, dv, vr = inputs["open_circuit_voltage"], inputs["rated_series_drop"], inputs["rated_load_voltage"]
        disc = v0 * v0 - 4.0 * dv * lam * vr
        bad = np.real(disc) < 0.0
        return 2.0 * lam * vr / (v0 + np.sqrt(np.where(bad, 0.0 * disc, disc))), bad, lam

    def _check_collapse(self, inputs):
        """AnalysisError on voltage collapse (demand above V0^2 / (4 R_total))."""
        u, bad, lam = self._closed_form(inputs)
        if np.any(bad):
            v0, dv, vr = inputs["open_circuit_voltage"], inputs["rated_series_drop"], inputs["rated_load_voltage"]
            k = int(np.argmax(np.where(bad, np.real(lam), -np.inf)))
            p_max = np.real(v0**2 / (4.0 * dv) / vr * inputs["rated_load_power"])[0]
            raise om.AnalysisError(
                f"{who(self)}: voltage collapse: the drivers demand {np.real(inputs['load_power'][k]):.4g} kW "
                f"but the battery (open-circuit {np.real(v0[0]):.4g} V) can deliver through its internal "
                f"resistance, the breakers and the cables at most V0^2/(4 R_total) = {p_max:.4g} kW to "
                f"them: resize the battery (battery_rated_power) or reduce the demand"
            )
        return u

    def solve_nonlinear(self, inputs, outputs):
        # The collapse check runs in every forward pass of the group's Newton (fresh inputs), not in
        # apply_nonlinear: OpenMDAO also evaluates the residuals just before guess_nonlinear, with the
        # previous case's demand still in ``load_power``, and must not reject the case for it.
        self._check_collapse(inputs)

    def apply_nonlinear(self, inputs, outputs, residuals):
        u = outputs["current_fraction"]
        residuals["bus_voltage"] = outputs["bus_voltage"] - inputs["source_voltage"]
        residuals["current_fraction"] = u * inputs["load_voltage"] / inputs["rated_load_voltage"] - self._lam(inputs)[0]

    def guess_nonlinear(self, inputs, outputs, residuals):
        # (nearly) the same inputs: keep the state. Within NEAR_RTOL the last solution (or the state
        # a warm predictor set, guess.LinePredictor) is closer than the closed form, which leaves
        # ~1e-1 of residual to the series drops the bus does not see (measured: a 0.5 % power change
        # re-solved the electrical sizing point in 2 Newton iterations with it, 0 without)
        if inputs_unchanged(self, inputs, near=NEAR_RTOL):
            return
        # The guess runs before the group's first pass, so ``load_power`` may still be the previous
        # case's (e.g. the h = 1 demand against an h = 0.2 rating): where the stale demand would
        # collapse the bus, keep the current state; apply_nonlinear checks the real demand.
        u, bad, _ = self._closed_form(inputs)
        outputs["current_fraction"] = np.where(bad, outputs["current_fraction"], u)
        outputs["bus_voltage"] = np.where(
            bad, outputs["bus_voltage"], inputs["open_circuit_voltage"] - u * inputs["rated_series_drop"]
        )

    def linearize(self, inputs, outputs, J):
        u = outputs["current_fraction"]
        vr = inputs["rated_load_voltage"]
        _, dl_dp, dl_dpr = self._lam(inputs)
        J["current_fraction", "current_fraction"] = inputs["load_voltage"] / vr
        J["current_fraction", "load_voltage"] = u / vr
        J["current_fraction", "rated_load_voltage"] = -u * inputs["load_voltage"] / vr**2
        J["current_fraction", "load_power"] = -dl_dp
        J["current_fraction", "rated_load_power"] = -dl_dpr
