"""Solid-state / DC circuit breaker (paper Table 3: 250 kW/kg, efficiency 0.995)."""

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute

from ._perunit import LBM_PER_KG, check_current_fraction, check_nonnegative, series_element


class Breaker(MemoizedCompute, om.ExplicitComponent):
    """DC breaker(s) modeled as a series resistance sized (in ``ElectricalRatings``) so that the design
    efficiency is the Table 3 value: rated drop ``dV_r = (1 - eta) V_in,design`` at the rated current,
    as in the NPSS Power System Library's Breaker (on design it picks R for the design efficiency).

    Off design, at per-unit current ``u = I / I_r``::

        V_out = V_in - u dV_r,   I = u I_r,   loss = u^2 dV_r I_r  (per unit; R = dV_r / I_r)

    so efficiency = V_out / V_in = 0.995 at design and falls with current. Mass = rated (design input)
    power / specific power (250 kW/kg). One breaker element means one two-pole DC unit (the NPSS
    library counts a DC breaker as two units, efficiency squared and mass doubled; we use the Table 3
    number once per breaker location). Loss heat goes to the surroundings (air cooled).

    Options: ``num_nodes``; ``num_units`` (identical breakers in parallel branches, each carrying ``u I_r``).

    Inputs: ``current_fraction`` (-, nn, current / rated current, >= 0); ``voltage_in`` (V, nn);
    ``rated_current`` (A, per breaker); ``rated_voltage_drop`` (V); ``rated_power`` (kW, per breaker);
    ``specific_power`` (kW/kg).

    Outputs: ``voltage_out`` (V, nn); ``current`` (A, nn, per breaker); ``heat_loss`` (kW, nn, total);
    ``sizing_margin`` (-, nn, 1 - current / rated current);
    ``mass`` (lbm, all breakers).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")
        self.options.declare("num_units", default=1, types=int, lower=1, desc="identical breakers")

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("current_fraction", val=np.ones(nn), desc="current / rated current")
        self.add_input("voltage_in", val=1000.0 * np.ones(nn), units="V", desc="upstream voltage")
        self.add_input("rated_current", val=1.0, units="A", desc="rated (design) current per breaker")
        self.add_input("rated_voltage_drop", val=1.0, units="V", desc="voltage drop at the rated current")
        self.add_input("rated_power", val=1.0, units="kW", desc="rated (design input) power per breaker")
        self.add_input("specific_power", val=250.0, units="kW/kg", desc="rated power per mass")
        self.add_output("voltage_out", val=1000.0 * np.ones(nn), units="V", desc="downstream voltage")
        self.add_output("current", val=np.ones(nn), units="A", desc="current per breaker")
        self.add_output("heat_loss", val=np.zeros(nn), units="kW", desc="loss heat, all breakers")
        self.add_output("sizing_margin", val=np.zeros(nn), desc="1 - current / rated current")
        self.add_output("mass", val=0.0, units="lbm", desc="mass of all breakers")
        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        self.declare_partials("voltage_out", ["current_fraction", "voltage_in"], rows=ar, cols=ar)
        self.declare_partials("voltage_out", "rated_voltage_drop", rows=ar, cols=z)
        self.declare_partials("current", "current_fraction", rows=ar, cols=ar)
        self.declare_partials("sizing_margin", "current_fraction", rows=ar, cols=ar, val=-1.0)
        self.declare_partials("current", "rated_current", rows=ar, cols=z)
        self.declare_partials("heat_loss", "current_fraction", rows=ar, cols=ar)
        self.declare_partials("heat_loss", ["rated_voltage_drop", "rated_current"], rows=ar, cols=z)
        self.declare_partials("mass", ["rated_power", "specific_power"])

    def _run(self, inputs):
        return series_element(
            inputs["current_fraction"],
            inputs["voltage_in"],
            inputs["rated_voltage_drop"],
            inputs["rated_current"],
            self.options["num_units"],
        )

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        check_current_fraction(self, inputs["current_fraction"])
        for name, units in (("rated_current", "A"), ("rated_voltage_drop", "V"), ("rated_power", "kW")):
            check_nonnegative(self, name, inputs[name], units)
        v_out, cur, loss, _ = self._memo_state(inputs, self._run)
        outputs["voltage_out"] = v_out
        outputs["current"] = cur
        outputs["sizing_margin"] = 1.0 - inputs["current_fraction"]
        outputs["heat_loss"] = loss
        outputs["mass"] = self.options["num_units"] * inputs["rated_power"] / inputs["specific_power"] * LBM_PER_KG
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        *_, d = self._memo_state(inputs, self._run)
        names = {
            "u": "current_fraction",
            "v_in": "voltage_in",
            "dv_r": "rated_voltage_drop",
            "i_r": "rated_current",
            "v_out": "voltage_out",
            "current": "current",
            "loss": "heat_loss",
        }
        for (of, wrt), val in d.items():
            J[names[of], names[wrt]] = val
        n, sp = self.options["num_units"], inputs["specific_power"]
        J["mass", "rated_power"] = n / sp * LBM_PER_KG
        J["mass", "specific_power"] = -n * inputs["rated_power"] / sp**2 * LBM_PER_KG
