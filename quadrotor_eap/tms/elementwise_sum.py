"""ElementwiseSum: the sum of same-shaped vectors (a pump's pressure rise, a loop's power draw and
mass), with its constant identity partials declared sparse (rows/cols).

OpenMDAO's ``AddSubtractComp`` declares its partials as scipy CSC matrices, which the assembled
Jacobian converts to COO at every update (5 % of a TMS loop's solve, measured by
``benchmarks/profile_solve.py``); this component computes the same sums with the same floating-point
operations in the same order (``0 + a*1 + b*1 + ...``, so bit-identical values) and declares each
partial as a constant diagonal.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute


class ElementwiseSum(MemoizedCompute, om.ExplicitComponent):
    """``out = in_1 + in_2 + ...`` elementwise (no paper equation: bookkeeping of Eqs. 1-2 and the
    loop totals).

    Inputs
    ------
    <each name of ``inputs``> : addend (vector of ``vec_size``, ``units``)

    Outputs
    -------
    <``output``> : the sum (vector of ``vec_size``, ``units``)

    Options
    -------
    output : output name
    inputs : input names, summed in this order
    vec_size : length of every vector
    units : units of every input and of the output (one unit: no conversion)
    """

    def initialize(self):
        self.options.declare("output", types=str)
        self.options.declare("inputs", types=(list, tuple))
        self.options.declare("vec_size", default=1, types=int)
        self.options.declare("units", default=None, types=(str, type(None)))

    def setup(self):
        n, u = self.options["vec_size"], self.options["units"]
        out = self.options["output"]
        self.add_output(out, val=np.ones(n), units=u)
        ar = np.arange(n)
        for name in self.options["inputs"]:
            self.add_input(name, val=np.ones(n), units=u)
            self.declare_partials(out, name, rows=ar, cols=ar, val=1.0)

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        names = self.options["inputs"]
        temp = np.zeros(self.options["vec_size"], dtype=np.result_type(*(inputs[k] for k in names)))
        for k in names:  # AddSubtractComp's operations: temp = temp + x * 1.0
            temp = temp + inputs[k] * 1.0
        outputs[self.options["output"]] = temp
        self._memo_save(inputs, outputs)
