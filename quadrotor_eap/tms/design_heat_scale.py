"""Design heat loads of a cooling loop as a multiple of the design-point loads (issue 20).

The paper sizes every loop at the TMS design point for the design-point heat loads (scale 1,
``tms.<loop>_loop_design_heat_scale``); a loop sized for another multiple is the transient sizing's
design variable (:mod:`quadrotor_eap.app.optimization.transient`). The loop sizing (coolant flow, HX
volume, air flow, nozzle throat) is linear in the design heat (paper Sec. III.B sizing,
:class:`~quadrotor_eap.tms.cooling_loop.CoolingLoopDesign`), so the scale is the loop's size.
"""

from __future__ import annotations

import openmdao.api as om

__all__ = ["DesignHeatScale"]


class DesignHeatScale(om.ExplicitComponent):
    """Design heat loads of a loop: ``<load>_heat = fraction * <load>_heat_ref``.

    Inputs: ``fraction`` (-), ``<load>_heat_ref`` (kW).  Outputs: ``<load>_heat`` (kW).
    Options: ``loads`` (tuple of load names).
    """

    def initialize(self):
        self.options.declare("loads", types=tuple)

    def setup(self):
        self.add_input("fraction", val=1.0)
        for ld in self.options["loads"]:
            self.add_input(f"{ld}_heat_ref", val=1.0, units="kW")
            self.add_output(f"{ld}_heat", val=1.0, units="kW")
            self.declare_partials(f"{ld}_heat", ["fraction", f"{ld}_heat_ref"])

    def compute(self, inputs, outputs):
        for ld in self.options["loads"]:
            outputs[f"{ld}_heat"] = inputs["fraction"] * inputs[f"{ld}_heat_ref"]

    def compute_partials(self, inputs, J):
        for ld in self.options["loads"]:
            J[f"{ld}_heat", "fraction"] = inputs[f"{ld}_heat_ref"]
            J[f"{ld}_heat", f"{ld}_heat_ref"] = inputs["fraction"]
