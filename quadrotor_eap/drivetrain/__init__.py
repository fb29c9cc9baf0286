"""Drive shaft and gearboxes: :class:`Gearbox` (one set of identical gearboxes) and
:class:`Drivetrain` (engine, motor and rotor gearboxes)."""

from .drivetrain import Drivetrain
from .gearbox import Gearbox

__all__ = ["Drivetrain", "Gearbox"]
