"""The two optimization problems of the sizing model (SLSQP with exact totals): building the
Problem and running it (see :mod:`quadrotor_eap.app.optimization.components` for the model)."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import numpy as np
import openmdao.api as om

from ...config import Config
from ...mission.profile import build_profile
from ..result import jsonable
from .components import SizingModel, baseline_design
from .reporting import history_of, plot_history, summary

__all__ = [
    "build_problem",
    "run_optimization",
    "rule_range",
    "DESIGN_VARS",
    "TMS_DESIGN_VARS",
    "H_VAR",
    "MARGINS",
    "PROBLEMS",
    "ALL_ELECTRIC_H",
    "MAX_RANGE_START_H",
]

#: the names of the legacy (h-only) problems, ``optimize --legacy --problem NAME``
PROBLEMS = ("max-range", "min-tms-weight")
# ---- optimization problems ------------------------------------------------------------------------

#: (name, lower, upper, units, ref0, ref): bounds and driver scaling of the design variables
TMS_DESIGN_VARS = (
    ("exhaust_delta_t_motor", 10.0, 80.0, "degR", 0.0, 30.0),
    ("exhaust_delta_t_battery", 10.0, 80.0, "degR", 0.0, 30.0),
    ("fan_pressure_ratio_motor", 1.002, 1.1, None, 1.0, 1.1),
    ("fan_pressure_ratio_battery", 1.002, 1.1, None, 1.0, 1.1),
    ("T_pump_in_motor_design", 85.0, 130.0, "degF", 75.0, 140.0),
    ("T_pump_in_battery_design", 85.0, 130.0, "degF", 75.0, 140.0),
)
H_VAR = ("h", 0.05, 0.95, None, 0.0, 1.0)
DESIGN_VARS = (H_VAR,) + TMS_DESIGN_VARS
#: every temperature-margin output of MissionTemperatureMargins (degR, >= 0 at every node)
MARGINS = (
    "margin_driver",
    "margin_motor",
    "margin_battery",
    "margin_coolant_driver",
    "margin_coolant_motor",
    "margin_coolant_battery",
)
#: h of the fixed configuration of the min-tms-weight problem (all-electric) and the start of max-range
ALL_ELECTRIC_H = 1.0
MAX_RANGE_START_H = 0.5


def rule_range(cfg: Config | None = None, h: float = ALL_ELECTRIC_H) -> float:
    """Range (nmi) at hybridization h with the paper's TMS rules (the fixed range of min-tms-weight)."""
    p = om.Problem(SizingModel(config=cfg or Config(), h=float(h)), reports=False)
    p.setup()
    p.run_model()
    return float(_val(p, "range.range", "nmi")[0])


def build_problem(
    problem: str = "max-range",
    cfg: Config | None = None,
    h: float | None = None,
    maxiter: int = 100,
    tol: float = 1e-9,
    recorder: str | None = None,
    range_min: float | None = None,
) -> om.Problem:
    """A set-up Problem with the ScipyOptimizeDriver (SLSQP) of one of :data:`PROBLEMS`.

    ``max-range``: maximize ``range.range`` over h and the TMS choices. ``min-tms-weight``: h fixed
    (default 1, all-electric); minimize ``tms_cost.total`` over the TMS choices with ``range.range``
    >= ``range_min`` (nmi; default :func:`rule_range` at that h, the range at the paper's rules).
    Every temperature margin >= 0 at every node in both.
    """
    if problem not in PROBLEMS:
        raise ValueError(f"run_optimization: problem must be one of {PROBLEMS}, got {problem!r}")
    cfg = cfg or Config()
    if h is None:
        h = MAX_RANGE_START_H if problem == "max-range" else ALL_ELECTRIC_H
    p = om.Problem(SizingModel(config=cfg, h=float(h)), reports=False)
    p.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", maxiter=maxiter, tol=tol, disp=False)
    dvs = DESIGN_VARS if problem == "max-range" else TMS_DESIGN_VARS
    for name, lo, hi, units, ref0, ref in dvs:
        p.model.add_design_var(name, lower=lo, upper=hi, units=units, ref0=ref0, ref=ref)
    for m in MARGINS:
        p.model.add_constraint(f"margins.{m}", lower=0.0, units="degR", ref=10.0)
    p.model.add_constraint("storage.cruise_time", lower=0.0, units="min", ref=10.0)
    if problem == "max-range":
        p.model.add_objective("range.range", units="nmi", ref=-100.0)
    else:
        p.model.add_objective("tms_cost.total", units="lbm", ref=10.0)
        if range_min is None:
            range_min = rule_range(cfg, h)
        p.model.add_constraint("range.range", lower=float(range_min), units="nmi", ref=100.0)
    if recorder:
        p.driver.add_recorder(om.SqliteRecorder(recorder))
        p.driver.recording_options["includes"] = ["range.range", "tms_counted.mass", "tms_cost.total", "hardware_mass"]
    p.setup()
    return p


