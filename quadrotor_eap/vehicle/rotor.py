"""Rotor power: momentum theory, energy approach (Gessow & Myers [12]), with an efficiency factor.

The paper (Sec. III.A): "Power demand ... is estimated based on a momentum theory model of the rotors
that follows an energy approach to calculate power from a demanded thrust and incoming air velocity.
This rotor model utilizes an efficiency factor that is tuned to meet thrust and power levels of the
[NDARC] model". The powertrain is then run to the NDARC (Table 2) powers; this rotor model is the
consistency / calibration element and the only calibration the paper allows.

Per rotor, with thrust T, disk area A, air density rho, edgewise (horizontal) airspeed V and climb
rate Vz (axial, positive up), the Glauert / momentum-theory induced velocity v solves

    v * sqrt(V**2 + (Vz + v)**2) = v_h**2,     v_h**2 = T / (2 rho A)

(hover: v = v_h; axial climb: the classical climb relation; fast edgewise flight: v -> v_h**2 / V).
The energy approach sums induced and climb power, P_ideal = T (v + Vz), and the shaft power is

    P_shaft = power_scale * n_rotors * T (v + Vz) / efficiency

where ``efficiency`` is figure-of-merit-like: in hover it is the figure of merit; in forward flight
it also absorbs profile and parasite power, which momentum theory does not model, so it is much
smaller. One factor per Table 2 point type (hover, climb, cruise) is therefore needed to reproduce
all three NDARC powers (see :class:`~quadrotor_eap.vehicle.rotor_calibration.RotorCalibration`).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

from quadrotor_eap.config import Config

__all__ = ["RotorPower", "rotor_disk_area", "induced_velocity"]


def rotor_disk_area(cfg: Config) -> float:
    """Disk area of one rotor, ft**2, from ``rotor.radius``."""
    return float(np.pi * cfg.value("rotor.radius", "ft") ** 2)


def induced_velocity(q, vx, vz, tol=1e-14, maxiter=60):
    """Solve v * sqrt(vx**2 + (vz + v)**2) = q for v > 0 (vectorized, complex-step safe).

    Newton from v = sqrt(q) (the hover value, an upper bound of the root for vz >= 0): the
    residual is increasing and convex in v, so the iterates decrease monotonically to the root."""
    v = np.sqrt(q)
    for _ in range(maxiter):
        s = np.sqrt(vx**2 + (vz + v) ** 2)
        r = v * s - q
        drdv = s + v * (vz + v) / s
        dv = r / drdv
        v = v - dv
        if np.all(np.abs(dv) <= tol * np.abs(v)):
            return v
    return None


class RotorPower(om.ExplicitComponent):
    """Shaft power of the rotors from momentum theory (energy approach) and an efficiency factor.

    Paper Sec. III.A (no equation number); Gessow & Myers [12].

    Inputs
    ------
    thrust : float (num_nodes,)  [lbf]          thrust per rotor
    airspeed : float (num_nodes,)  [kn]         edgewise (horizontal) airspeed
    climb_rate : float (num_nodes,)  [ft/min]   rate of climb (axial inflow, positive up)
    rho : float (num_nodes,)  [slug/ft**3]      ambient density
    efficiency : float (num_nodes,)  [-]        figure-of-merit-like factor, ideal / actual power
    disk_area : float  [ft**2]                  disk area of one rotor
    power_scale : float  [-]                    multiplies the shaft power (sensitivity study)

    Outputs
    -------
    induced_velocity : float (num_nodes,)  [ft/s]   momentum-theory induced velocity
    ideal_power : float (num_nodes,)  [hp]          n_rotors * T (v + Vz), induced + climb
    shaft_power : float (num_nodes,)  [hp]          power_scale * ideal_power / efficiency

    Options
    -------
    num_nodes : int     operating points
    n_rotors : int      rotors (config ``power.n_rotors``)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("n_rotors", default=4, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("thrust", val=1500.0 * np.ones(nn), units="lbf")
        self.add_input("airspeed", val=np.zeros(nn), units="kn")
        self.add_input("climb_rate", val=np.zeros(nn), units="ft/min")
        self.add_input("rho", val=0.002 * np.ones(nn), units="slug/ft**3")
        self.add_input("efficiency", val=0.7 * np.ones(nn))
        self.add_input("disk_area", val=540.0, units="ft**2")
        self.add_input("power_scale", val=1.0)
        self.add_output("induced_velocity", val=25.0 * np.ones(nn), units="ft/s")
        self.add_output("ideal_power", val=300.0 * np.ones(nn), units="hp")
        self.add_output("shaft_power", val=400.0 * np.ones(nn), units="hp")

        self._kv = convert_units(1.0, "kn", "ft/s")
        self._kvz = convert_units(1.0, "ft/min", "ft/s")
        self._kp = convert_units(1.0, "ft*lbf/s", "hp")
        # rho in slug/ft**3, T in lbf, A in ft**2 -> v in ft/s (slug = lbf*s**2/ft): consistent

        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        for out in ("induced_velocity", "ideal_power", "shaft_power"):
            self.declare_partials(out, ["thrust", "airspeed", "climb_rate", "rho"], rows=ar, cols=ar)
            self.declare_partials(out, "disk_area", rows=ar, cols=z)
        self.declare_partials("shaft_power", "efficiency", rows=ar, cols=ar)
        self.declare_partials("shaft_power", "power_scale", rows=ar, cols=z)

    def _check(self, inputs):
        name = self.pathname or "RotorPower"
        for key in ("thrust", "rho", "efficiency", "disk_area"):
            if np.any(np.real(inputs[key]) <= 0.0):
                raise om.AnalysisError(f"{name}: input {key!r} must be > 0 (got {np.real(inputs[key])})")

    def _solve(self, inputs):
        self._check(inputs)
        T = inputs["thrust"]
        A = inputs["disk_area"]
        rho = inputs["rho"]
        vx = inputs["airspeed"] * self._kv
        vz = inputs["climb_rate"] * self._kvz
        q = T / (2.0 * rho * A)
        v = induced_velocity(q, vx, vz)
        name = self.pathname or "RotorPower"
        if v is None:
            raise om.AnalysisError(f"{name}: induced velocity iteration did not converge")
        if np.any(np.real(vz + v) <= 0.0):
            raise om.AnalysisError(
                f"{name}: descent rate too large for momentum theory (vortex ring): "
                f"climb_rate {np.real(inputs['climb_rate'])} ft/min"
            )
        return T, A, rho, vx, vz, q, v

    def compute(self, inputs, outputs):
        T, A, rho, vx, vz, q, v = self._solve(inputs)
        n = self.options["n_rotors"]
        ideal = n * T * (v + vz) * self._kp
        outputs["induced_velocity"] = v
        outputs["ideal_power"] = ideal
        outputs["shaft_power"] = inputs["power_scale"] * ideal / inputs["efficiency"]

    def compute_partials(self, inputs, J):
        T, A, rho, vx, vz, q, v = self._solve(inputs)
        n = self.options["n_rotors"]
        k, eta = inputs["power_scale"], inputs["efficiency"]
        s = np.sqrt(vx**2 + (vz + v) ** 2)
        drdv = s + v * (vz + v) / s
        # implicit function theorem on r = v s - q
        dv_dq = 1.0 / drdv
        dv_dvx = -(v * vx / s) / drdv
        dv_dvz = -(v * (vz + v) / s) / drdv
        dv = {
            "thrust": dv_dq * q / T,
            "rho": -dv_dq * q / rho,
            "disk_area": -dv_dq * q / A,
            "airspeed": dv_dvx * self._kv,
            "climb_rate": dv_dvz * self._kvz,
        }
        c = n * self._kp
        dP = {
            "thrust": c * ((v + vz) + T * dv["thrust"]),
            "rho": c * T * dv["rho"],
            "disk_area": c * T * dv["disk_area"],
            "airspeed": c * T * dv["airspeed"],
            "climb_rate": c * T * (dv["climb_rate"] + self._kvz),
        }
        for key in dv:
            J["induced_velocity", key] = dv[key]
            J["ideal_power", key] = dP[key]
            J["shaft_power", key] = k * dP[key] / eta
        ideal = c * T * (v + vz)
        J["shaft_power", "efficiency"] = -k * ideal / eta**2
        J["shaft_power", "power_scale"] = ideal / eta
