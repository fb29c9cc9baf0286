"""Python API: build the problem once, run configurations, read results as a dataclass.

>>> from quadrotor_eap.model import QuadrotorModel
>>> m = QuadrotorModel()                      # paper baseline configuration
>>> r = m.run("all-electric")                 # or an Architecture, "h=0.3", "peaker-engine", ...
>>> r.range_nmi, r.weight_tms_lbm, r.converged

A :class:`QuadrotorModel` keeps one set-up :class:`openmdao.api.Problem` per *topology* (with or
without the cooling loops: the all-engine configuration has no electrical loads) and reuses it for
every configuration and power scale: a configuration is data written into the inputs.
"""
from __future__ import annotations

import dataclasses
import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import openmdao.api as om

from .config import Config, ConfigError
from .configurations import Architecture, by_name
from .system import QuadrotorSystem, set_architecture

os.environ.setdefault("OPENMDAO_REPORTS", "0")

__all__ = ["QuadrotorModel", "DesignResult", "resolve_architecture", "RESULT_KEYS"]


def resolve_architecture(arch: Architecture | str | float, cfg: Config | None = None) -> Architecture:
    """An Architecture from itself, a name (``by_name``) or a hybridization number."""
    if isinstance(arch, Architecture):
        return arch
    if isinstance(arch, (int, float)) and not isinstance(arch, bool):
        return by_name(f"h={arch}", cfg)
    if isinstance(arch, str):
        try:
            return by_name(arch, cfg)
        except ValueError as exc:
            raise ConfigError(str(exc)) from None
    raise ConfigError(f"configuration: expected a name, a hybridization or an Architecture, got {arch!r}")


@dataclass
class DesignResult:
    """One converged (or failed) design. Weights in lbm, range in nmi, PSFC in lbm/(hp*h)."""
    configuration: str
    hybridization: float | None
    power_scale: float
    converged: bool
    reason: str
    range_nmi: float
    weight_gearbox_lbm: float
    weight_engine_lbm: float
    weight_electrical_lbm: float
    weight_tms_lbm: float
    weight_battery_lbm: float
    weight_fuel_lbm: float
    weight_powertrain_lbm: float
    weight_hardware_lbm: float
    psfc_design_lbm_per_hp_hr: float
    c_rate_max: float
    cruise_time_min: float
    battery_capacity_kwh: float
    engine_design_power_hp: float
    electrical_design_power_hp: float
    tms_power_max_kw: float
    temperature_limits_ok: bool
    solve_time_s: float
    nodes: dict[str, dict[str, float]] = field(default_factory=dict)
    tms: dict[str, float] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)

    def to_json(self, path: str | Path | None = None) -> str:
        text = json.dumps(_jsonable(self.to_dict()), indent=2)
        if path is not None:
            Path(path).write_text(text + "\n")
        return text

    def flat(self) -> dict[str, Any]:
        """Scalar fields only (the CSV columns of the studies)."""
        return {k: v for k, v in self.to_dict().items() if not isinstance(v, dict)}

    def summary(self) -> str:
        L = [f"configuration {self.configuration}  (power scale {self.power_scale:g})  "
             f"{'converged' if self.converged else 'NOT CONVERGED: ' + self.reason}",
             f"  range (one flight)          {self.range_nmi:9.2f} nmi   cruise time {self.cruise_time_min:.1f} min",
             f"  design PSFC                 {self.psfc_design_lbm_per_hp_hr:9.3f} lbm/(hp*h)",
             f"  battery C-rate (max)        {self.c_rate_max:9.2f} 1/h   capacity {self.battery_capacity_kwh:.1f} kWh",
             "  weights (lbm)",
             f"    gearboxes                 {self.weight_gearbox_lbm:9.1f}",
             f"    engine                    {self.weight_engine_lbm:9.1f}",
             f"    electrical (no battery)   {self.weight_electrical_lbm:9.1f}",
             f"    TMS                       {self.weight_tms_lbm:9.1f}",
             f"    fuel                      {self.weight_fuel_lbm:9.1f}",
             f"    battery                   {self.weight_battery_lbm:9.1f}",
             f"    powertrain total          {self.weight_powertrain_lbm:9.1f}"]
        if self.tms:
            L.append("  TMS")
            for k, v in self.tms.items():
                L.append(f"    {k:<34s}{v:10.3f}")
        if self.nodes:
            keys = list(next(iter(self.nodes.values())).keys())
            L.append("  mission nodes    " + "".join(f"{n:>10s}" for n in self.nodes))
            for k in keys:
                L.append(f"    {k:<22s}" + "".join(f"{self.nodes[n][k]:10.2f}" for n in self.nodes))
        L.append(f"  temperature limits {'met' if self.temperature_limits_ok else 'EXCEEDED'}; "
                 f"solve {self.solve_time_s:.2f} s")
        return "\n".join(L)


