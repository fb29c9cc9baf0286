"""Battery pack (paper Table 3: 1000 V DC, efficiency 0.944, 400 Wh/kg)."""

import numpy as np
import openmdao.api as om

from quadrotor_eap.properties.memo import MemoizedCompute

from ._perunit import (
    KW_PER_W,
    LBM_PER_KG,
    add_scalar_partials,
    check_current_fraction,
    check_efficiency,
    check_nonnegative,
    check_positive,
    safe_ratio,
    who,
)


class Battery(MemoizedCompute, om.ExplicitComponent):
    """Battery pack: open-circuit voltage ``V0`` behind an internal resistance (Thevenin model).

    The resistance is sized so that the efficiency, defined as terminal power / chemical power
    ``= V_t / V0``, equals ``eta_d`` (0.944, Table 3) at the design discharge (rated chemical power
    ``P_r = V0 I_r``): ``R = (1 - eta_d) V0 / I_r``. Written per unit of the rated current,
    ``u = I / I_r``::

        P_chem = u P_r                      (power drawn from the chemistry, = V0 I)
        Q      = u^2 (1 - eta_d) P_r        (I^2 R, heat to the battery cooling loop)
        P_term = P_chem - Q,   V_t = V0 (1 - u (1 - eta_d)),   efficiency = 1 - u (1 - eta_d)

    so the efficiency is exactly ``eta_d`` at ``u = 1`` and falls linearly with current. The terminal
    power peaks at ``u* = 1 / (2 (1 - eta_d))`` (``V0^2 / 4R = P_r / (4 (1 - eta_d))``); beyond it the
    voltage collapses and an AnalysisError names the battery (the bus also checks the whole circuit).
    ``V0`` is the Table 3 voltage (1000 V; terminal 944 V at design).

    Mass: the larger of the energy-limited mass ``E_req / e`` and the power-limited mass
    ``eta_d P_r / p`` (design terminal power over the specific power ``p``), combined by the smooth
    max ``(a + b + sqrt((a - b)^2 + d^2) - d) / 2`` (``d``: ``mass_smoothing``; zero at a = b = 0; at
    most d/2 below the larger where one dominates). Energy capacity = mass * specific energy (full
    capacity, at open-circuit voltage). C-rate = chemical power / full energy capacity (1/h; = current /
    ampere-hour capacity), per node; the mission's C-rate is its largest value.

    Options: ``num_nodes``; ``rating_floor`` (kW, regularizes the C-rate ratio at zero capacity).

    Inputs: ``current_fraction`` (-, nn, current / rated current); ``rated_power`` (kW, chemical power at
    the design discharge); ``open_circuit_voltage`` (V); ``design_efficiency`` (-); ``specific_energy``
    (kW*h/kg); ``specific_power`` (kW/kg); ``energy_required`` (kW*h); ``mass_smoothing`` (kg).

    Outputs (nn): ``chemical_power``, ``terminal_power``, ``heat_loss`` (kW); ``terminal_voltage`` (V);
    ``current`` (A); ``efficiency`` (-); ``c_rate`` (1/h); ``sizing_margin`` (-, 1 - current / design
    current, < 0 above the design discharge). Scalars: ``max_power`` (kW, V0^2/4R);
    ``energy_capacity`` (kW*h); ``mass`` (lbm).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1, desc="mission points")
        self.options.declare(
            "rating_floor",
            default=1.0e-6,
            types=float,
            lower=0.0,
            desc="kW (kW*h for the C-rate), regularization of per-unit ratios",
        )

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("current_fraction", val=np.ones(nn), desc="current / rated current")
        self.add_input("rated_power", val=1.0, units="kW", desc="chemical power at the design discharge")
        self.add_input("open_circuit_voltage", val=1000.0, units="V", desc="open-circuit voltage V0")
        self.add_input("design_efficiency", val=0.944, desc="terminal / chemical power at design")
        self.add_input("specific_energy", val=0.4, units="kW*h/kg", desc="pack specific energy")
        self.add_input("specific_power", val=2.0, units="kW/kg", desc="pack specific power")
        self.add_input("energy_required", val=0.0, units="kW*h", desc="energy capacity needed")
        self.add_input("mass_smoothing", val=0.1, units="kg", desc="smooth-max width")
        for name, units, val in (
            ("chemical_power", "kW", 1.0),
            ("terminal_power", "kW", 1.0),
            ("heat_loss", "kW", 0.0),
            ("terminal_voltage", "V", 1000.0),
            ("current", "A", 1.0),
            ("efficiency", None, 1.0),
            ("c_rate", "1/h", 0.0),
        ):
            self.add_output(name, val=val * np.ones(nn), units=units)
        self.add_output("sizing_margin", val=np.zeros(nn), desc="1 - current / design current")
        self.declare_partials("sizing_margin", "current_fraction", rows=np.arange(nn), cols=np.arange(nn), val=-1.0)
        self.add_output("max_power", val=1.0, units="kW", desc="maximum terminal power V0^2/(4R)")
        self.add_output("energy_capacity", val=0.0, units="kW*h", desc="full energy capacity")
        self.add_output("mass", val=0.0, units="lbm", desc="battery pack mass")

        ar = np.arange(nn)
        perf = ["chemical_power", "terminal_power", "heat_loss", "current", "c_rate"]
        for of in perf + ["terminal_voltage", "efficiency"]:
            self.declare_partials(of, "current_fraction", rows=ar, cols=ar)
        add_scalar_partials(self, "chemical_power", ["rated_power"], nn)
        add_scalar_partials(self, "heat_loss", ["rated_power", "design_efficiency"], nn)
        add_scalar_partials(self, "terminal_power", ["rated_power", "design_efficiency"], nn)
        add_scalar_partials(self, "current", ["rated_power", "open_circuit_voltage"], nn)
        add_scalar_partials(self, "terminal_voltage", ["open_circuit_voltage", "design_efficiency"], nn)
        add_scalar_partials(self, "efficiency", ["design_efficiency"], nn)
        self._mass_in = [
            "rated_power",
            "design_efficiency",
            "specific_energy",
            "specific_power",
            "energy_required",
            "mass_smoothing",
        ]
        add_scalar_partials(self, "c_rate", self._mass_in, nn)
        self.declare_partials("max_power", ["rated_power", "design_efficiency"])
        self.declare_partials("mass", self._mass_in)
        self.declare_partials("energy_capacity", self._mass_in)

    def _mass_kg(self, inputs):
        """Smooth-max pack mass (kg) and its partials w.r.t. ``self._mass_in``."""
        pr, eta = inputs["rated_power"], inputs["design_efficiency"]
        e, p = inputs["specific_energy"], inputs["specific_power"]
        ereq, dlt = inputs["energy_required"], inputs["mass_smoothing"]
        a = ereq / e
        b = eta * pr / p
        s = np.sqrt((a - b) ** 2 + dlt**2)
        m = 0.5 * (a + b + s - dlt)
        dm_da = 0.5 * (1.0 + (a - b) / s)
        dm_db = 0.5 * (1.0 - (a - b) / s)
        dm = {
            "rated_power": dm_db * eta / p,
            "design_efficiency": dm_db * pr / p,
            "specific_energy": -dm_da * ereq / e**2,
            "specific_power": -dm_db * b / p,
            "energy_required": dm_da / e,
            "mass_smoothing": 0.5 * (dlt / s - 1.0),
        }
        return m, dm

    def _check(self, inputs):
        check_efficiency(self, "design_efficiency", inputs["design_efficiency"], strict_below_one=True)
        check_current_fraction(self, inputs["current_fraction"])
        check_nonnegative(self, "rated_power", inputs["rated_power"], "kW")
        check_nonnegative(self, "energy_required", inputs["energy_required"], "kW*h")
        for name in ("open_circuit_voltage", "specific_energy", "specific_power", "mass_smoothing"):
            check_positive(self, name, inputs[name])
        u = np.real(inputs["current_fraction"])
        u_star = 0.5 / (1.0 - np.real(inputs["design_efficiency"][0]))
        if np.any(u > u_star):
            pr = np.real(inputs["rated_power"][0])
            k = u.argmax()
            demand = u[k] * pr * (1.0 - u[k] * (1.0 - np.real(inputs["design_efficiency"][0])))
            raise om.AnalysisError(
                f"{who(self)}: voltage collapse: the current asked for ({u[k]:.3g} x rated) is beyond the "
                f"battery's maximum-power point; terminal power would be {demand:.4g} kW on the unstable "
                f"branch, the battery's maximum is V0^2/(4R) = {pr * u_star / 2.0:.4g} kW"
            )

    def compute(self, inputs, outputs):
        if self._memo_restore(inputs, outputs):
            return
        self._check(inputs)
        u = inputs["current_fraction"]
        pr, v0, eta = inputs["rated_power"], inputs["open_circuit_voltage"], inputs["design_efficiency"]
        chem = u * pr
        q = u * u * (1.0 - eta) * pr
        outputs["chemical_power"] = chem
        outputs["heat_loss"] = q
        outputs["terminal_power"] = chem - q
        outputs["terminal_voltage"] = v0 * (1.0 - u * (1.0 - eta))
        outputs["current"] = chem / (v0 * KW_PER_W)
        outputs["efficiency"] = 1.0 - u * (1.0 - eta)
        outputs["sizing_margin"] = 1.0 - u
        outputs["max_power"] = pr / (4.0 * (1.0 - eta))
        m, _ = self._mass_kg(inputs)
        cap = m * inputs["specific_energy"]
        outputs["energy_capacity"] = cap
        outputs["mass"] = m * LBM_PER_KG
        outputs["c_rate"] = safe_ratio(chem, cap, self.options["rating_floor"])[0]
        self._memo_save(inputs, outputs)

    def compute_partials(self, inputs, J):
        u = inputs["current_fraction"]
        pr, v0, eta = inputs["rated_power"], inputs["open_circuit_voltage"], inputs["design_efficiency"]
        J["chemical_power", "current_fraction"] = pr * np.ones_like(u)
        J["chemical_power", "rated_power"] = u
        J["heat_loss", "current_fraction"] = 2.0 * u * (1.0 - eta) * pr
        J["heat_loss", "rated_power"] = u * u * (1.0 - eta)
        J["heat_loss", "design_efficiency"] = -u * u * pr
        J["terminal_power", "current_fraction"] = pr - 2.0 * u * (1.0 - eta) * pr
        J["terminal_power", "rated_power"] = u - u * u * (1.0 - eta)
        J["terminal_power", "design_efficiency"] = u * u * pr
        J["terminal_voltage", "current_fraction"] = -v0 * (1.0 - eta) * np.ones_like(u)
        J["terminal_voltage", "open_circuit_voltage"] = 1.0 - u * (1.0 - eta)
        J["terminal_voltage", "design_efficiency"] = v0 * u
        J["current", "current_fraction"] = pr / (v0 * KW_PER_W) * np.ones_like(u)
        J["current", "rated_power"] = u / (v0 * KW_PER_W)
        J["current", "open_circuit_voltage"] = -u * pr / (v0**2 * KW_PER_W)
        J["efficiency", "current_fraction"] = -(1.0 - eta) * np.ones_like(u)
        J["efficiency", "design_efficiency"] = u
        J["max_power", "rated_power"] = 1.0 / (4.0 * (1.0 - eta))
        J["max_power", "design_efficiency"] = pr / (4.0 * (1.0 - eta) ** 2)

        m, dm = self._mass_kg(inputs)
        e = inputs["specific_energy"]
        cap = m * e
        chem = u * pr
        _, dc_dchem, dc_dcap = safe_ratio(chem, cap, self.options["rating_floor"])
        J["c_rate", "current_fraction"] = dc_dchem * pr
        for name in self._mass_in:
            dcap = dm[name] * e + (m if name == "specific_energy" else 0.0)
            J["mass", name] = dm[name] * LBM_PER_KG
            J["energy_capacity", name] = dcap
            J["c_rate", name] = dc_dcap * dcap + (dc_dchem * u if name == "rated_power" else 0.0)
