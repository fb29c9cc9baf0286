"""Common power-flow model of a rated energy converter (electric machine, motor driver).

A converter delivers ``P_out`` (per unit) and loses, per unit of hardware::

    lam  = P_out / P_r                                   (regularized, see _perunit.safe_ratio)
    loss = P_r * (1 - eta) / eta * (a0 + a1*lam + a2*lam^2),   a2 = 1 - a0 - a1
    P_in = P_out + loss

so that the efficiency ``P_out / P_in`` equals ``eta`` exactly at the rating (lam = 1) and falls at part
load (the fixed part a0) and at overload (the quadratic part a2). ``sizing_margin = 1 - lam``
(negative above the rating). ``num_units`` identical units share
the throughput equally; inputs and outputs are totals over the units except ``rated_power`` and
``heat_per_unit``. Mass = num_units * P_r / specific_power.
"""

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute

from ._perunit import (
    LBM_PER_KG,
    add_scalar_partials,
    check_efficiency,
    check_load,
    check_nonnegative,
    loss_shape,
    safe_ratio,
)


class RatedConverter(MemoizedCompute, om.ExplicitComponent):
    """Base class; subclasses set the port names ``OUT`` (delivered power) and ``IN`` (drawn power)."""

    OUT = "output_power"
    IN = "input_power"
    #: check "positive load on a zero rating" (for the element whose load is the external demand; an
    #: element fed by a Newton iterate of its group must not reject stale first-pass values)
    CHECK_ZERO_RATING = True
    OUT_DOC = "power delivered (total over the units)"
    IN_DOC = "power drawn (total over the units)"

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")
        self.options.declare(
            "num_units", default=1, types=int, lower=1, desc="identical units in parallel (one per rotor)"
        )
        self.options.declare(
            "rating_floor",
            default=1.0e-6,
            types=float,
            lower=0.0,
            desc="kW, regularization of the per-unit load ratio (electrical.rating_floor)",
        )

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input(self.OUT, val=np.ones(nn), units="kW", desc=self.OUT_DOC)
        self.add_input("rated_power", val=1.0, units="kW", desc="rated (design) output power per unit")
        self.add_input("efficiency", val=0.95, desc="efficiency at the rating")
        self.add_input("specific_power", val=10.0, units="kW/kg", desc="rated power per mass")
        self.add_input("fixed_loss_fraction", val=0.1, desc="load-independent share a0 of the rated loss")
        self.add_input("linear_loss_fraction", val=0.0, desc="share a1 of the rated loss linear in load")
        self.add_output(self.IN, val=np.ones(nn), units="kW", desc=self.IN_DOC)
        self.add_output("heat_loss", val=np.zeros(nn), units="kW", desc="loss heat, total over the units")
        self.add_output("heat_per_unit", val=np.zeros(nn), units="kW", desc="loss heat of one unit")
        self.add_output("load_fraction", val=np.ones(nn), desc="output power / rated power (per unit)")
        self.add_output("sizing_margin", val=np.zeros(nn), desc="1 - load_fraction (< 0: above the rating)")
        self.add_output("mass", val=0.0, units="lbm", desc="mass of all units")

        ar = np.arange(nn)
        scal = ["rated_power", "efficiency", "fixed_loss_fraction", "linear_loss_fraction"]
        for of in (self.IN, "heat_loss", "heat_per_unit"):
            self.declare_partials(of, self.OUT, rows=ar, cols=ar)
            add_scalar_partials(self, of, scal, nn)
        for of in ("load_fraction", "sizing_margin"):
            self.declare_partials(of, self.OUT, rows=ar, cols=ar)
            add_scalar_partials(self, of, ["rated_power"], nn)
        self.declare_partials("mass", ["rated_power", "specific_power"])

    def _terms(self, inputs):
        n = self.options["num_units"]
        p_out = inputs[self.OUT] / n
        pr = inputs["rated_power"]
        eta = inputs["efficiency"]
        a0, a1 = inputs["fixed_loss_fraction"], inputs["linear_loss_fraction"]
        lam, dl_dp, dl_dpr = safe_ratio(p_out, pr, self.options["rating_floor"])
        g, dg_dl, dg_da0, dg_da1 = loss_shape(lam, a0, a1)
        k = (1.0 - eta) / eta
        return n, pr, eta, k, lam, dl_dp / n, dl_dpr, g, dg_dl, dg_da0, dg_da1

    def _check(self, inputs):
        check_efficiency(self, "efficiency", inputs["efficiency"])
        a0, a1 = inputs["fixed_loss_fraction"], inputs["linear_loss_fraction"]
        check_nonnegative(self, "fixed_loss_fraction", a0)
        check_nonnegative(self, "linear_loss_fraction", a1)
        check_nonnegative(self, "1 - fixed_loss_fraction - linear_loss_fraction", 1.0 - a0 - a1)
        check_nonnegative(self, "rated_power", inputs["rated_power"], "kW")
        rating = inputs["rated_power"] if self.CHECK_ZERO_RATING else np.ones(1)
        check_load(self, self.OUT, inputs[self.OUT], "rated_power", rating, "kW")

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        self._check(inputs)
        n, pr, eta, k, lam, *_, g, _dg, _a0, _a1 = self._memo_state(inputs, self._terms)
        loss1 = k * pr * g
        outputs["heat_per_unit"] = loss1
        outputs["heat_loss"] = n * loss1
        outputs[self.IN] = inputs[self.OUT] + n * loss1
        outputs["load_fraction"] = lam
        outputs["sizing_margin"] = 1.0 - lam
        outputs["mass"] = n * pr / inputs["specific_power"] * LBM_PER_KG
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        n, pr, eta, k, lam, dl_dp, dl_dpr, g, dg_dl, dg_da0, dg_da1 = self._memo_state(inputs, self._terms)
        d_p = k * pr * dg_dl * dl_dp
        d_pr = k * g + k * pr * dg_dl * dl_dpr
        d_eta = -pr * g / eta**2
        d_a0 = k * pr * dg_da0
        d_a1 = k * pr * dg_da1
        for of, m, extra in (("heat_per_unit", 1.0, 0.0), ("heat_loss", n, 0.0), (self.IN, n, 1.0)):
            J[of, self.OUT] = extra + m * d_p
            J[of, "rated_power"] = m * d_pr
            J[of, "efficiency"] = m * d_eta
            J[of, "fixed_loss_fraction"] = m * d_a0
            J[of, "linear_loss_fraction"] = m * d_a1
        J["load_fraction", self.OUT] = dl_dp
        J["load_fraction", "rated_power"] = dl_dpr
        J["sizing_margin", self.OUT] = -dl_dp
        J["sizing_margin", "rated_power"] = -dl_dpr
        sp = inputs["specific_power"]
        J["mass", "rated_power"] = n / sp * LBM_PER_KG
        J["mass", "specific_power"] = -n * pr / sp**2 * LBM_PER_KG
