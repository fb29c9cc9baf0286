"""Calibration of the rotor efficiency factors to the NDARC powers (the paper's only calibration)."""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

from quadrotor_eap.config import Config
from quadrotor_eap.mission.atmosphere import isa
from quadrotor_eap.vehicle.rotor import RotorPower, induced_velocity, rotor_disk_area

__all__ = ["RotorCalibration", "CALIBRATION_POINTS", "calibration_conditions"]

CALIBRATION_POINTS = ("hover", "climb", "cruise")


def calibration_conditions(cfg: Config) -> dict[str, np.ndarray]:
    """Flight conditions and targets of the three calibration points (hover, climb, cruise), at
    ISA + ``mission.delta_isa`` (27 degF):

    * hover: Table 3 hover thrust, Table 2 hover power, at ``mission.hover_altitude`` (6,025 ft), 0 kt;
    * climb: Table 3 climb thrust, Table 2 climb power, 111.4 kt and 900 ft/min at the design point
      altitude ``design.altitude`` (top of climb, 10,000 ft: where the 607 hp design power is sized);
    * cruise: ``power.cruise_thrust`` (assumption: = hover thrust), Table 2 cruise power, 92.2 kt at
      ``mission.cruise_altitude``.

    Returns arrays (length 3) ``thrust`` (lbf), ``airspeed`` (kn), ``climb_rate`` (ft/min), ``rho``
    (slug/ft**3), ``altitude`` (ft) and ``target_power`` (hp)."""
    m = cfg.mission
    alt = np.array([m.hover_altitude, cfg.design.altitude, m.cruise_altitude])
    rho = np.array([isa(a, m.delta_isa).density_slug_ft3 for a in alt])
    return dict(
        thrust=np.array(
            [
                cfg.value("power.hover_thrust", "lbf"),
                cfg.value("power.climb_thrust", "lbf"),
                cfg.value("power.cruise_thrust", "lbf"),
            ]
        ),
        airspeed=np.array(
            [
                cfg.value("power.hover_speed", "kn"),
                cfg.value("power.climb_speed", "kn"),
                cfg.value("power.cruise_speed", "kn"),
            ]
        ),
        climb_rate=np.array([0.0, cfg.value("mission.climb_rate", "ft/min"), 0.0]),
        rho=rho,
        altitude=alt,
        target_power=np.array(
            [
                cfg.value("power.hover_power", "hp"),
                cfg.value("power.climb_power", "hp"),
                cfg.value("power.cruise_power", "hp"),
            ]
        ),
    )


class RotorCalibration(om.Group):
    """Finds the efficiency factor of each Table 2 point type so that the Table 3 thrusts give the
    Table 2 powers (the paper's one calibration: "tuned to meet thrust and power levels" of NDARC).

    A :class:`RotorPower` at the three calibration points (:func:`calibration_conditions`), with
    power_scale = 1, and a vector ``BalanceComp`` on ``efficiency`` (lhs: shaft power, rhs: target
    power). One factor per point type is required: with R = 13.1 ft the hover factor (a figure of
    merit) is 0.660, while the climb and cruise factors (which absorb profile and parasite power)
    are 0.368 and 0.171; a single factor cannot give all three powers. The calibration is run at
    power_scale = 1 (the NDARC baseline); the sensitivity study scales the demands, not the rotor.

    Inputs (promoted; defaults from the config)
    -------------------------------------------
    thrust, airspeed, climb_rate, rho : (3,)  [lbf, kn, ft/min, slug/ft**3]  calibration conditions
    disk_area : [ft**2]
    target_power : (3,)  [hp]     Table 2 hover, climb, cruise powers

    Outputs
    -------
    efficiency : (3,)  [-]        calibrated factors (hover, climb, cruise)
    shaft_power : (3,)  [hp]      equals target_power at convergence
    ideal_power, induced_velocity : (3,)  [hp, ft/s]

    Options
    -------
    config : Config
    """

    def initialize(self):
        self.options.declare("config", default=None, types=(Config, type(None)))

    def setup(self):
        cfg = self.options["config"] or Config()
        c = calibration_conditions(cfg)
        n = len(CALIBRATION_POINTS)
        self.add_subsystem(
            "rotor",
            RotorPower(num_nodes=n, n_rotors=int(round(cfg.power.n_rotors))),
            promotes_inputs=["thrust", "airspeed", "climb_rate", "rho", "disk_area", "efficiency"],
            promotes_outputs=["shaft_power", "ideal_power", "induced_velocity"],
        )
        bal = om.BalanceComp()
        bal.add_balance(
            "efficiency",
            val=0.5 * np.ones(n),
            lower=1e-3,
            upper=1.0,
            lhs_name="shaft_power",
            rhs_name="target_power",
            rhs_val=c["target_power"],
            units=None,
            eq_units="hp",
            normalize=True,
        )
        self.add_subsystem(
            "balance", bal, promotes_inputs=["shaft_power", "target_power"], promotes_outputs=["efficiency"]
        )
        self.set_input_defaults("thrust", c["thrust"], units="lbf")
        self.set_input_defaults("airspeed", c["airspeed"], units="kn")
        self.set_input_defaults("climb_rate", c["climb_rate"], units="ft/min")
        self.set_input_defaults("rho", c["rho"], units="slug/ft**3")
        self.set_input_defaults("disk_area", rotor_disk_area(cfg), units="ft**2")
        self.set_input_defaults("target_power", c["target_power"], units="hp")
        self._n_rotors = int(round(cfg.power.n_rotors))
        self.nonlinear_solver = om.NewtonSolver(
            solve_subsystems=False, maxiter=20, iprint=-1, atol=1e-12, rtol=1e-14, err_on_non_converge=True
        )
        self.nonlinear_solver.linesearch = om.BoundsEnforceLS()
        self.linear_solver = om.DirectSolver()

    def guess_nonlinear(self, inputs, outputs, residuals):
        """Initial efficiencies from the current inputs: ideal power / target power (the exact root,
        since shaft power is ideal power / efficiency; Newton then only confirms it)."""
        kv, kvz = convert_units(1.0, "kn", "ft/s"), convert_units(1.0, "ft/min", "ft/s")
        T, rho, A = inputs["thrust"], inputs["rho"], inputs["disk_area"]
        vz = inputs["climb_rate"] * kvz
        if np.any(np.real(T) <= 0.0) or np.any(np.real(rho) <= 0.0) or np.real(A) <= 0.0:
            return  # RotorPower raises the explanatory error
        v = induced_velocity(T / (2.0 * rho * A), inputs["airspeed"] * kv, vz)
        if v is None:
            return
        ideal = self._n_rotors * T * (v + vz) * convert_units(1.0, "ft*lbf/s", "hp")
        target = inputs["target_power"]
        if np.all(np.real(ideal) > 0.0) and np.all(np.real(target) > 0.0):
            outputs["efficiency"] = np.clip(np.real(ideal / target), 1e-3, 1.0)
