"""The Python API under its documented name: ``from quadrotor_eap.model import QuadrotorModel``.

The implementation lives in the application layer: :mod:`quadrotor_eap.app.runner` (running
designs), :mod:`quadrotor_eap.app.result` (the result record), :mod:`quadrotor_eap.app.checks`
(solution checks, feasibility) and :mod:`quadrotor_eap.inputs` (the bounds of every input).
"""

from .app.checks import INFEASIBLE_MARKERS, check_solution, classify, solution_flags, temperature_violations
from .app.result import RESULT_KEYS, DesignResult
from .app.runner import DesignRunner, QuadrotorModel, resolve_architecture
from .inputs import MODEL_INPUTS, POWER_SCALE_RANGE, check_input

__all__ = [
    "QuadrotorModel",
    "DesignRunner",
    "DesignResult",
    "resolve_architecture",
    "RESULT_KEYS",
    "check_solution",
    "solution_flags",
    "classify",
    "INFEASIBLE_MARKERS",
    "check_input",
    "MODEL_INPUTS",
    "POWER_SCALE_RANGE",
    "temperature_violations",
]
