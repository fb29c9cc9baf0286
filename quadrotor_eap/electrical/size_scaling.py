"""Per-unit electrical size: the electrical chain and its cooling loops are solved at a reference size
(the full design power) and scaled to the configuration's electrical size.

Why: every element of the electrical system (ratings, masses, losses: constant-efficiency and
per-unit resistance models) and of the TMS at its design point (the map reads its design values) is
homogeneous of degree one in size, so a chain of size ``s`` (electrical design power / design power)
loaded at the fraction ``r`` of its rating behaves as the full-size chain at ``r`` with every
extensive quantity times ``s``; temperatures, efficiencies and pressure ratios do not change. Solving
at the reference size keeps the TMS design regular even for the all-engine configuration (``s = 0``:
no electrical system, zero mass and zero loss, the same Problem and no singular solve). Only the pump
weight (Eqs. 2-3, an offset plus a power law) is not homogeneous; it is recomputed at the actual flow
(:class:`quadrotor_eap.tms.accounting.TMSAccounting`).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["ElectricalLoadShare", "ExtensiveScale"]


class ElectricalLoadShare(om.ExplicitComponent):
    """Load of the reference-size chain and the electrical size fraction::

        size_fraction    s = electrical_design_power / reference_power
        reference_load_i   = electric_power_i / s      (regularized: electric_power_i * s / (s^2 + eps^2))

    ``eps`` (option ``size_floor``, default 1e-9) only matters for s -> 0, where the electric power is
    zero too; the relative error is eps^2 / s^2 (4e-16 at s = 0.05).

    Inputs
    ------
    electric_power : (num_nodes,) hp     motor shaft power at the nodes (actual size)
    electrical_design_power : hp          actual electrical design power
    reference_power : hp                  the reference size (full design power)
    Outputs
    -------
    reference_load : (num_nodes,) hp      shaft power of the reference-size chain
    size_fraction : -                     s
    Options
    -------
    num_nodes : int; size_floor : float
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("size_floor", default=1e-9, types=float, lower=0.0)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("electric_power", val=np.zeros(nn), units="hp")
        self.add_input("electrical_design_power", val=0.0, units="hp")
        self.add_input("reference_power", val=607.0, units="hp")
        self.add_output("reference_load", val=np.zeros(nn), units="hp")
        self.add_output("size_fraction", val=0.0)
        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        self.declare_partials("reference_load", "electric_power", rows=ar, cols=ar)
        self.declare_partials("reference_load", ["electrical_design_power", "reference_power"], rows=ar, cols=z)
        self.declare_partials("size_fraction", ["electrical_design_power", "reference_power"])

    def compute(self, inputs, outputs):
        Pref = inputs["reference_power"]
        if not np.iscomplexobj(Pref) and Pref[0] <= 0.0:
            raise om.AnalysisError(f"{self.msginfo}: reference_power must be > 0, got {Pref[0]:g} hp")
        s = inputs["electrical_design_power"] / Pref
        e = self.options["size_floor"]
        outputs["size_fraction"] = s
        outputs["reference_load"] = inputs["electric_power"] * s / (s**2 + e**2)

    def compute_partials(self, inputs, J):
        Pref, Pel, P = inputs["reference_power"], inputs["electrical_design_power"], inputs["electric_power"]
        e = self.options["size_floor"]
        s = Pel / Pref
        g = s / (s**2 + e**2)
        dg_ds = (e**2 - s**2) / (s**2 + e**2) ** 2
        ds_dPel, ds_dPref = 1.0 / Pref, -Pel / Pref**2
        J["reference_load", "electric_power"] = np.broadcast_to(g, P.shape)
        J["reference_load", "electrical_design_power"] = P * dg_ds * ds_dPel
        J["reference_load", "reference_power"] = P * dg_ds * ds_dPref
        J["size_fraction", "electrical_design_power"] = ds_dPel
        J["size_fraction", "reference_power"] = ds_dPref


class ExtensiveScale(om.ExplicitComponent):
    """``<name> = size_fraction * <name>_ref`` for every extensive quantity of the reference-size chain.

    Inputs: ``size_fraction`` (-), ``<name>_ref`` for each entry of ``quantities``.
    Outputs: ``<name>`` (same units and shape).
    Options: ``quantities``: tuple of (name, units, size).
    """

    def initialize(self):
        self.options.declare("quantities", types=tuple)

    def setup(self):
        self.add_input("size_fraction", val=1.0)
        for name, units, n in self.options["quantities"]:
            self.add_input(f"{name}_ref", val=np.zeros(n), units=units)
            self.add_output(name, val=np.zeros(n), units=units)
            ar = np.arange(n)
            self.declare_partials(name, f"{name}_ref", rows=ar, cols=ar)
            self.declare_partials(name, "size_fraction", rows=ar, cols=np.zeros(n, dtype=int))

    def compute(self, inputs, outputs):
        s = inputs["size_fraction"]
        for name, _u, _n in self.options["quantities"]:
            outputs[name] = s * inputs[f"{name}_ref"]

    def compute_partials(self, inputs, J):
        s = inputs["size_fraction"]
        for name, _u, n in self.options["quantities"]:
            J[name, f"{name}_ref"] = np.full(n, s[0]) if not np.iscomplexobj(s) else np.full(n, s[0], dtype=complex)
            J[name, "size_fraction"] = inputs[f"{name}_ref"]
