"""The cooling air's momentum drag as rotor shaft power, and its fuel / battery cost (issue 17).

:class:`DragShaftPower`: the rotor model's energy approach (:mod:`quadrotor_eap.vehicle.rotor`)
writes the shaft power as ideal power over the calibrated efficiency factor of the point type,
``P = T (v + Vz) / eta``; an extra propulsive force D at flight speed V adds ``D V`` to the ideal
power, so ``dP_shaft = D V / eta_kind`` (hover-type nodes fly at V = 0: no drag power).

:class:`DragPowerCharge`: the extra shaft power is supplied by the node's sources in the node's
split at the node's specific consumption: every source's draw rises by the fraction ``r = dP /
demand`` (``fuel_flow * (1 + r)``, ``battery_power * (1 + r)``). A first-order charge: the drag power
is ~1 % of the node demand, so the engine's and battery's marginal and average specific
consumptions differ by a second-order amount; the sizing (engine T4, the electrical rating, the
battery peak power) does not see it (stated in the report).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

__all__ = ["DragShaftPower", "DragPowerCharge"]

_HP_PER_LBF_FT_S = convert_units(1.0, "lbf*ft/s", "hp")  # 1/550


class DragShaftPower(om.ExplicitComponent):
    """Extra rotor shaft power for a drag force at each node: ``power = D V / eta[kind(node)]``.

    Inputs: ``drag`` (num_nodes, lbf), ``V`` (num_nodes, ft/s), ``efficiency`` (3, -: the rotor
    calibration's factors for hover, climb, cruise).  Outputs: ``power`` (num_nodes, hp).
    Options: ``num_nodes``, ``kind_index`` (per node: index into the efficiency vector).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("kind_index", types=tuple)

    def setup(self):
        nn = self.options["num_nodes"]
        k = np.asarray(self.options["kind_index"], dtype=int)
        if k.shape != (nn,):
            raise ValueError(f"{self.msginfo}: kind_index needs {nn} entries")
        self._k = k
        self.add_input("drag", val=np.zeros(nn), units="lbf")
        self.add_input("V", val=np.zeros(nn), units="ft/s")
        self.add_input("efficiency", val=0.5 * np.ones(3))
        self.add_output("power", val=np.zeros(nn), units="hp")
        ar = np.arange(nn)
        self.declare_partials("power", ["drag", "V"], rows=ar, cols=ar)
        self.declare_partials("power", "efficiency", rows=ar, cols=k)

    def compute(self, inputs, outputs):
        eta = inputs["efficiency"][self._k]
        outputs["power"] = inputs["drag"] * inputs["V"] / eta * _HP_PER_LBF_FT_S

    def compute_partials(self, inputs, J):
        eta = inputs["efficiency"][self._k]
        D, V = inputs["drag"], inputs["V"]
        J["power", "drag"] = V / eta * _HP_PER_LBF_FT_S
        J["power", "V"] = D / eta * _HP_PER_LBF_FT_S
        J["power", "efficiency"] = -D * V / eta**2 * _HP_PER_LBF_FT_S


class DragPowerCharge(om.ExplicitComponent):
    """Fuel flow and battery power with the drag power supplied in the node's split (module docstring):
    ``r = drag_power / demand``, ``fuel_flow_total = fuel_flow (1 + r)``, ``battery_power_total =
    battery_power (1 + r)``, ``drag_fuel_flow = fuel_flow r``, ``drag_battery_power = battery_power r``.

    Inputs (num_nodes): ``fuel_flow`` (lbm/h), ``battery_power`` (kW), ``demand`` (hp, > 0),
    ``drag_power`` (hp).  Outputs (num_nodes): ``fuel_flow_total``, ``drag_fuel_flow`` (lbm/h),
    ``battery_power_total``, ``drag_battery_power`` (kW).  Options: ``num_nodes``.
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("fuel_flow", val=np.zeros(nn), units="lbm/h")
        self.add_input("battery_power", val=np.zeros(nn), units="kW")
        self.add_input("demand", val=np.ones(nn), units="hp")
        self.add_input("drag_power", val=np.zeros(nn), units="hp")
        ar = np.arange(nn)
        for src, u in (("fuel_flow", "lbm/h"), ("battery_power", "kW")):
            for out in (f"{src}_total", f"drag_{src}"):
                self.add_output(out, val=np.zeros(nn), units=u)
                self.declare_partials(out, [src, "demand", "drag_power"], rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        d = inputs["demand"]
        if np.any(np.real(d) <= 0.0):
            raise om.AnalysisError(f"{self.msginfo}: demand must be > 0 at every node")
        r = inputs["drag_power"] / d
        for src in ("fuel_flow", "battery_power"):
            outputs[f"{src}_total"] = inputs[src] * (1.0 + r)
            outputs[f"drag_{src}"] = inputs[src] * r

    def compute_partials(self, inputs, J):
        d, dp = inputs["demand"], inputs["drag_power"]
        r = dp / d
        for src in ("fuel_flow", "battery_power"):
            x = inputs[src]
            J[f"{src}_total", src] = 1.0 + r
            J[f"drag_{src}", src] = r
            for out in (f"{src}_total", f"drag_{src}"):
                J[out, "demand"] = -x * r / d
                J[out, "drag_power"] = x / d
