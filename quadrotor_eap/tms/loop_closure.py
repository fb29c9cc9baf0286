"""Closure of an open-chain model of a closed loop (NPSS FlowStart/FlowEnd pair)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om


class LoopClosure(om.ImplicitComponent):
    """Makes the state leaving a chain equal the state assumed at its start (an NPSS FlowEnd to
    FlowStart pair closed by the solver): for each ``(name, returned, units)`` pair the output
    ``name`` has residual ``returned - name``. Used off design for the coolant pump-inlet temperature
    (returned = HX coolant outlet: the loop closes) and the air flow (returned = the flow the nozzle
    throat passes).

    Inputs
    ------
    <returned> : value at the end of the chain (vector, pair units)

    Outputs
    -------
    <name> : value at the start of the chain (vector, pair units)

    Options
    -------
    num_nodes : int
    pairs : tuple of (name, returned, units, lower bound, initial value)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("pairs", types=tuple)

    def setup(self):
        nn = self.options["num_nodes"]
        ar = np.arange(nn)
        for name, ret, units, lower, ref in self.options["pairs"]:
            self.add_input(ret, val=ref * np.ones(nn), units=units)
            self.add_output(name, val=ref * np.ones(nn), units=units, lower=lower)
            self.declare_partials(name, ret, rows=ar, cols=ar, val=1.0)
            self.declare_partials(name, name, rows=ar, cols=ar, val=-1.0)

    def apply_nonlinear(self, inputs, outputs, residuals):
        for name, ret, *_ in self.options["pairs"]:
            residuals[name] = inputs[ret] - outputs[name]
