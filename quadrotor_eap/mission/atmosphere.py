"""Ambient state of a fixed mission node, as a small dataclass.

The mission nodes are fixed flight conditions, so the profile evaluates their air properties once
from the configuration. The physics is the one ISA + dT model of :mod:`quadrotor_eap.atmosphere`
(the same code the :class:`~quadrotor_eap.atmosphere.Atmosphere` component runs).
"""

from __future__ import annotations

from dataclasses import dataclass

from quadrotor_eap.atmosphere import ALT_MAX_FT, ALT_MIN_FT
from quadrotor_eap.atmosphere import isa as _isa

__all__ = ["AirState", "isa"]


@dataclass(frozen=True)
class AirState:
    """Ambient static conditions (paper units)."""

    altitude_ft: float
    temperature_degR: float
    pressure_psi: float
    density_slug_ft3: float


def isa(altitude_ft: float, delta_isa_degR: float = 0.0) -> AirState:
    """Ambient state at ``altitude_ft`` (geopotential, MSL) on an ISA + ``delta_isa_degR`` day.

    Raises ``ValueError`` outside the troposphere model range or when the offset makes the absolute
    temperature non-positive."""
    alt = float(altitude_ft)
    if not ALT_MIN_FT <= alt <= ALT_MAX_FT:
        raise ValueError(
            f"isa: altitude {alt:g} ft is outside the troposphere model ({ALT_MIN_FT:,.0f} to {ALT_MAX_FT:,.0f} ft)"
        )
    T, P, rho, _ = _isa(alt, float(delta_isa_degR))
    if not T > 0.0:
        raise ValueError(f"isa: ISA offset {delta_isa_degR:g} degR gives a non-positive temperature")
    return AirState(altitude_ft=alt, temperature_degR=float(T), pressure_psi=float(P), density_slug_ft3=float(rho))
