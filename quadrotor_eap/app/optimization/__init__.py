"""Optimizer-driven sizing of the integrated model with exact (analytic) total derivatives:
``components`` (the sizing model), ``problems`` (building and running the two problems),
``reporting`` (history, plot, summary)."""

from .components import (
    DRIVEN,
    LOOPS,
    ColdRestartRunOnce,
    DrivenQuadrotorSystem,
    HybridizationMap,
    MissionTemperatureMargins,
    SizingModel,
    TMSWeightCost,
    baseline_design,
)
from .problems import (
    ALL_ELECTRIC_H,
    DESIGN_VARS,
    H_VAR,
    MARGINS,
    MAX_RANGE_START_H,
    PROBLEMS,
    TMS_DESIGN_VARS,
    build_problem,
    rule_range,
    run_optimization,
)
from .reporting import history_of, plot_history, summary

__all__ = [
    "DRIVEN",
    "LOOPS",
    "ColdRestartRunOnce",
    "DrivenQuadrotorSystem",
    "HybridizationMap",
    "MissionTemperatureMargins",
    "SizingModel",
    "TMSWeightCost",
    "baseline_design",
    "ALL_ELECTRIC_H",
    "DESIGN_VARS",
    "H_VAR",
    "MARGINS",
    "MAX_RANGE_START_H",
    "PROBLEMS",
    "TMS_DESIGN_VARS",
    "build_problem",
    "rule_range",
    "run_optimization",
    "history_of",
    "plot_history",
    "summary",
]