def _val(p, name, units=None):
    return np.atleast_1d(p.get_val(name, units=units)).astype(float)


def _snapshot(p):
    s = {
        "range_nmi": float(_val(p, "range.range", "nmi")[0]),
        "tms_mass_lbm": float(_val(p, "tms_counted.mass", "lbm")[0]),
        "tms_energy_kWh": float(_val(p, "tms_cost.energy", "kW*h")[0]),
        "tms_weight_cost_lbm": float(_val(p, "tms_cost.total", "lbm")[0]),
        "hardware_mass_lbm": float(_val(p, "hardware_mass", "lbm")[0]),
        "battery_mass_lbm": float(_val(p, "storage.battery_mass", "lbm")[0]),
        "fuel_mass_lbm": float(_val(p, "storage.fuel_mass", "lbm")[0]),
        "min_margin_degR": {m: float(_val(p, f"margins.{m}", "degR").min()) for m in MARGINS},
        "design_variables": {d[0]: float(_val(p, d[0], d[3])[0]) for d in DESIGN_VARS},
    }
    return s


def _set_rules(p, cfg, h):
    for name, (val, units) in baseline_design(cfg, h).items():
        p.set_val(name, val, units=units)


def run_optimization(
    problem: str = "max-range",
    cfg: Config | None = None,
    json_path: str | Path | None = None,
    out_dir: str | Path | None = None,
    h: float | None = None,
    maxiter: int = 100,
    verbose: bool = True,
) -> dict[str, Any]:
    """Solve one optimization problem from the paper's baseline rules and report it.

    Parameters
    ----------
    problem : "max-range" or "min-tms-weight" (see the module docstring)
    cfg : Config (default: the paper's)
    json_path : write the result dict as JSON there
    out_dir : write the convergence-history plot ``optimize-<problem>.png`` (and the recorder file) there
    h : start hybridization (max-range, default 0.5) or the fixed one (min-tms-weight, default 1)

    Returns a dict: ``success``, ``message``, ``problem``, ``objective`` {name, units, before, after},
    ``design_variables`` {name: {before, after, units, lower, upper, at_bound}}, ``active_constraints``,
    ``iterations`` (SLSQP major iterations), ``model_evaluations``, ``gradient_evaluations``,
    ``baseline`` / ``optimum`` snapshots, ``rule_at_optimum_h`` (the paper's TMS rules at the optimum
    h, to isolate the TMS gain), ``gain``, ``history``, ``plot``, ``runtime_s``.
    """
    if problem not in PROBLEMS:
        raise ValueError(f"run_optimization: problem must be one of {PROBLEMS}, got {problem!r}")
    cfg = cfg or Config()
    out_dir = Path(out_dir) if out_dir is not None else None
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        rec = str(out_dir / f"optimize-{problem}.sql")
    else:
        import tempfile

        tmp_dir = tempfile.mkdtemp(prefix="qe_opt_")  # removed below, once the history is read
        rec = str(Path(tmp_dir) / "history.sql")
    p = build_problem(problem, cfg, h=h, maxiter=maxiter, recorder=rec)
    dvs = DESIGN_VARS if problem == "max-range" else TMS_DESIGN_VARS
    h0 = float(_val(p, "h")[0])
    t0 = time.perf_counter()
    p.run_model()
    base = _snapshot(p)
    obj_name, obj_units, obj_key = (
        ("range.range", "nmi", "range_nmi")
        if problem == "max-range"
        else ("tms_cost.total", "lbm", "tms_weight_cost_lbm")
    )
    dres = p.run_driver()
    sres = getattr(p.driver, "_scipy_optimize_result", None)  # scipy's OptimizeResult (nit, message)
    success = bool(dres.success) and (sres is None or bool(sres.success))
    opt = _snapshot(p)
    # design variables and their bounds
    dv_out = {}
    for name, lo, hi, units, _r0, _r in dvs:
        v = opt["design_variables"][name]
        tol = 1e-6 * (hi - lo)
        dv_out[name] = {
            "before": base["design_variables"][name],
            "after": v,
            "units": units or "-",
            "lower": lo,
            "upper": hi,
            "at_bound": "lower" if v <= lo + tol else ("upper" if v >= hi - tol else None),
        }
    active = []
    names = build_profile(cfg).node_names
    for m in MARGINS:
        vals = _val(p, f"margins.{m}", "degR")
        for i, v in enumerate(vals):
            if v < 1e-3:
                active.append(
                    {
                        "constraint": f"margins.{m}",
                        "node": names[i],
                        "value": float(v),
                        "units": "degR",
                        "bound": "lower 0",
                    }
                )
    if problem == "min-tms-weight":
        r = opt["range_nmi"]
        if r < base["range_nmi"] + 1e-4 * max(1.0, base["range_nmi"]):  # the start is the rule design
            active.append(
                {
                    "constraint": "range.range",
                    "node": None,
                    "value": r,
                    "units": "nmi",
                    "bound": f"lower {base['range_nmi']:.6g}",
                }
            )
    for name, d in dv_out.items():
        if d["at_bound"]:
            active.append(
                {
                    "constraint": name,
                    "node": None,
                    "value": d["after"],
                    "units": d["units"],
                    "bound": f"{d['at_bound']} {d[d['at_bound']]:g}",
                }
            )
    # the paper's TMS rules at the optimum h (isolates the TMS-design gain from the h move)
    h_opt = opt["design_variables"]["h"]
    x_opt = {name: float(_val(p, name, units)[0]) for name, _lo, _hi, units, _a, _b in DESIGN_VARS}
    _set_rules(p, cfg, h_opt)
    p.run_model()
    rule = _snapshot(p)
    for name, _lo, _hi, units, _a, _b in DESIGN_VARS:  # leave the problem at the optimum
        p.set_val(name, x_opt[name], units=units)
    p.run_model()
    runtime = time.perf_counter() - t0
    history = history_of(rec, obj_name, obj_units)
    if out_dir is None:
        import shutil

        p.driver.cleanup()  # closes the recorder
        shutil.rmtree(tmp_dir, ignore_errors=True)
    gain = {
        "objective_vs_start": opt[obj_key] - base[obj_key],
        "range_nmi_vs_rule_at_optimum_h": opt["range_nmi"] - rule["range_nmi"],
        "tms_weight_cost_lbm_vs_rule_at_optimum_h": opt["tms_weight_cost_lbm"] - rule["tms_weight_cost_lbm"],
        "tms_mass_lbm_vs_rule_at_optimum_h": opt["tms_mass_lbm"] - rule["tms_mass_lbm"],
    }
    res = {
        "problem": problem,
        "success": success,
        "message": str(getattr(sres, "message", "")) or ("converged" if success else "failed"),
        "configuration": (
            f"h={h0:g} start, h free in [{H_VAR[1]}, {H_VAR[2]}]"
            if problem == "max-range"
            else f"fixed h={h0:g} (all-electric)"
            if h0 == 1.0
            else f"fixed h={h0:g}"
        ),
        "objective": {
            "name": obj_name,
            "units": obj_units,
            "sense": "max" if problem == "max-range" else "min",
            "before": base[obj_key],
            "after": opt[obj_key],
        },
        "design_variables": dv_out,
        "active_constraints": active,
        "iterations": int(getattr(sres, "nit", -1)),
        "model_evaluations": int(dres.model_evals),
        "gradient_evaluations": int(dres.deriv_evals),
        "cold_restarts": int(p.model.nonlinear_solver.restarts),
        "baseline": base,
        "optimum": opt,
        "rule_at_optimum_h": rule,
        "gain": gain,
        "history": history,
        "runtime_s": runtime,
        "plot": None,
    }
    if out_dir is not None:
        res["plot"] = str(plot_history(history, out_dir / f"optimize-{problem}.png", problem, obj_name, obj_units))
    if json_path is not None:
        Path(json_path).write_text(json.dumps(jsonable(res), indent=2) + "\n")
    if verbose:
        print(summary(res))
    return res
