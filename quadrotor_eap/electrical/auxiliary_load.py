"""TMS pumps and fans drawn from the battery (paper Sec. III.C: the coupling of the TMS to the powertrain)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["AuxiliaryLoad"]


class AuxiliaryLoad(om.ExplicitComponent):
    """Battery power drawn from the stored energy, including the auxiliary (TMS) electrical load.

    The pumps and puller fans are electric and fed from the DC bus. At each node the battery supplies
    them at its operating efficiency at that node::

        battery_power_total = chain_power + aux_power / battery_op_efficiency

    ``chain_power`` is what the motor chain takes from the stored energy: the battery's chemical power
    when its losses count as energy (``mission.battery_efficiency_in_energy``, default), else its
    terminal power (losses then only a heat load) with ``battery_op_efficiency`` = 1.

    and the battery heat includes the loss of that auxiliary current (fed back to the battery loop,
    which closes the TMS <-> powertrain coupling the paper mentions)::

        battery_heat_total = battery_heat + aux_power * (1 / battery_op_efficiency - 1)

    Inputs
    ------
    chain_power : (num_nodes,) kW          from the electrical chain driving the motors
    battery_op_efficiency : (num_nodes,) - terminal / chemical power at that node, (0, 1]
    aux_power : (num_nodes,) kW            TMS pumps + fans
    battery_heat : (num_nodes,) kW         battery loss of the motor chain's current

    Outputs
    -------
    battery_power_total : (num_nodes,) kW
    battery_peak_power : kW      the largest node value (sizes a power-limited battery)
    battery_heat_total : (num_nodes,) kW

    Options
    -------
    num_nodes : int
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("chain_power", val=np.zeros(nn), units="kW")
        self.add_input("battery_op_efficiency", val=np.ones(nn))
        self.add_input("aux_power", val=np.zeros(nn), units="kW")
        self.add_output("battery_power_total", val=np.zeros(nn), units="kW")
        self.add_output("battery_peak_power", val=0.0, units="kW")
        ar = np.arange(nn)
        self.add_input("battery_heat", val=np.zeros(nn), units="kW")
        self.add_output("battery_heat_total", val=np.zeros(nn), units="kW")
        self.declare_partials("battery_heat_total", "battery_heat", rows=ar, cols=ar, val=1.0)
        self.declare_partials("battery_heat_total", ["aux_power", "battery_op_efficiency"], rows=ar, cols=ar)
        self.declare_partials("battery_peak_power", ["chain_power", "battery_op_efficiency", "aux_power"])
        self.declare_partials("battery_power_total", "chain_power", rows=ar, cols=ar, val=1.0)
        self.declare_partials("battery_power_total", ["battery_op_efficiency", "aux_power"], rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        eff = inputs["battery_op_efficiency"]
        if not np.iscomplexobj(eff) and np.any(eff <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: battery_op_efficiency must be > 0, got {eff}")
        tot = inputs["chain_power"] + inputs["aux_power"] / eff
        outputs["battery_power_total"] = tot
        outputs["battery_heat_total"] = inputs["battery_heat"] + inputs["aux_power"] * (1.0 / eff - 1.0)
        outputs["battery_peak_power"] = tot[np.argmax(tot.real)]

    def compute_partials(self, inputs, J):
        eff = inputs["battery_op_efficiency"]
        J["battery_power_total", "aux_power"] = 1.0 / eff
        J["battery_power_total", "battery_op_efficiency"] = -inputs["aux_power"] / eff**2
        J["battery_heat_total", "aux_power"] = 1.0 / eff - 1.0
        J["battery_heat_total", "battery_op_efficiency"] = -inputs["aux_power"] / eff**2
        tot = inputs["chain_power"] + inputs["aux_power"] / eff
        k = int(np.argmax(tot.real))
        nn = len(tot)
        for name, d in (
            ("chain_power", 1.0),
            ("aux_power", 1.0 / eff[k]),
            ("battery_op_efficiency", -inputs["aux_power"][k] / eff[k] ** 2),
        ):
            row = np.zeros(nn)
            row[k] = d
            J["battery_peak_power", name] = row
