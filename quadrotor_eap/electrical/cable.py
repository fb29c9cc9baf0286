"""DC feeder cable of a rotor pylon (paper Table 3: 5 m per rotor pylon)."""

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

from quadrotor_eap.properties.memo import MemoizedCompute

from ._perunit import LBM_PER_KG, check_current_fraction, check_nonnegative, check_positive, series_element

MM2_PER_M2 = convert_units(1.0, "m**2", "mm**2")


def cable_rated_drop(resistivity, conductors, length, current_density):
    """Voltage drop (V) of a cable run at its rated current: ``rho * (N L) * J``.

    With the conductor area set by the current density, ``A = I_r / J``, the loop resistance
    ``R = rho N L / A`` gives ``I_r R = rho N L J``: independent of the rating. Returns the drop and its
    partials w.r.t. (resistivity, conductors, length, current_density).
    """
    nl = conductors * length
    drop = resistivity * nl * current_density
    return drop, (
        nl * current_density,
        resistivity * length * current_density,
        resistivity * conductors * current_density,
        resistivity * nl,
    )


class Cable(MemoizedCompute, om.ExplicitComponent):
    """Copper DC cable(s) from the bus to a motor driver, one per rotor branch.

    Conductor model: area from the rated (design) current and a current density (ampacity
    assumption), ``A = I_r / J``; resistance of the go-and-return loop ``R = rho N L / A``; at per-unit
    current ``u = I / I_r``::

        V_out = V_in - u rho N L J,   I = u I_r,   loss = u^2 I_r (rho N L J)    (per cable)
        mass  = density * A * N L * insulation_factor                            (per cable)

    Written per unit of rating so that a zero rating is regular (zero mass, zero loss). Loss heat goes
    to the surroundings. The NPSS Power System Library sizes cables by 'SpecificAmperage' (170 A m/kg
    per conductor); the defaults here (4 A/mm^2, copper, x1.4 insulation) give 1/(8890*1.4/4e6) =
    321 A m/kg per conductor.

    Options: ``num_nodes``; ``num_units`` (identical cables, one per branch).

    Inputs: ``current_fraction`` (-, nn); ``voltage_in`` (V, nn); ``rated_current`` (A, per cable);
    ``length`` (m, per run); ``resistivity`` (ohm*m); ``current_density`` (A/m**2, at rated current);
    ``density`` (kg/m**3); ``insulation_factor`` (-); ``conductors`` (-, per run, 2 for DC).

    Outputs: ``voltage_out`` (V, nn); ``current`` (A, nn, per cable); ``heat_loss`` (kW, nn, total);
    ``sizing_margin`` (-, nn, 1 - current / rated current);
    ``conductor_area`` (mm**2, per conductor); ``rated_voltage_drop`` (V); ``mass`` (lbm, all cables).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")
        self.options.declare("num_units", default=1, types=int, lower=1, desc="identical cables")

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("current_fraction", val=np.ones(nn), desc="current / rated current")
        self.add_input("voltage_in", val=1000.0 * np.ones(nn), units="V", desc="bus-side voltage")
        self.add_input("rated_current", val=1.0, units="A", desc="rated (design) current per cable")
        self.add_input("length", val=5.0, units="m", desc="length of the cable run")
        self.add_input("resistivity", val=2.0e-8, units="ohm*m", desc="conductor resistivity")
        self.add_input("current_density", val=4.0e6, units="A/m**2", desc="current density at rating")
        self.add_input("density", val=8890.0, units="kg/m**3", desc="conductor density")
        self.add_input("insulation_factor", val=1.4, desc="cable mass / conductor mass")
        self.add_input("conductors", val=2.0, desc="conductors per run")
        self.add_output("voltage_out", val=1000.0 * np.ones(nn), units="V", desc="load-side voltage")
        self.add_output("current", val=np.ones(nn), units="A", desc="current per cable")
        self.add_output("heat_loss", val=np.zeros(nn), units="kW", desc="loss heat, all cables")
        self.add_output("conductor_area", val=1.0, units="mm**2", desc="conductor cross-section")
        self.add_output("rated_voltage_drop", val=1.0, units="V", desc="voltage drop at rated current")
        self.add_output("sizing_margin", val=np.zeros(nn), desc="1 - current / rated current")
        self.add_output("mass", val=0.0, units="lbm", desc="mass of all cables")
        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        geo = ["resistivity", "conductors", "length", "current_density"]
        self.declare_partials("voltage_out", ["current_fraction", "voltage_in"], rows=ar, cols=ar)
        self.declare_partials("voltage_out", geo, rows=ar, cols=z)
        self.declare_partials("current", "current_fraction", rows=ar, cols=ar)
        self.declare_partials("sizing_margin", "current_fraction", rows=ar, cols=ar, val=-1.0)
        self.declare_partials("current", "rated_current", rows=ar, cols=z)
        self.declare_partials("heat_loss", "current_fraction", rows=ar, cols=ar)
        self.declare_partials("heat_loss", geo + ["rated_current"], rows=ar, cols=z)
        self.declare_partials("conductor_area", ["rated_current", "current_density"])
        self.declare_partials("rated_voltage_drop", geo)
        self.declare_partials(
            "mass", ["rated_current", "current_density", "density", "insulation_factor", "conductors", "length"]
        )

    def _run(self, inputs):
        drop, ddrop = cable_rated_drop(
            inputs["resistivity"], inputs["conductors"], inputs["length"], inputs["current_density"]
        )
        out = series_element(
            inputs["current_fraction"], inputs["voltage_in"], drop, inputs["rated_current"], self.options["num_units"]
        )
        return drop, ddrop, out

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        check_current_fraction(self, inputs["current_fraction"])
        check_nonnegative(self, "rated_current", inputs["rated_current"], "A")
        for name in ("length", "resistivity", "current_density", "density", "insulation_factor", "conductors"):
            check_positive(self, name, inputs[name])
        drop, _, (v_out, cur, loss, _) = self._memo_state(inputs, self._run)
        n = self.options["num_units"]
        area = inputs["rated_current"] / inputs["current_density"]
        outputs["voltage_out"] = v_out
        outputs["current"] = cur
        outputs["sizing_margin"] = 1.0 - inputs["current_fraction"]
        outputs["heat_loss"] = loss
        outputs["rated_voltage_drop"] = drop
        outputs["conductor_area"] = area * MM2_PER_M2
        outputs["mass"] = (
            n
            * inputs["density"]
            * area
            * inputs["conductors"]
            * inputs["length"]
            * inputs["insulation_factor"]
            * LBM_PER_KG
        )
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        drop, ddrop, (_, _, _, d) = self._memo_state(inputs, self._run)
        geo = ("resistivity", "conductors", "length", "current_density")
        J["voltage_out", "current_fraction"] = d["v_out", "u"]
        J["voltage_out", "voltage_in"] = d["v_out", "v_in"]
        J["current", "current_fraction"] = d["current", "u"]
        J["current", "rated_current"] = d["current", "i_r"]
        J["heat_loss", "current_fraction"] = d["loss", "u"]
        J["heat_loss", "rated_current"] = d["loss", "i_r"]
        for name, dd in zip(geo, ddrop):
            J["voltage_out", name] = d["v_out", "dv_r"] * dd
            J["heat_loss", name] = d["loss", "dv_r"] * dd
            J["rated_voltage_drop", name] = dd
        n = self.options["num_units"]
        i_r, jd = inputs["rated_current"], inputs["current_density"]
        rho_m, fi = inputs["density"], inputs["insulation_factor"]
        nc, ln = inputs["conductors"], inputs["length"]
        J["conductor_area", "rated_current"] = MM2_PER_M2 / jd
        J["conductor_area", "current_density"] = -MM2_PER_M2 * i_r / jd**2
        base = n * rho_m * nc * ln * fi * LBM_PER_KG
        m = base * i_r / jd
        J["mass", "rated_current"] = base / jd
        J["mass", "current_density"] = -m / jd
        J["mass", "density"] = m / rho_m
        J["mass", "insulation_factor"] = m / fi
        J["mass", "conductors"] = m / nc
        J["mass", "length"] = m / ln
