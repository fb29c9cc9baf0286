"""Backward-Euler time integration of lumped thermal states over all mission time steps at once."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.tms import real

__all__ = ["BackwardEulerIntegrator"]


class BackwardEulerIntegrator(om.ImplicitComponent):
    """Implicit (backward) Euler for the lumped temperatures of paper Eq. 8, every time step at once.

    For each state ``x`` with rate ``x_rate`` (from Eq. 8, evaluated at the end of each step) the
    residual of step ``i`` (``i = 0 .. num_nodes-1``, node ``i`` is the end of step ``i``) is

        ``R_i = x_i - x_{i-1} - dt_i * x_rate_i``,  with ``x_{-1} = x_init``.

    All steps are unknowns of one Newton solve (the Jacobian is block lower-bidiagonal and sparse).
    Backward Euler is L-stable (no oscillation with steps longer than the small coolant time
    constant) and, summed over the steps, conserves energy exactly: ``sum_i C_i (x_i - x_{i-1}) =
    sum_i dt_i Q_net_i`` whenever ``x_rate = Q_net/C``, which the mission energy check uses.

    Inputs
    ------
    dt : step lengths (vector, s), > 0
    <state>_rate : rate of the state at the end of each step (vector, <units>/s)
    <state>_init : state at the start of the first step (scalar, <units>)

    Outputs
    -------
    <state> : state at the end of each step (vector, <units>), lower bound ``lower``

    Options
    -------
    num_nodes : int, time steps
    states : tuple of state names
    units : units of the states (default degR)
    lower : lower bound of the states (default 1.0, i.e. a positive absolute temperature)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("states", types=tuple)
        self.options.declare("units", default="degR", types=str)
        self.options.declare("lower", default=1.0, types=float)

    def setup(self):
        nn = self.options["num_nodes"]
        u = self.options["units"]
        ar = np.arange(nn)
        self.add_input("dt", val=np.ones(nn), units="s", desc="step lengths")
        rows = np.concatenate([ar, ar[1:]])
        cols = np.concatenate([ar, ar[:-1]])
        vals = np.concatenate([np.ones(nn), -np.ones(nn - 1)])
        for s in self.options["states"]:
            self.add_input(f"{s}_rate", val=np.zeros(nn), units=f"{u}/s", desc=f"rate of {s}")
            self.add_input(f"{s}_init", val=500.0, units=u, desc=f"{s} at the start")
            self.add_output(s, val=500.0 * np.ones(nn), units=u, lower=self.options["lower"], desc=s)
            self.declare_partials(s, s, rows=rows, cols=cols, val=vals)
            self.declare_partials(s, f"{s}_rate", rows=ar, cols=ar)
            self.declare_partials(s, "dt", rows=ar, cols=ar)
            self.declare_partials(s, f"{s}_init", rows=[0], cols=[0], val=-1.0)

    def apply_nonlinear(self, inputs, outputs, residuals):
        dt = inputs["dt"]
        if np.any(real(dt) <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: input 'dt' must be > 0 s (min {real(dt).min():g})")
        for s in self.options["states"]:
            x = outputs[s]
            prev = np.concatenate([np.atleast_1d(inputs[f"{s}_init"]), x[:-1]])
            residuals[s] = x - prev - dt * inputs[f"{s}_rate"]

    def linearize(self, inputs, outputs, J):
        for s in self.options["states"]:
            J[s, f"{s}_rate"] = -inputs["dt"]
            J[s, "dt"] = -inputs[f"{s}_rate"]
