"""Shared set-up of the engine groups: defaults and initial guesses (the configuration's values are
validated once, by :class:`~quadrotor_eap.config.Config`: kinds and bounds of every engine field)."""
from __future__ import annotations

import numpy as np

from ..config import Config
from ..properties import gas

# (promoted input name, config path) pairs shared by design and off design
COMMON_INPUTS = (
    ("ram_recovery", "engine.ram_recovery"),
    ("combustor_efficiency", "engine.combustor_efficiency"),
    ("combustor_pressure_loss", "engine.combustor_pressure_loss"),
    ("fuel_lhv", "engine.fuel_lhv"),
    ("mechanical_efficiency", "engine.mechanical_efficiency"),
    ("exhaust_pressure_ratio", "engine.exhaust_pressure_ratio"),
)


def set_defaults(group, cfg: Config, pairs, nn: int) -> None:
    """``set_input_defaults`` for each (promoted name, config path) pair, as an nn-vector."""
    for name, path in pairs:
        group.set_input_defaults(name, val=cfg.value(path) * np.ones(nn), units=cfg.units(path))


def guess_far(T_amb, PR, eff_c, T4, eff_b, lhv):
    """Fuel-air ratio estimate from the inputs (compressor exit from an isentropic estimate,
    burner energy balance with air properties); used only as a Newton starting point."""
    T_amb = np.real(np.asarray(T_amb, dtype=complex)).astype(float)
    phis = gas.phi(T_amb, 0.0) + gas.R_gas(0.0) * np.log(np.real(PR))
    Ts = gas.T_from_phi(phis, 0.0)
    h2 = gas.h(T_amb, 0.0)
    h3 = h2 + (gas.h(Ts, 0.0) - h2) / np.real(eff_c)
    h4 = gas.h(np.real(T4) + 0.0 * T_amb, 0.0)
    return np.clip((h4 - h3) / (np.real(eff_b) * np.real(lhv) - h4), 1e-3, 0.05)
