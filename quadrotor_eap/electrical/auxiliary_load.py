"""TMS pumps and fans drawn from the battery (paper Sec. III.C: the coupling of the TMS to the powertrain)."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["AuxiliaryLoad"]


class AuxiliaryLoad(om.ExplicitComponent):
    """Battery chemical power including the auxiliary (TMS) electrical load.

    The pumps and puller fans are electric and fed from the DC bus. At each node the battery supplies
    them at its operating efficiency at that node::

        battery_power_total = battery_chem_power + aux_power / battery_op_efficiency

    (the extra battery heat of the auxiliary current, second order, is not fed back to the battery
    loop; stated in the README.)

    Inputs
    ------
    battery_chem_power : (num_nodes,) kW   from the electrical chain driving the motors
    battery_op_efficiency : (num_nodes,) - terminal / chemical power at that node, (0, 1]
    aux_power : (num_nodes,) kW            TMS pumps + fans

    Outputs
    -------
    battery_power_total : (num_nodes,) kW

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("battery_chem_power", val=np.zeros(nn), units="kW")
        self.add_input("battery_op_efficiency", val=np.ones(nn))
        self.add_input("aux_power", val=np.zeros(nn), units="kW")
        self.add_output("battery_power_total", val=np.zeros(nn), units="kW")
        ar = np.arange(nn)
        self.declare_partials("battery_power_total", "battery_chem_power", rows=ar, cols=ar, val=1.0)
        self.declare_partials("battery_power_total", ["battery_op_efficiency", "aux_power"], rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        eff = inputs["battery_op_efficiency"]
        if not np.iscomplexobj(eff) and np.any(eff <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: battery_op_efficiency must be > 0, got {eff}")
        outputs["battery_power_total"] = inputs["battery_chem_power"] + inputs["aux_power"] / eff

    def compute_partials(self, inputs, J):
        eff = inputs["battery_op_efficiency"]
        J["battery_power_total", "aux_power"] = 1.0 / eff
        J["battery_power_total", "battery_op_efficiency"] = -inputs["aux_power"] / eff ** 2