RESULT_KEYS = tuple(f.name for f in dataclasses.fields(DesignResult) if f.name not in ("nodes", "tms"))


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return float(x) if math.isfinite(float(x)) else None
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


# (label, variable, units) read at every node when the TMS exists
TMS_NODE_VARS = (
    ("motor_coolant_T_pump_in_degF", "tms.motor_loop.T_pump_in", "degF"),
    ("driver_out_degF", "tms.motor_loop.T_driver_out", "degF"),
    ("motor_out_degF", "tms.motor_loop.T_motor_out", "degF"),
    ("motor_loop_air_flow_lbm_s", "tms.motor_loop.W_air", "lbm/s"),
    ("battery_coolant_T_pump_in_degF", "tms.battery_loop.T_pump_in", "degF"),
    ("battery_out_degF", "tms.battery_loop.T_battery_out", "degF"),
    ("battery_loop_air_flow_lbm_s", "tms.battery_loop.W_air", "lbm/s"),
    ("tms_power_kW", "tms.power_draw", "kW"),
)
TMS_DESIGN_VARS = (
    ("motor_loop_coolant_flow_lbm_s", "tms.motor_design.W_coolant", "lbm/s"),
    ("motor_loop_air_flow_design_lbm_s", "tms.motor_design.W_air", "lbm/s"),
    ("motor_loop_hx_volume_ft3", "tms.motor_design.V_hx", "ft**3"),
    ("motor_loop_mass_lbm", "tms.motor_design.mass", "lbm"),
    ("battery_loop_coolant_flow_lbm_s", "tms.battery_design.W_coolant", "lbm/s"),
    ("battery_loop_air_flow_design_lbm_s", "tms.battery_design.W_air", "lbm/s"),
    ("battery_loop_hx_volume_ft3", "tms.battery_design.V_hx", "ft**3"),
    ("battery_loop_mass_lbm", "tms.battery_design.mass", "lbm"),
)


