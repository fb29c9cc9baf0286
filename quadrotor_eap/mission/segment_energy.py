"""Fuel and battery energy of every mission segment, and their mission totals."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

__all__ = ["SegmentEnergy"]


class SegmentEnergy(om.ExplicitComponent):
    """Energy and fuel drawn in every segment: node rate x segment duration, summed over the mission.

    Paper Table 1 (segment times), Sec. IV.B (fixed powertrain weight: range from the stored energy).
    Each segment flies one node (option ``segment_nodes``); cruise segments (option
    ``cruise_segments``) last ``cruise_time`` (an unknown of the integrated model), the others
    ``segment_fixed_time``. Battery energy drawn from storage is the terminal energy divided by
    ``battery_accounting_efficiency`` (the battery efficiency when it is counted as an energy loss,
    1 when it is counted only as a heat load, or 1 when ``battery_power`` is already chemical power;
    config ``mission.battery_efficiency_in_energy``)::

        dt_j         = segment_fixed_time_j + cruise_j * cruise_time
        fuel_j       = fuel_flow[node_j] * dt_j
        E_battery_j  = battery_power[node_j] * dt_j / battery_accounting_efficiency

    Inputs
    ------
    fuel_flow : float (num_nodes,)  [lbm/h]          engine fuel flow at each node
    battery_power : float (num_nodes,)  [kW]         power drawn at the battery terminals at each node
    segment_fixed_time : float (num_segments,)  [s]  duration of each segment (cruise entries ignored)
    cruise_time : float  [s]                         duration of each cruise segment (one flight)
    battery_accounting_efficiency : float  [-]       terminal / drawn energy (see above)

    Outputs
    -------
    segment_time : float (num_segments,)  [s]
    segment_fuel : float (num_segments,)  [lbm]
    segment_battery_energy : float (num_segments,)  [kW*h]   drawn from the battery
    fuel_used : float  [lbm]                                 mission total (flights + reserve)
    battery_energy_used : float  [kW*h]                      mission total drawn from the battery

    Options
    -------
    num_nodes : int
    segment_nodes : sequence of int (num_segments,)   node index of each segment
    cruise_segments : sequence of bool (num_segments,)
    """

    def initialize(self):
        self.options.declare("num_nodes", types=int, lower=1)
        self.options.declare("segment_nodes", desc="node index of every segment")
        self.options.declare("cruise_segments", desc="True for segments lasting cruise_time")

    def setup(self):
        nn = self.options["num_nodes"]
        seg = np.asarray(self.options["segment_nodes"], dtype=int)
        crz = np.asarray(self.options["cruise_segments"], dtype=bool)
        if seg.ndim != 1 or crz.shape != seg.shape:
            raise ValueError(
                f"{self.pathname or 'SegmentEnergy'}: segment_nodes and cruise_segments must be "
                f"1-D and of equal length (got {seg.shape} and {crz.shape})"
            )
        if seg.size and (seg.min() < 0 or seg.max() >= nn):
            raise ValueError(
                f"{self.pathname or 'SegmentEnergy'}: segment_nodes must be in [0, {nn - 1}], got {seg.tolist()}"
            )
        ns = seg.size
        self._seg, self._crz = seg, crz.astype(float)
        self._kf = convert_units(1.0, "lbm/h", "lbm/s")
        self._ke = convert_units(1.0, "kW*s", "kW*h")

        self.add_input("fuel_flow", val=np.zeros(nn), units="lbm/h")
        self.add_input("battery_power", val=np.zeros(nn), units="kW")
        self.add_input("segment_fixed_time", val=np.zeros(ns), units="s")
        self.add_input("cruise_time", val=0.0, units="s")
        self.add_input("battery_accounting_efficiency", val=1.0)
        self.add_output("segment_time", val=np.zeros(ns), units="s")
        self.add_output("segment_fuel", val=np.zeros(ns), units="lbm")
        self.add_output("segment_battery_energy", val=np.zeros(ns), units="kW*h")
        self.add_output("fuel_used", val=0.0, units="lbm")
        self.add_output("battery_energy_used", val=0.0, units="kW*h")

        ar = np.arange(ns)
        z = np.zeros(ns, dtype=int)
        cz = np.nonzero(crz)[0]
        self.declare_partials("segment_time", "segment_fixed_time", rows=ar, cols=ar, val=1.0)
        self.declare_partials("segment_time", "cruise_time", rows=cz, cols=np.zeros(cz.size, dtype=int), val=1.0)
        for out, rate in (("segment_fuel", "fuel_flow"), ("segment_battery_energy", "battery_power")):
            self.declare_partials(out, rate, rows=ar, cols=seg)
            self.declare_partials(out, "segment_fixed_time", rows=ar, cols=ar)
            self.declare_partials(out, "cruise_time", rows=cz, cols=np.zeros(cz.size, dtype=int))
        self.declare_partials("segment_battery_energy", "battery_accounting_efficiency", rows=ar, cols=z)
        self.declare_partials("fuel_used", ["fuel_flow", "segment_fixed_time", "cruise_time"])
        self.declare_partials(
            "battery_energy_used",
            ["battery_power", "segment_fixed_time", "cruise_time", "battery_accounting_efficiency"],
        )

    def compute(self, inputs, outputs):
        eta = inputs["battery_accounting_efficiency"]
        if np.real(eta) <= 0.0 or np.real(eta) > 1.0:
            raise om.AnalysisError(
                f"{self.pathname}: battery_accounting_efficiency must be in (0, 1], got {np.real(eta)}"
            )
        dt = inputs["segment_fixed_time"] + self._crz * inputs["cruise_time"]
        fuel = inputs["fuel_flow"][self._seg] * dt * self._kf
        ebat = inputs["battery_power"][self._seg] * dt * self._ke / eta
        outputs["segment_time"] = dt
        outputs["segment_fuel"] = fuel
        outputs["segment_battery_energy"] = ebat
        outputs["fuel_used"] = np.sum(fuel)
        outputs["battery_energy_used"] = np.sum(ebat)

    def compute_partials(self, inputs, J):
        nn = self.options["num_nodes"]
        eta = inputs["battery_accounting_efficiency"]
        dt = inputs["segment_fixed_time"] + self._crz * inputs["cruise_time"]
        wf = inputs["fuel_flow"][self._seg] * self._kf  # d fuel_j / d dt_j
        wb = inputs["battery_power"][self._seg] * self._ke / eta
        J["segment_fuel", "fuel_flow"] = dt * self._kf
        J["segment_fuel", "segment_fixed_time"] = wf
        J["segment_fuel", "cruise_time"] = wf[self._crz > 0]
        J["segment_battery_energy", "battery_power"] = dt * self._ke / eta
        J["segment_battery_energy", "segment_fixed_time"] = wb
        J["segment_battery_energy", "cruise_time"] = wb[self._crz > 0]
        J["segment_battery_energy", "battery_accounting_efficiency"] = -wb * dt / eta
        # totals: node sums of segment durations
        J["fuel_used", "fuel_flow"] = _bincount_c(self._seg, dt, nn) * self._kf
        J["fuel_used", "segment_fixed_time"] = wf
        J["fuel_used", "cruise_time"] = np.sum(wf * self._crz)
        J["battery_energy_used", "battery_power"] = _bincount_c(self._seg, dt, nn) * self._ke / eta
        J["battery_energy_used", "segment_fixed_time"] = wb
        J["battery_energy_used", "cruise_time"] = np.sum(wb * self._crz)
        J["battery_energy_used", "battery_accounting_efficiency"] = -np.sum(wb * dt) / eta


def _bincount_c(idx, w, n):
    """``np.bincount`` that keeps complex weights (complex-step safe)."""
    out = np.zeros(n, dtype=np.result_type(w, float))
    np.add.at(out, idx, w)
    return out
