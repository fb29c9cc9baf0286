"""International Standard Atmosphere (troposphere) with a temperature offset.

Source: ICAO Doc 7488/3 (Manual of the ICAO Standard Atmosphere, 1993), identical to the U.S.
Standard Atmosphere 1976 below 32 km: sea-level 288.15 K, 101325 Pa, lapse rate 6.5 K/km to the
tropopause at 11,000 m geopotential, R = 287.05287 J/(kg K), g0 = 9.80665 m/s^2, gamma = 1.4.

A hot or cold day (ISA + dT) shifts the temperature at every altitude by dT while the pressure
stays the standard pressure at that geopotential altitude (the usual "ISA + dT" convention of
performance codes such as NPSS and NDARC); density follows from the ideal gas law.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

__all__ = ["Atmosphere", "isa"]

T0_K = 288.15
P0_PA = 101325.0
LAPSE_K_PER_M = 0.0065
R_AIR = 287.05287  # J/(kg K)
G0 = 9.80665
GAMMA = 1.4
H_TROPOPAUSE_M = 11000.0
FT = 0.3048
EXPONENT = G0 / (R_AIR * LAPSE_K_PER_M)  # 5.25588

# unit factors (exact definitions)
PA_PER_PSI = 6894.757293168361
KGM3_PER_SLUGFT3 = 515.3788183931961
K_PER_R = 5.0 / 9.0

ALT_MIN_FT = -2000.0
ALT_MAX_FT = H_TROPOPAUSE_M / FT  # 36,089 ft


def isa(alt_ft, delta_isa_R=0.0):
    """Plain-numpy ISA: returns ``(T [degR], P [psi], rho [slug/ft**3], a [ft/s])``."""
    h = np.asarray(alt_ft) * FT
    theta = 1.0 - LAPSE_K_PER_M * h / T0_K
    T_K = T0_K * theta + np.asarray(delta_isa_R) * K_PER_R
    P_pa = P0_PA * theta**EXPONENT
    rho = P_pa / (R_AIR * T_K)
    a = np.sqrt(GAMMA * R_AIR * T_K)
    return T_K / K_PER_R, P_pa / PA_PER_PSI, rho / KGM3_PER_SLUGFT3, a / FT


class Atmosphere(om.ExplicitComponent):
    """ISA + dT static conditions, vectorized over mission nodes.

    Options
    -------
    num_nodes : int
        Number of analysis points.

    Inputs
    ------
    alt : float (num_nodes,)
        Geopotential altitude (ft), valid -2,000 to 36,089 ft (troposphere).
    delta_isa : float (num_nodes,)
        Temperature offset from ISA (degR, a temperature difference).

    Outputs
    -------
    T : static temperature (degR)
    P : static pressure (psi)
    rho : density (slug/ft**3)
    a : speed of sound (ft/s)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("alt", val=np.full(nn, 10000.0), units="ft")
        self.add_input("delta_isa", val=np.zeros(nn), units="degR")
        self.add_output("T", val=np.full(nn, 518.67), units="degR")
        self.add_output("P", val=np.full(nn, 14.696), units="psi")
        self.add_output("rho", val=np.full(nn, 0.0023769), units="slug/ft**3")
        self.add_output("a", val=np.full(nn, 1116.45), units="ft/s")
        ar = np.arange(nn)
        self.declare_partials(["T", "rho", "a"], ["alt", "delta_isa"], rows=ar, cols=ar)
        self.declare_partials("P", "alt", rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        alt = inputs["alt"]
        if not np.iscomplexobj(alt):
            bad = (alt < ALT_MIN_FT) | (alt > ALT_MAX_FT) | ~np.isfinite(alt)
            if np.any(bad):
                raise om.AnalysisError(
                    f"{self.pathname or 'Atmosphere'}: altitude {alt[bad][0]:g} ft outside the "
                    f"troposphere model range [{ALT_MIN_FT:g}, {ALT_MAX_FT:.0f}] ft"
                )
            T_K = T0_K * (1.0 - LAPSE_K_PER_M * alt * FT / T0_K) + inputs["delta_isa"] * K_PER_R
            if np.any(T_K <= 0.0):
                raise om.AnalysisError(f"{self.pathname or 'Atmosphere'}: delta_isa gives a non-positive temperature")
        T, P, rho, a = isa(alt, inputs["delta_isa"])
        outputs["T"] = T
        outputs["P"] = P
        outputs["rho"] = rho
        outputs["a"] = a

    def compute_partials(self, inputs, J):
        alt = inputs["alt"]
        dT = inputs["delta_isa"]
        h = alt * FT
        theta = 1.0 - LAPSE_K_PER_M * h / T0_K
        T_K = T0_K * theta + dT * K_PER_R
        P_pa = P0_PA * theta**EXPONENT
        dtheta_dalt = -LAPSE_K_PER_M * FT / T0_K
        dTK_dalt = T0_K * dtheta_dalt
        dTK_ddT = K_PER_R
        dP_dalt = P0_PA * EXPONENT * theta ** (EXPONENT - 1.0) * dtheta_dalt
        J["T", "alt"] = dTK_dalt / K_PER_R
        J["T", "delta_isa"] = 1.0
        J["P", "alt"] = dP_dalt / PA_PER_PSI
        # rho = P / (R T)
        drho_dalt = dP_dalt / (R_AIR * T_K) - P_pa / (R_AIR * T_K**2) * dTK_dalt
        drho_ddT = -P_pa / (R_AIR * T_K**2) * dTK_ddT
        J["rho", "alt"] = drho_dalt / KGM3_PER_SLUGFT3
        J["rho", "delta_isa"] = drho_ddT / KGM3_PER_SLUGFT3
        # a = sqrt(gamma R T)
        da_dTK = 0.5 * np.sqrt(GAMMA * R_AIR / T_K)
        J["a", "alt"] = da_dTK * dTK_dalt / FT
        J["a", "delta_isa"] = da_dTK * dTK_ddT / FT
