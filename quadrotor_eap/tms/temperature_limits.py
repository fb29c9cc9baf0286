"""Temperature-limit margins of a cooling loop (paper Table 4)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute

from ._common import real


class TemperatureLimits(MemoizedCompute, om.ExplicitComponent):
    """Margins of the coolant leaving each load to that load's limit and to the coolant limit
    (paper Table 4: limits apply to the coolant leaving the load; the coolant never exceeds its own).

    ``margin_<load> = limit_<load> - T_<load>`` and ``margin_<load>_coolant = coolant_limit - T_<load>``
    (degR temperature differences). ``sizing_margin`` is the smallest of all margins (degR): >= 0
    means every limit is met; the design group drives it to 0, which makes the coolant flow the
    smallest that meets every limit (the binding limit is the one whose margin is 0). The minimum
    is selected on real parts (complex-step safe; derivative of the active margin).

    Inputs
    ------
    T_<load> : coolant temperature leaving each load (vector, degR)
    limit_<load> : that load's limit (vector, degR; connect degF values, OpenMDAO converts)
    coolant_limit : coolant limit (vector, degR)

    Outputs
    -------
    margin_<load>, margin_<load>_coolant, sizing_margin (vector, degR differences)

    Options
    -------
    num_nodes : int
    loads : tuple of str, load names in flow order
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("loads", types=tuple, desc="load names")

    def setup(self):
        nn = self.options["num_nodes"]
        one = np.ones(nn)
        ar = np.arange(nn)
        self._margins = []
        for ld in self.options["loads"]:
            self.add_input(f"T_{ld}", val=560.0 * one, units="degR", desc=f"coolant leaving {ld}")
            self.add_input(f"limit_{ld}", val=600.0 * one, units="degR", desc=f"{ld} limit")
            for m, lim in ((f"margin_{ld}", f"limit_{ld}"), (f"margin_{ld}_coolant", "coolant_limit")):
                self._margins.append((m, lim, f"T_{ld}"))
        self.add_input("coolant_limit", val=682.67 * one, units="degR", desc="coolant limit")
        for m, lim, t in self._margins:
            self.add_output(m, val=one, units="degR", desc=f"{lim} - {t}")
            self.declare_partials(m, lim, rows=ar, cols=ar, val=1.0)
            self.declare_partials(m, t, rows=ar, cols=ar, val=-1.0)
        self.add_output("sizing_margin", val=one, units="degR", desc="smallest margin")
        self.declare_partials(
            "sizing_margin",
            [lim for _m, lim, _t in self._margins] + [t for _m, _l, t in self._margins],
            rows=ar,
            cols=ar,
        )

    def _stack(self, inputs):
        return np.array([inputs[lim] - inputs[t] for _m, lim, t in self._margins])

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        M = self._memo_state(inputs, self._stack)
        for (m, _l, _t), row in zip(self._margins, M):
            outputs[m] = row
        idx = np.argmin(real(M), axis=0)
        outputs["sizing_margin"] = M[idx, np.arange(M.shape[1])]
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        M = self._memo_state(inputs, self._stack)
        idx = np.argmin(real(M), axis=0)
        acc = {}
        for j, (_m, lim, t) in enumerate(self._margins):
            active = (idx == j).astype(float)
            acc[lim] = acc.get(lim, 0.0) + active
            acc[t] = acc.get(t, 0.0) - active
        for name, v in acc.items():
            J["sizing_margin", name] = v