class QuadrotorModel:
    """The integrated model with one reused Problem per topology.

    Parameters
    ----------
    config : Config or None       assumptions (default: the paper's)
    """

    def __init__(self, config: Config | None = None):
        self.config = config if config is not None else Config()
        self._problems: dict[bool, om.Problem] = {}

    # ---- problems ----------------------------------------------------------------------------
    def problem(self, with_tms: bool = True) -> om.Problem:
        """The set-up Problem of this topology (built on first use)."""
        if with_tms not in self._problems:
            p = om.Problem(QuadrotorSystem(config=self.config, with_tms=with_tms), reports=False)
            p.setup()
            p.final_setup()
            p._qe_cold = p.model._outputs.asarray().copy()   # the default initial state
            p._qe_last_ok = False
            self._problems[with_tms] = p
        return self._problems[with_tms]

    @staticmethod
    def needs_tms(arch: Architecture) -> bool:
        return arch.electrical_sizing_fraction > 0.0

    # ---- running -----------------------------------------------------------------------------
    def run(self, arch: Architecture | str | float = "all-electric", power_scale: float | None = None,
            inputs: dict[str, Any] | None = None, cold: bool = False) -> DesignResult:
        """Solve one configuration; never raises for a failed solve (the result says why).

        ``cold`` starts from the default initial state instead of the last converged solution."""
        arch = resolve_architecture(arch, self.config)
        scale = self.config.power.power_scale if power_scale is None else float(power_scale)
        if not (math.isfinite(scale) and 0.1 <= scale <= 3.0):
            raise ConfigError(f"power_scale: must be in [0.1, 3], got {power_scale!r}")
        p = self.problem(self.needs_tms(arch))
        t0 = time.perf_counter()
        # Warm start from the last converged solution; a failed attempt is retried once from the
        # default initial state (cold), so no case inherits a previous failure's iterates.
        attempts = (False, True) if (p._qe_last_ok and not cold) else (True,)
        ok, reason = False, ""
        for cold in attempts:
            if cold:
                self.reset(p)
            set_architecture(p, arch)
            p.set_val("power_scale", scale)
            for k, v in (inputs or {}).items():
                p.set_val(k, v)
            ok, reason = self._solve(p)
            if ok:
                break
        p._qe_last_ok = ok
        return self.result(p, arch, scale, ok, reason, time.perf_counter() - t0)

    @staticmethod
    def reset(p: om.Problem) -> None:
        """Restore the default initial state of every output (a cold start; independent variables
        too, so callers set their inputs after this)."""
        p.model._outputs.set_val(p._qe_cold)

    @staticmethod
    def _solve(p: om.Problem) -> tuple[bool, str]:
        try:
            p.run_model()
            return check_solution(p)
        except (om.AnalysisError, RuntimeError, ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            # a singular Jacobian (RuntimeError) or a property out of range (ValueError) is a failed
            # case, reported with its reason, never a crash of a sweep
            return False, _brief(exc)

    def result(self, p: om.Problem, arch: Architecture, scale: float, ok: bool, reason: str,
               dt: float) -> DesignResult:
        g = _getter(p)
        has_tms = "tms.mass" in _outputs(p)
        nodes = {}
        names = p.model.profile.node_names
        per_node = [("demand_hp", "split.demand", "hp"), ("engine_power_hp", "split.engine_power", "hp"),
                    ("electric_power_hp", "split.electric_power", "hp"),
                    ("fuel_flow_lbm_h", "engine.fuel_flow", "lbm/h"), ("psfc", "engine.psfc", "lbm/h/hp"),
                    ("battery_power_kW", "aux.battery_power_total", "kW"),
                    ("c_rate_1_h", "c_rate.c_rate", "1/h"),
                    ("driver_heat_kW", "electrical.driver_heat", "kW"),
                    ("motor_heat_kW", "electrical.motor_heat", "kW"),
                    ("battery_heat_kW", "electrical.battery_heat", "kW")]
        if has_tms:
            per_node += list(TMS_NODE_VARS)
        outs = _outputs(p)
        for i, n in enumerate(names):
            nodes[n] = {lab: float(g(var, u)[i]) for lab, var, u in per_node if var in outs}
        tms = {}
        if has_tms:
            tms = {lab: float(g(var, u)[0]) for lab, var, u in TMS_DESIGN_VARS if var in outs}
        limits_ok = temperature_limits_ok(p, self.config) if ok and has_tms else ok
        fuel = float(g("storage.fuel_mass", "lbm")[0])
        batt = float(g("storage.battery_mass", "lbm")[0])
        hw = float(g("hardware_mass", "lbm")[0])
        res = DesignResult(
            configuration=arch.name, hybridization=arch.hybridization, power_scale=scale,
            converged=bool(ok), reason=reason,
            range_nmi=float(g("range.range", "nmi")[0]),
            weight_gearbox_lbm=float(g("drivetrain.mass", "lbm")[0]),
            weight_engine_lbm=float(g("engine_design.mass", "lbm")[0]),
            weight_electrical_lbm=float(g("electrical.mass", "lbm")[0]),
            weight_tms_lbm=float(g("tms.mass", "lbm")[0]) if has_tms else 0.0,
            weight_battery_lbm=batt, weight_fuel_lbm=fuel, weight_powertrain_lbm=hw + fuel + batt,
            weight_hardware_lbm=hw,
            psfc_design_lbm_per_hp_hr=float(g("engine_design.psfc", "lbm/h/hp")[0]) if arch.has_engine
            else float("nan"),
            c_rate_max=float(g("c_rate.c_rate_max", "1/h")[0]),
            cruise_time_min=float(g("storage.cruise_time", "min")[0]),
            battery_capacity_kwh=float(g("storage.battery_capacity", "kW*h")[0]),
            engine_design_power_hp=float(g("engine_design_power", "hp")[0]),
            electrical_design_power_hp=float(g("electrical_design_power", "hp")[0]),
            tms_power_max_kw=float(np.max(g("tms.power_draw", "kW"))) if has_tms else 0.0,
            temperature_limits_ok=bool(limits_ok), solve_time_s=dt, nodes=nodes, tms=tms)
        if not ok:  # never report a failed solve's numbers as results
            for f in dataclasses.fields(res):
                if f.type == "float" and f.name not in ("power_scale", "hybridization", "solve_time_s"):
                    setattr(res, f.name, float("nan"))
        return res


def _outputs(p: om.Problem) -> set[str]:
    if not hasattr(p, "_qe_outputs"):
        p._qe_outputs = {meta["prom_name"] for _, meta in p.model.list_outputs(out_stream=None, prom_name=True)}
        p._qe_outputs |= {n for n, _ in p.model.list_outputs(out_stream=None)}
    return p._qe_outputs


def _getter(p: om.Problem):
    def g(name, units=None):
        return np.atleast_1d(p.get_val(name, units=units))
    return g


def _brief(exc: BaseException) -> str:
    lines = [ln for ln in str(exc).strip().splitlines() if ln.strip()]
    return f"{type(exc).__name__}: {lines[-1] if lines else ''}"[:300]


def check_solution(p: om.Problem) -> tuple[bool, str]:
    """After a solve: no NaN/inf in any output, residual norm below tolerance, a feasible cruise."""
    outs = p.model._outputs.asarray()
    if not np.all(np.isfinite(outs)):
        bad = [n for n, m in p.model.list_outputs(out_stream=None) if not np.all(np.isfinite(m["val"]))]
        return False, f"non-finite outputs: {', '.join(bad[:4])}"
    p.model.run_apply_nonlinear()
    res = p.model._residuals.asarray()
    norm = float(np.linalg.norm(res))
    scale = max(1.0, float(np.linalg.norm(outs)))
    if norm > 1e-6 * scale:
        worst = max(p.model.list_outputs(residuals=True, out_stream=None),
                    key=lambda kv: float(np.linalg.norm(kv[1]["resids"])))
        return False, f"residual norm {norm:.3g} above tolerance (worst: {worst[0]})"
    t = float(p.get_val("storage.cruise_time")[0])
    if t < 0.0:
        return False, (f"infeasible: the hardware leaves too little energy storage for the fixed segments "
                       f"(cruise time {t / 60:.2f} min < 0)")
    return True, ""


def temperature_limits_ok(p: om.Problem, cfg: Config) -> bool:
    """Every load-exit temperature at every node below its Table 4 limit (continuous battery limit off
    design, the design limit at the design point)."""
    outs = _outputs(p)
    lim = cfg.limits
    checks = [("tms.motor_loop.T_driver_out", lim.driver), ("tms.motor_loop.T_motor_out", lim.motor),
              ("tms.battery_loop.T_battery_out", lim.battery_short_term)]
    ok = True
    for var, limit in checks:
        if var in outs:
            ok &= bool(np.all(np.atleast_1d(p.get_val(var, units="degF")) <= limit + 1e-6))
    return ok
