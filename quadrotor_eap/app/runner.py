"""Python API: build the problem once, run configurations, read results as a dataclass.

>>> from quadrotor_eap.model import QuadrotorModel
>>> m = QuadrotorModel()                      # paper baseline configuration
>>> r = m.run("all-electric")                 # or an Architecture, "h=0.3", "peaker-engine", ...
>>> r.range_nmi, r.weight_tms_lbm, r.converged

A :class:`QuadrotorModel` keeps one set-up :class:`openmdao.api.Problem` and reuses it for every
configuration and power scale: a configuration is data written into the inputs (the all-engine case
too: the electrical chain and its loops are solved at the reference size and scaled to zero).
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

from ._guess import forget
from .config import Config, ConfigError
from .configurations import Architecture, by_name
from .system import QuadrotorSystem, set_architecture

os.environ.setdefault("OPENMDAO_REPORTS", "0")

__all__ = ["QuadrotorModel", "DesignResult", "resolve_architecture", "RESULT_KEYS", "check_solution",
           "solution_flags", "classify", "count_newton_iterations", "INFEASIBLE_MARKERS", "check_input",
           "INPUT_RANGES", "POWER_SCALE_RANGE", "temperature_violations"]


def resolve_architecture(arch: Architecture | str | float, cfg: Config | None = None) -> Architecture:
    """An Architecture from itself, a name (``by_name``) or a hybridization number."""
    if isinstance(arch, Architecture):
        return arch
    if isinstance(arch, (int, float, np.floating, np.integer)) and not isinstance(arch, bool):
        arch = f"h={float(arch)!r}"
    if isinstance(arch, str):
        try:
            return by_name(arch, cfg)
        except ValueError as exc:
            raise ConfigError(f"configuration: {exc}") from None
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
    #: "converged" (converged, feasible), "infeasible" (physically infeasible; the reason says why:
    #: no cruise left, a temperature limit exceeded, the engine power-limited, voltage collapse, an
    #: unsizable cooling loop) or "failed" (the solver did not converge; the reason says where)
    status: str = "failed"
    power_limited: bool = False            # engine_power_limited or battery_power_limited
    engine_power_limited: bool = False     # a running engine needs T4 > T4_max (sizing_margin < 0)
    battery_power_limited: bool = False    # the battery mass is set by its peak power, not its energy
    #: the pack can deliver the largest power asked of it (every node; a backup: its chain's rating)
    battery_power_ok: bool = True
    battery_power_required_kw: float = float("nan")    # largest power the pack must deliver
    battery_power_capability_kw: float = float("nan")  # battery mass * specific power
    engine_design_fuel_flow_lbm_h: float = float("nan")  # fuel flow at the engine's rating (design point)
    reserve_fuel_lbm: float = float("nan")             # fuel carried for the reserve
    reserve_battery_energy_kwh: float = float("nan")   # battery energy carried for the reserve
    engine_t4_margin_min_degR: float = float("nan")   # smallest T4_max - T4 over the nodes it runs
    residual_norm: float = float("nan")    # 2-norm of all residuals after the solve
    newton_iterations: int = 0             # Newton iterations of every group's solver, this case
    attempts: int = 1                      # 2 when a failed warm start was retried cold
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
                 f"engine {'POWER-LIMITED' if self.engine_power_limited else 'within T4_max'}; battery "
                 f"{'power' if self.battery_power_limited else 'energy'}-sized")
        L.append(f"  status {self.status}{': ' + self.reason if self.reason and self.converged else ''}; "
                 f"residual norm {self.residual_norm:.2g}; {self.newton_iterations} Newton iterations; "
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


# (label, variable, units, extensive) read at every node when the TMS exists; the loops are solved at
# the reference electrical size, so extensive quantities (flows, power, mass) are scaled by the
# electrical size fraction (quadrotor_eap.electrical.size_scaling); temperatures are not
TMS_NODE_VARS = (
    ("motor_coolant_T_pump_in_degF", "tms.motor_loop.T_pump_in", "degF", False),
    ("driver_out_degF", "tms.motor_loop.T_driver_out", "degF", False),
    ("motor_out_degF", "tms.motor_loop.T_motor_out", "degF", False),
    ("motor_loop_air_flow_lbm_s", "tms.motor_loop.W_air", "lbm/s", True),
    ("battery_coolant_T_pump_in_degF", "tms.battery_loop.T_pump_in", "degF", False),
    ("battery_out_degF", "tms.battery_loop.T_battery_out", "degF", False),
    ("battery_loop_air_flow_lbm_s", "tms.battery_loop.W_air", "lbm/s", True),
    ("tms_power_kW", "tms.power_draw", "kW", True),
)
TMS_DESIGN_VARS = (
    ("motor_loop_coolant_flow_lbm_s", "tms.motor_design.W_coolant", "lbm/s", True),
    ("motor_loop_air_flow_design_lbm_s", "tms.motor_design.W_air", "lbm/s", True),
    ("motor_loop_hx_volume_ft3", "tms.motor_design.V_hx", "ft**3", True),
    ("motor_loop_pump_mass_lbm", "motor_pump.mass", "lbm", False),
    ("battery_loop_coolant_flow_lbm_s", "tms.battery_design.W_coolant", "lbm/s", True),
    ("battery_loop_air_flow_design_lbm_s", "tms.battery_design.W_air", "lbm/s", True),
    ("battery_loop_hx_volume_ft3", "tms.battery_design.V_hx", "ft**3", True),
    ("battery_loop_pump_mass_lbm", "battery_pump.mass", "lbm", False),
)


class QuadrotorModel:
    """The integrated model with one reused Problem.

    Parameters
    ----------
    config : Config or None       assumptions (default: the paper's)
    """

    def __init__(self, config: Config | None = None):
        if config is not None and not isinstance(config, Config):
            raise ConfigError(f"QuadrotorModel: config must be a quadrotor_eap.config.Config (or None for the "
                              f"paper baseline), got {type(config).__name__}")
        self.config = config if config is not None else Config()
        self._problems: dict[bool, om.Problem] = {}

    # ---- problems ----------------------------------------------------------------------------
    def problem(self, with_tms: bool = True) -> om.Problem:
        """The set-up Problem (built on first use; ``with_tms=False`` gives one without cooling loops)."""
        if with_tms not in self._problems:
            p = om.Problem(QuadrotorSystem(config=self.config, with_tms=with_tms), reports=False)
            p.setup()
            p.final_setup()
            p._qe_cold = p.model._outputs.asarray().copy()   # the default initial state
            p._qe_last_ok = False
            count_newton_iterations(p)
            self._problems[with_tms] = p
        return self._problems[with_tms]

    def adopt(self, p: om.Problem) -> None:
        """Use ``p``, a set-up Problem of ``QuadrotorSystem(config=self.config)`` whose default initial
        state was recorded as ``p._qe_cold`` (a sweep's, see ``studies``), instead of building one;
        the next :meth:`run` starts from that default state (cold)."""
        if not isinstance(p.model, QuadrotorSystem) or p.model.options["config"] is not self.config \
                or not hasattr(p, "_qe_cold"):
            raise ConfigError("QuadrotorModel.adopt: needs a set-up Problem of QuadrotorSystem with this "
                              "model's Config and its recorded default state")
        p._qe_last_ok = False
        count_newton_iterations(p)
        self._problems[bool(p.model.options["with_tms"])] = p

    # ---- running -----------------------------------------------------------------------------
    def run(self, arch: Architecture | str | float = "all-electric", power_scale: float | None = None,
            inputs: dict[str, Any] | None = None, cold: bool = False) -> DesignResult:
        """Solve one configuration; never raises for a failed solve (the result says why).

        ``cold`` starts from the default initial state instead of the last converged solution."""
        arch = resolve_architecture(arch, self.config)
        scale = self.config.power.power_scale if power_scale is None else power_scale
        lo, hi = POWER_SCALE_RANGE
        if isinstance(scale, bool) or not isinstance(scale, (int, float, np.floating, np.integer)) \
                or not (math.isfinite(scale) and lo <= scale <= hi):
            raise ConfigError(f"power_scale: must be a number in [{lo:g}, {hi:g}], got {power_scale!r}")
        scale = float(scale)
        if inputs is not None and not isinstance(inputs, dict):
            raise ConfigError(f"inputs: expected a dict {{promoted input name: value}}, got {type(inputs).__name__}")
        for k, v in (inputs or {}).items():
            check_input(k, v)
        p = self.problem()
        t0 = time.perf_counter()
        p._qe_newton_count = 0
        # Warm start from the last converged solution; a failed attempt is retried once from the
        # default initial state (cold), so no case inherits a previous failure's iterates.
        attempts = (False, True) if (p._qe_last_ok and not cold) else (True,)
        ok, reason = False, ""
        n_attempts = 0
        for cold in attempts:
            n_attempts += 1
            if cold:
                self.reset(p)
            set_architecture(p, arch)
            p.set_val("power_scale", scale)
            for k, v in (inputs or {}).items():
                _set_input(p, k, v)
            ok, reason = self._solve(p)
            if ok:
                break
        p._qe_last_ok = ok
        p._qe_attempts = n_attempts
        return self.result(p, arch, scale, ok, reason, time.perf_counter() - t0)

    @staticmethod
    def reset(p: om.Problem) -> None:
        """Restore the default initial state of every output (a cold start; independent variables
        too, so callers set their inputs after this)."""
        p.model._outputs.set_val(p._qe_cold)
        forget(p)

    @staticmethod
    def _solve(p: om.Problem) -> tuple[bool, str]:
        p._qe_residual_norm = float("nan")   # never the previous solve's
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
        size = float(g("electric_share.size_fraction")[0])
        has_tms = "tms.mass" in _outputs(p) and size > 0.0   # no electrical system, no cooling loops
        nodes = {}
        names = p.model.profile.node_names
        per_node = [("demand_hp", "split.demand", "hp"), ("engine_power_hp", "split.engine_power", "hp"),
                    ("electric_power_hp", "split.electric_power", "hp"),
                    ("fuel_flow_lbm_h", "engine.fuel_flow", "lbm/h"), ("psfc", "engine.psfc", "lbm/h/hp"),
                    ("battery_power_kW", "battery_actual.battery_power_total", "kW"),
                    ("c_rate_1_h", "c_rate.c_rate", "1/h"),
                    ("driver_heat_kW", "electrical_actual.driver_heat", "kW"),
                    ("motor_heat_kW", "electrical_actual.motor_heat", "kW"),
                    ("battery_heat_kW", "battery_actual.battery_heat_total", "kW")]
        per_node = [(lab, var, u, False) for lab, var, u in per_node]
        if has_tms:
            per_node += list(TMS_NODE_VARS)
        outs = _outputs(p)
        for i, n in enumerate(names):
            nodes[n] = {lab: float(g(var, u)[i]) * (size if ext else 1.0)
                        for lab, var, u, ext in per_node if var in outs}
        tms = {}
        if has_tms:
            tms = {lab: float(g(var, u)[0]) * (size if ext else 1.0)
                   for lab, var, u, ext in TMS_DESIGN_VARS if var in outs}
        flags = solution_flags(p, self.config) if ok else {}
        limits_ok = flags.get("temperature_limits_ok", False)
        fuel = float(g("storage.fuel_mass", "lbm")[0])
        batt = float(g("storage.battery_mass", "lbm")[0])
        hw = float(g("hardware_mass", "lbm")[0])
        res = DesignResult(
            configuration=arch.name, hybridization=arch.hybridization, power_scale=scale,
            converged=bool(ok), reason=reason,
            range_nmi=float(g("range.range", "nmi")[0]),
            weight_gearbox_lbm=float(g("drivetrain.mass", "lbm")[0]),
            weight_engine_lbm=float(g("engine_design.mass", "lbm")[0]),
            weight_electrical_lbm=float(g("electrical_actual.mass", "lbm")[0]),
            weight_tms_lbm=float(g("tms_counted.mass", "lbm")[0]) if has_tms else 0.0,
            weight_battery_lbm=batt, weight_fuel_lbm=fuel, weight_powertrain_lbm=hw + fuel + batt,
            weight_hardware_lbm=hw,
            psfc_design_lbm_per_hp_hr=float(g("engine_design.psfc", "lbm/h/hp")[0]) if arch.has_engine
            else float("nan"),
            c_rate_max=float(g("c_rate.c_rate_max", "1/h")[0]),
            cruise_time_min=float(g("storage.cruise_time", "min")[0]),
            battery_capacity_kwh=float(g("storage.battery_capacity", "kW*h")[0]),
            engine_design_power_hp=float(g("engine_design_power", "hp")[0]),
            electrical_design_power_hp=float(g("electrical_design_power", "hp")[0]),
            tms_power_max_kw=float(np.max(g("tms_counted.power_draw", "kW"))) if has_tms else 0.0,
            temperature_limits_ok=bool(limits_ok), solve_time_s=dt, nodes=nodes, tms=tms,
            power_limited=bool(flags.get("power_limited", False)),
            engine_power_limited=bool(flags.get("engine_power_limited", False)),
            battery_power_limited=bool(flags.get("battery_power_limited", False)),
            battery_power_ok=bool(flags.get("battery_power_ok", True)),
            engine_design_fuel_flow_lbm_h=float(g("engine_design.fuel_flow", "lbm/h")[0]),
            reserve_fuel_lbm=float(g("storage.fuel_stored", "lbm")[0]
                                   - np.sum(g("storage.segment_fuel", "lbm")[~p.model.profile.reserve_mask])),
            reserve_battery_energy_kwh=float(g("storage.battery_energy_stored", "kW*h")[0] - np.sum(
                g("storage.segment_battery_energy", "kW*h")[~p.model.profile.reserve_mask])),
            battery_power_required_kw=float(flags.get("battery_power_required_kw", float("nan"))),
            battery_power_capability_kw=float(flags.get("battery_power_capability_kw", float("nan"))),
            engine_t4_margin_min_degR=float(flags.get("engine_t4_margin_min_degR", float("nan"))),
            residual_norm=float(getattr(p, "_qe_residual_norm", float("nan"))),
            newton_iterations=int(getattr(p, "_qe_newton_count", 0)),
            attempts=int(getattr(p, "_qe_attempts", 1)))
        res.status, res.reason = classify(ok, reason, flags)
        if not ok:  # never report a failed solve's numbers as results
            for f in dataclasses.fields(res):
                if f.type == "float" and f.name not in ("power_scale", "hybridization", "solve_time_s",
                                                        "residual_norm"):
                    setattr(res, f.name, float("nan"))
            res.nodes = {n: {k: float("nan") for k in v} for n, v in res.nodes.items()}
            res.tms = {k: float("nan") for k in res.tms}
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
    """After a solve: no NaN/inf in any output, residual norm below tolerance, a feasible cruise.

    The residual norm is kept on the problem (``p._qe_residual_norm``) for the result flags."""
    p._qe_residual_norm = float("nan")
    outs = p.model._outputs.asarray()
    if not np.all(np.isfinite(outs)):
        bad = [n for n, m in p.model.list_outputs(out_stream=None) if not np.all(np.isfinite(m["val"]))]
        return False, f"non-finite outputs: {', '.join(bad[:4])}"
    p.model.run_apply_nonlinear()
    res = p.model._residuals.asarray()
    if not np.all(np.isfinite(res)):
        return False, "non-finite residuals after the solve"
    norm = float(np.linalg.norm(res))
    p._qe_residual_norm = norm
    scale = max(1.0, float(np.linalg.norm(outs)))
    if norm > RESIDUAL_RTOL * scale:
        worst = max(p.model.list_outputs(residuals=True, out_stream=None),
                    key=lambda kv: float(np.linalg.norm(kv[1]["resids"])))
        return False, f"residual norm {norm:.3g} above tolerance (worst: {worst[0]})"
    t = float(p.get_val("storage.cruise_time")[0])
    if t < 0.0:
        return False, (f"infeasible: the hardware leaves too little energy storage for the fixed segments "
                       f"(cruise time {t / 60:.2f} min < 0)")
    return True, ""


#: shortfall of battery power capability accepted as rounding (the mass is a smooth max, width ~0.1 kg)
BATTERY_POWER_RTOL = 1e-3

#: residual 2-norm accepted after a solve, relative to max(1, |outputs|)
RESIDUAL_RTOL = 1e-6

#: phrases of a failure reason that mean "physically infeasible", not "the solver failed"
INFEASIBLE_MARKERS = ("infeasible", "voltage collapse", "temperature limit", "effectiveness",
                      "exhaust target", "must be > 0 for a sized loop")


def classify(ok: bool, reason: str, flags: dict[str, Any]) -> tuple[str, str]:
    """``(status, reason)`` of a case: "converged", "infeasible" or "failed" (see DesignResult)."""
    if not ok:
        low = reason.lower()
        return ("infeasible" if any(m in low for m in INFEASIBLE_MARKERS) else "failed"), reason
    why = []
    if not flags.get("temperature_limits_ok", True):
        why.append("temperature limits exceeded: " + flags.get("temperature_violations", ""))
    if not flags.get("battery_power_ok", True):
        why.append(f"battery power-limited: it must deliver {flags['battery_power_required_kw']:.1f} kW, "
                   f"its mass at the assumed specific power delivers {flags['battery_power_capability_kw']:.1f} kW")
    if flags.get("engine_power_limited", False):
        why.append(f"engine power-limited (T4 margin {flags['engine_t4_margin_min_degR']:.1f} degR < 0 at "
                   f"{flags.get('engine_power_limited_nodes', '')})")
    return ("infeasible" if why else "converged"), "; ".join(why)


def solution_flags(p: om.Problem, cfg: Config) -> dict[str, Any]:
    """Flags of a converged solution: temperature limits, engine and battery power limits."""
    outs = _outputs(p)
    names = p.model.profile.node_names
    viol = temperature_violations(p, cfg)
    f: dict[str, Any] = {"temperature_limits_ok": not viol,
                         "temperature_violations": "; ".join(viol)}
    # engine: T4 above T4_max at a node where a real engine delivers power (a zero-size engine is
    # represented at its design point with zero flow: no limit applies)
    margin = np.atleast_1d(p.get_val("engine.sizing_margin", units="degR"))
    running = (np.atleast_1d(p.get_val("split.engine_power", units="hp")) > 0.0) & \
        (float(p.get_val("engine_design_power", units="hp")[0]) > 0.0)
    f["engine_t4_margin_min_degR"] = float(np.min(margin[running])) if np.any(running) else float("nan")
    limited = running & (margin < 0.0)
    f["engine_power_limited"] = bool(np.any(limited))
    f["engine_power_limited_nodes"] = ", ".join(n for n, b in zip(names, limited) if b)
    # battery: mass set by the required power rather than the stored energy; and the pack able to
    # deliver the largest power asked of it (every node, and a backup's rated chain power)
    bpl, ok_p = False, True
    if "storage.battery_mass" in outs:
        req = float(np.atleast_1d(p.get_val("storage.battery_power_required", units="kW"))[0])
        sp = float(np.atleast_1d(p.get_val("storage.battery_specific_power", units="kW/kg"))[0])
        e = float(np.atleast_1d(p.get_val("storage.battery_energy_stored", units="W*h"))[0])
        se = float(np.atleast_1d(p.get_val("storage.battery_specific_energy", units="W*h/kg"))[0])
        u = float(np.atleast_1d(p.get_val("storage.battery_usable_fraction"))[0])
        cap = float(np.atleast_1d(p.get_val("storage.battery_mass", units="kg"))[0]) * sp
        bpl = req > 0.0 and req / sp > e / (u * se)
        ok_p = cap >= req * (1.0 - BATTERY_POWER_RTOL)
        f["battery_power_required_kw"], f["battery_power_capability_kw"] = req, cap
    f["battery_power_limited"] = bool(bpl)
    f["battery_power_ok"] = bool(ok_p)
    f["power_limited"] = f["engine_power_limited"] or f["battery_power_limited"]
    return f


#: nodes flown for longer than the 10-minute short-term battery rating (Table 4 footnote)
CONTINUOUS_NODES = ("cruise", "reserve")


def temperature_violations(p: om.Problem, cfg: Config) -> list[str]:
    """Every load-exit coolant temperature above its Table 4 limit, as "what T > limit at nodes"
    strings; empty = met. Driver and motor limits everywhere; the battery is held to the continuous
    113 degF at the continuous nodes (cruise, reserve) and to the short-term 140 degF at the short ones
    (taxi, hover, climb: each < 10 minutes), MODEL_NOTES sec. 3; the coolant limit on every exit. A
    design without an electrical system has no loops to check."""
    outs = _outputs(p)
    if "electric_share.size_fraction" in outs and float(p.get_val("electric_share.size_fraction")[0]) <= 0.0:
        return []
    lim = cfg.limits
    names = p.model.profile.node_names
    nn = len(names)
    batt = np.array([lim.battery_continuous if n in CONTINUOUS_NODES else lim.battery_short_term for n in names])
    checks = [("driver", "tms.motor_loop.T_driver_out", np.full(nn, lim.driver)),
              ("motor", "tms.motor_loop.T_motor_out", np.full(nn, lim.motor)),
              ("battery", "tms.battery_loop.T_battery_out", batt)]
    out = []
    for label, var, limit in checks:
        if var not in outs:
            continue
        T = np.atleast_1d(p.get_val(var, units="degF"))
        for what, lm in ((label, limit), (f"{label} coolant", np.full(nn, lim.coolant))):
            bad = T > lm + 1e-6
            if np.any(bad):
                out.append(f"{what} exit {np.max(T[bad]):.1f} degF > {np.max(lm[bad]):g} degF at "
                           + ", ".join(n for n, b in zip(names, bad) if b))
    return out


def temperature_limits_ok(p: om.Problem, cfg: Config) -> bool:
    """Every load-exit temperature at every node below its Table 4 limit (see temperature_violations)."""
    return not temperature_violations(p, cfg)


def count_newton_iterations(p: om.Problem) -> None:
    """Count the Newton iterations of every NewtonSolver in ``p`` (set up) into
    ``p._qe_newton_count`` (the caller zeroes it before a case)."""
    p._qe_newton_count = 0
    for sys_ in p.model.system_iter(include_self=True, recurse=True):
        s = sys_.nonlinear_solver
        if isinstance(s, om.NewtonSolver) and not getattr(s, "_qe_counted", False):
            orig = s._single_iteration

            def counted(orig=orig):
                p._qe_newton_count = getattr(p, "_qe_newton_count", 0) + 1
                return orig()
            s._single_iteration = counted
            s._qe_counted = True


#: allowed power scale (multiplies every power demand)
POWER_SCALE_RANGE = (0.1, 3.0)

#: ranges of the model inputs users set through ``run(inputs=...)`` or a sweep's Case.extra:
#: (low, high, units of the value given, why)
INPUT_RANGES = {
    "battery_specific_energy": (50.0, 2000.0, "W*h/kg", "pack specific energy"),
    "battery_specific_power": (0.05, 50.0, "kW/kg", "pack specific power"),
    "node_delta_isa": (-90.0, 90.0, "degR", "ISA temperature offset of the mission nodes"),
    "design_delta_isa": (-90.0, 90.0, "degR", "ISA temperature offset of the two design points"),
    "tms_weight_factor": (0.0, 10.0, "-", "share of the TMS weight counted"),
    "tms_power_factor": (0.0, 10.0, "-", "share of the TMS power counted"),
    "power_scale": POWER_SCALE_RANGE + ("-", "power scale"),
}


def check_input(name: str, value: Any) -> None:
    """One-line ConfigError for a model input outside its range (INPUT_RANGES) or not finite."""
    if not isinstance(name, str):
        raise ConfigError(f"inputs: input names must be strings, got {name!r}")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(f"inputs: {name} must be a number (or array of numbers), got {value!r}") from None
    if not np.all(np.isfinite(arr)):
        raise ConfigError(f"inputs: {name} must be finite, got {value!r}")
    if name in INPUT_RANGES:
        lo, hi, units, what = INPUT_RANGES[name]
        if np.any(arr < lo) or np.any(arr > hi):
            raise ConfigError(f"inputs: {name} ({what}) must be in [{lo:g}, {hi:g}] {units}, got {value!r}")


def _set_input(p: om.Problem, name: str, value: Any) -> None:
    """``p.set_val`` with a clear one-line error for an unknown input name or a non-finite value."""
    check_input(name, value)
    try:
        cur = np.asarray(p.get_val(name))
    except KeyError:
        raise ConfigError(f"inputs: unknown model input {name!r}") from None
    arr = np.asarray(value, dtype=float)
    if arr.size not in (1, cur.size):
        raise ConfigError(f"inputs: {name} takes one value or {cur.size} (shape {cur.shape}), got {arr.size}")
    p.set_val(name, value)
