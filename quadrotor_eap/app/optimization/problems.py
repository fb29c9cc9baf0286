"""Optimizer-driven sizing of the integrated model with exact (analytic) total derivatives.

NPSS sizes by solver targets (the paper's 30 degF exhaust rule, fixed pump-inlet temperatures);
here SLSQP moves the hybridization and the TMS design choices with gradients from OpenMDAO's
linear solve through every sub-group's Newton Jacobian.

Model (:class:`SizingModel`, wraps :class:`~quadrotor_eap.system.QuadrotorSystem` unchanged)::

    design          IndepVarComp: the design variables below (paper baseline values)
    hmap            HybridizationMap: h -> engine / electrical sizing fractions, battery share
    (system)        DrivenQuadrotorSystem: QuadrotorSystem whose three hybridization inputs are
                    driven by ``hmap`` instead of its own IndepVarComp (promoted, same names)
    margins         MissionTemperatureMargins: every Table 4 margin at every mission node
    tms_cost        TMSWeightCost: TMS weight + the battery mass its pumps and fans drain

Design variables (outputs of ``design``)
    ``h`` (-)                             hybridization: engine fraction 1-h, electrical h, battery share h
    ``exhaust_delta_t_motor``, ``exhaust_delta_t_battery`` (degR)   design exhaust air temperature
                                          rise of the motor / battery loop (paper rule: 30 degF)
    ``fan_pressure_ratio_motor``, ``fan_pressure_ratio_battery`` (-) puller fan PR of each loop (the
                                          same fan at the design point and off design)
    ``T_pump_in_motor_design``, ``T_pump_in_battery_design`` (degR) design pump-inlet coolant temperature
    ``battery_specific_energy`` (W*h/kg)  feeds both the storage balance and the electrical system
    (``power_scale`` stays the system's own IndepVarComp output.)

Problems (:func:`run_optimization`)
    ``max-range``       maximize ``range.range`` over h and the six TMS choices, every temperature
                        margin >= 0 at every mission node, h in [0.05, 0.95] (h = 0 has no electrical
                        load to size the loops for; near h = 1 the engine shrinks to zero size).
    ``min-tms-weight``  all-electric (h = 1) fixed: minimize ``tms_cost.total`` = TMS mass + battery
                        mass for the TMS's energy, over the six TMS choices, subject to every
                        temperature margin >= 0 and range >= the baseline range (the fixed range).
    The powertrain weight is fixed (storage balance), so a lighter / less power-hungry TMS turns
    into range: the range constraint holds with margin (range rises), it is not active.

Bounds (:data:`TMS_DESIGN_VARS`): exhaust rise 10-80 degR: the model prices air flow only through
fan power (fan and ducting weights are zero, the paper's scope, and there is no cooling drag), so
the optimizer drives the rise to its lower bound; 10 degR is a stated assumption, not physics
(below ~3 degR the target falls under the ram-heated inlet air). Fan PR 1.002-1.1: at PR <= 1.001
the hovering loop cannot push air through its ducts and HX at all (no exhaust flow, AnalysisError).
Pump-inlet temperature 85-130 degF (between the 75 degF design air inlet and the 140 degF limits).

A failed sub-solve from the warm start is retried once from the problem's initial state
(:class:`ColdRestartRunOnce`), as :class:`~quadrotor_eap.model.QuadrotorModel` does.
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any

import numpy as np
import openmdao.api as om

from .config import Config
from .mission.profile import build_profile
from .model import _jsonable
from .system import QuadrotorSystem

os.environ.setdefault("OPENMDAO_REPORTS", "0")

__all__ = ["HybridizationMap", "MissionTemperatureMargins", "TMSWeightCost", "DrivenQuadrotorSystem",
           "SizingModel", "build_problem", "run_optimization", "DESIGN_VARS", "PROBLEMS"]

#: system inputs driven by HybridizationMap (removed from the system's own IndepVarComp)
DRIVEN = ("engine_sizing_fraction", "electrical_sizing_fraction", "battery_share")
LOOPS = ("motor", "battery")
PROBLEMS = ("max-range", "min-tms-weight")
#: nodes where the battery's continuous limit applies (long segments); short-term limit elsewhere
CONTINUOUS_NODES = ("cruise", "reserve")


class HybridizationMap(om.ExplicitComponent):
    """Hybridization -> configuration data (paper Sec. IV: h is both the sizing split and the power
    split at every node).

    ``engine_sizing_fraction = 1 - h``, ``electrical_sizing_fraction = h``, ``battery_share = h``
    (every node).

    Inputs: ``h`` (-).  Outputs: ``engine_sizing_fraction``, ``electrical_sizing_fraction`` (-),
    ``battery_share`` (num_nodes, -).  Options: ``num_nodes``.
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("h", val=0.5, desc="hybridization")
        self.add_output("engine_sizing_fraction", val=0.5)
        self.add_output("electrical_sizing_fraction", val=0.5)
        self.add_output("battery_share", val=np.full(nn, 0.5))
        self.declare_partials("engine_sizing_fraction", "h", val=-1.0)
        self.declare_partials("electrical_sizing_fraction", "h", val=1.0)
        self.declare_partials("battery_share", "h", rows=np.arange(nn), cols=np.zeros(nn, dtype=int),
                              val=np.ones(nn))

    def compute(self, inputs, outputs):
        h = inputs["h"]
        outputs["engine_sizing_fraction"] = 1.0 - h
        outputs["electrical_sizing_fraction"] = h
        outputs["battery_share"] = h * np.ones(self.options["num_nodes"])


class MissionTemperatureMargins(om.ExplicitComponent):
    """Margins of every load-exit coolant temperature to its Table 4 limit at every mission node.

    ``margin_driver = limit_driver - T_driver``, ``margin_motor = limit_motor - T_motor``,
    ``margin_battery = battery_limit(node) - T_battery`` and ``margin_coolant_<load> = limit_coolant -
    T_<load>`` (degR differences; >= 0 means the limit is met; paper Table 4).
    The battery limit is the continuous one (113 degF) at the nodes flagged ``continuous`` (cruise,
    reserve) and the short-term one (140 degF) elsewhere (MODEL_NOTES sec. 3).

    Inputs (num_nodes, degR): ``T_driver``, ``T_motor``, ``T_battery``; limits (degR):
    ``limit_driver``, ``limit_motor``, ``limit_battery_continuous``, ``limit_battery_short_term``,
    ``limit_coolant`` (scalars, defaults from config via the group).
    Outputs (num_nodes, degR): ``margin_driver``, ``margin_motor``, ``margin_battery``,
    ``margin_coolant_driver``, ``margin_coolant_motor``, ``margin_coolant_battery``.
    Options: ``num_nodes``, ``continuous`` (num_nodes bools), ``loads`` (subset of driver/motor/battery).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("continuous", types=tuple, desc="per node: continuous battery limit applies")
        self.options.declare("loads", default=("driver", "motor", "battery"), types=tuple)

    def setup(self):
        nn = self.options["num_nodes"]
        cont = np.asarray(self.options["continuous"], dtype=float)
        if cont.shape != (nn,):
            raise ValueError(f"{self.msginfo}: option 'continuous' needs {nn} entries, got {cont.shape}")
        self._cont = cont
        ar = np.arange(nn)
        z = np.zeros(nn, dtype=int)
        for ld in self.options["loads"]:
            self.add_input(f"T_{ld}", val=np.full(nn, 560.0), units="degR")
            self.add_output(f"margin_{ld}", val=np.ones(nn), units="degR")
            self.add_output(f"margin_coolant_{ld}", val=np.ones(nn), units="degR")
            self.declare_partials(f"margin_{ld}", f"T_{ld}", rows=ar, cols=ar, val=-1.0)
            self.declare_partials(f"margin_coolant_{ld}", f"T_{ld}", rows=ar, cols=ar, val=-1.0)
            self.declare_partials(f"margin_coolant_{ld}", "limit_coolant", rows=ar, cols=z, val=np.ones(nn))
            if ld == "battery":
                for kind, w in (("continuous", cont), ("short_term", 1.0 - cont)):
                    self.add_input(f"limit_battery_{kind}", val=572.67, units="degR")
                    self.declare_partials("margin_battery", f"limit_battery_{kind}", rows=ar, cols=z, val=w)
            else:
                self.add_input(f"limit_{ld}", val=600.0, units="degR")
                self.declare_partials(f"margin_{ld}", f"limit_{ld}", rows=ar, cols=z, val=np.ones(nn))
        self.add_input("limit_coolant", val=682.67, units="degR")

    def compute(self, inputs, outputs):
        for ld in self.options["loads"]:
            if ld == "battery":
                lim = (self._cont * inputs["limit_battery_continuous"]
                       + (1.0 - self._cont) * inputs["limit_battery_short_term"])
            else:
                lim = inputs[f"limit_{ld}"]
            outputs[f"margin_{ld}"] = lim - inputs[f"T_{ld}"]
            outputs[f"margin_coolant_{ld}"] = inputs["limit_coolant"] - inputs[f"T_{ld}"]


class TMSWeightCost(om.ExplicitComponent):
    """TMS weight plus the battery mass that stores the energy the TMS consumes over the mission.

    ``energy = sum_s t_s * P_tms[node(s)] / eta_op[node(s)]`` over every mission segment s (taxi, hover,
    climb, cruise with its solved duration, ... and the reserve; chemical energy drawn for the pumps and
    fans, the same accounting as ``AuxiliaryLoad``); ``storage_mass = energy / (e * u)`` (the
    energy-limited battery mass the storage balance would assign to it); ``total = tms_mass +
    storage_mass``.

    Inputs: ``tms_mass`` (lbm), ``tms_power`` (num_nodes, kW), ``battery_op_efficiency`` (num_nodes, -),
    ``segment_time`` (num_segments, s), ``battery_specific_energy`` (W*h/kg), ``battery_usable_fraction`` (-).
    Outputs: ``energy`` (kW*h), ``storage_mass`` (lbm), ``total`` (lbm).
    Options: ``num_nodes``, ``segment_nodes`` (node index of each segment).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("segment_nodes", types=np.ndarray)

    def setup(self):
        nn = self.options["num_nodes"]
        ns = len(self.options["segment_nodes"])
        self.add_input("tms_mass", val=1.0, units="lbm")
        self.add_input("tms_power", val=np.zeros(nn), units="kW")
        self.add_input("battery_op_efficiency", val=np.ones(nn))
        self.add_input("segment_time", val=np.zeros(ns), units="s")
        self.add_input("battery_specific_energy", val=400.0, units="W*h/kg")
        self.add_input("battery_usable_fraction", val=1.0)
        self.add_output("energy", val=0.0, units="kW*h")
        self.add_output("storage_mass", val=0.0, units="lbm")
        self.add_output("total", val=1.0, units="lbm")
        self.declare_partials("energy", ["tms_power", "battery_op_efficiency", "segment_time"])
        self.declare_partials("storage_mass", ["tms_power", "battery_op_efficiency", "segment_time",
                                               "battery_specific_energy", "battery_usable_fraction"])
        self.declare_partials("total", ["tms_mass", "tms_power", "battery_op_efficiency", "segment_time",
                                        "battery_specific_energy", "battery_usable_fraction"])
        self.declare_partials("total", "tms_mass", val=1.0)

    _KG_PER_LBM = 0.45359237

    def _parts(self, inputs):
        sn = self.options["segment_nodes"]
        rate = inputs["tms_power"] / inputs["battery_op_efficiency"]            # kW per node
        t_h = inputs["segment_time"] / 3600.0
        E = np.sum(t_h * rate[sn])                                                 # kW*h
        k = 1.0 / (inputs["battery_specific_energy"][0] * 1e-3 * inputs["battery_usable_fraction"][0]
                   * self._KG_PER_LBM)                                           # lbm per kW*h
        return sn, rate, t_h, E, k

    def compute(self, inputs, outputs):
        _sn, _r, _t, E, k = self._parts(inputs)
        outputs["energy"] = E
        outputs["storage_mass"] = E * k
        outputs["total"] = inputs["tms_mass"] + E * k

    def compute_partials(self, inputs, J):
        sn, rate, t_h, E, k = self._parts(inputs)
        nn = self.options["num_nodes"]
        t_node = np.bincount(sn, weights=np.real(t_h), minlength=nn).astype(t_h.dtype)
        if np.iscomplexobj(t_h):
            t_node = t_node + 1j * np.bincount(sn, weights=np.imag(t_h), minlength=nn)
        dE = {"tms_power": t_node / inputs["battery_op_efficiency"],
              "battery_op_efficiency": -t_node * rate / inputs["battery_op_efficiency"],
              "segment_time": rate[sn] / 3600.0}
        e, u = inputs["battery_specific_energy"][0], inputs["battery_usable_fraction"][0]
        for name, d in dE.items():
            J["energy", name] = d
            J["storage_mass", name] = d * k
            J["total", name] = d * k
        J["storage_mass", "battery_specific_energy"] = -E * k / e
        J["storage_mass", "battery_usable_fraction"] = -E * k / u
        J["total", "battery_specific_energy"] = -E * k / e
        J["total", "battery_usable_fraction"] = -E * k / u


class _FilteredIndepVarComp(om.IndepVarComp):
    """An IndepVarComp that ignores ``add_output`` for the names in ``skip`` (they are driven)."""

    def __init__(self, skip=(), **kwargs):
        super().__init__(**kwargs)
        self._skip = frozenset(skip)

    def add_output(self, name, val=1.0, **kwargs):
        if name in self._skip:
            return None
        return super().add_output(name, val, **kwargs)


class DrivenQuadrotorSystem(QuadrotorSystem):
    """:class:`QuadrotorSystem` with ``engine_sizing_fraction``, ``electrical_sizing_fraction`` and
    ``battery_share`` left as promoted *inputs* (not in its IndepVarComp), so a parent group can drive
    them (here from :class:`HybridizationMap`). Everything else is the system unchanged."""

    def add_subsystem(self, name, subsys, **kwargs):
        if name == "inputs" and type(subsys) is om.IndepVarComp:
            subsys = _FilteredIndepVarComp(skip=DRIVEN)
        return super().add_subsystem(name, subsys, **kwargs)


def baseline_design(cfg: Config, h: float) -> dict[str, tuple[float, str]]:
    """Paper-baseline values of the design variables: (value, units)."""
    dT = cfg.value("tms.exhaust_delta_t", "degR")
    pr = cfg.value("tms.fan_pressure_ratio")
    return {"h": (float(h), None),
            "exhaust_delta_t_motor": (dT, "degR"), "exhaust_delta_t_battery": (dT, "degR"),
            "fan_pressure_ratio_motor": (pr, None), "fan_pressure_ratio_battery": (pr, None),
            "T_pump_in_motor_design": (cfg.value("tms.motor_loop_pump_inlet_temperature", "degR"), "degR"),
            "T_pump_in_battery_design": (cfg.value("tms.battery_loop_pump_inlet_temperature", "degR"), "degR"),
            "battery_specific_energy": (cfg.value("electrical.battery_specific_energy", "W*h/kg"), "W*h/kg")}


class ColdRestartRunOnce(om.NonlinearRunOnce):
    """Run the group once (its sub-groups carry the Newton solvers); when a sub-solver fails from the
    warm start (the previous design's solution, e.g. after a long optimizer step), restore every
    output to the problem's initial state (the guesses computed from the inputs), keeping the
    independent variables (the design point being evaluated), and run once more. The same policy as
    :meth:`quadrotor_eap.model.QuadrotorModel.run`; a second failure propagates."""

    SOLVER = "NL: RUNONCE (cold restart)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._cold = None
        self._indep = None
        self.restarts = 0

    def solve(self):
        system = self._system()
        out = system._outputs
        if self._cold is None:
            self._cold = out.asarray().copy()
        try:
            super().solve()
            return
        except (om.AnalysisError, RuntimeError, np.linalg.LinAlgError, ValueError):
            pass
        if self._indep is None:
            self._indep = [n for n, _m in system.list_outputs(is_indep_var=True, out_stream=None)]
        keep = {n: out[n].copy() for n in self._indep}
        out.set_val(self._cold)
        for n, v in keep.items():
            out[n] = v
        for s in system.system_iter(recurse=True, include_self=True):   # the cold state has no recorded inputs
            s.__dict__.pop("_qe_guess_inputs", None)
        self.restarts += 1
        super().solve()


class SizingModel(om.Group):
    """The integrated model with the optimization's design variables, margins and cost (module docstring).

    Options: ``config`` (Config), ``h`` (initial hybridization, default 0.5; h > 0: the TMS exists).
    Promoted: the design variables, every QuadrotorSystem variable under its own name,
    ``margins.*``, ``tms_cost.*``.
    """

    def initialize(self):
        self.options.declare("config", default=None, types=(Config, type(None)))
        self.options.declare("h", default=0.5, types=(int, float))

    def setup(self):
        cfg = self.options["config"] or Config()
        prof = build_profile(cfg)
        nn = prof.num_nodes
        dv = self.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
        for name, (val, units) in baseline_design(cfg, self.options["h"]).items():
            dv.add_output(name, val, units=units)
        self.add_subsystem("hmap", HybridizationMap(num_nodes=nn), promotes=["*"])
        self.add_subsystem("system", DrivenQuadrotorSystem(config=cfg, with_tms=True, profile=prof),
                           promotes=["*"])
        self.connect("battery_specific_energy", "electrical.battery_specific_energy")
        for lp in LOOPS:
            self.connect(f"exhaust_delta_t_{lp}", f"tms.{lp}_design.exhaust_delta_t")
            self.connect(f"fan_pressure_ratio_{lp}", f"tms.{lp}_design.fan_pressure_ratio")
            self.connect(f"fan_pressure_ratio_{lp}", f"tms.{lp}_loop.fan_pressure_ratio",
                         src_indices=np.zeros(nn, dtype=int))
        cont = tuple(n in CONTINUOUS_NODES for n in prof.node_names)
        self.add_subsystem("margins", MissionTemperatureMargins(num_nodes=nn, continuous=cont))
        self.connect("tms.motor_loop.T_driver_out", "margins.T_driver")
        self.connect("tms.motor_loop.T_motor_out", "margins.T_motor")
        self.connect("tms.battery_loop.T_battery_out", "margins.T_battery")
        for name, path in (("limit_driver", "limits.driver"), ("limit_motor", "limits.motor"),
                           ("limit_battery_continuous", "limits.battery_continuous"),
                           ("limit_battery_short_term", "limits.battery_short_term"),
                           ("limit_coolant", "limits.coolant")):
            self.set_input_defaults(f"margins.{name}", cfg.value(path, "degR"), units="degR")
        self.add_subsystem("tms_cost", TMSWeightCost(num_nodes=nn, segment_nodes=prof.segment_nodes))
        self.connect("tms_counted.mass", "tms_cost.tms_mass")
        self.connect("tms_counted.power_draw", "tms_cost.tms_power")
        self.connect("storage.segment_time", "tms_cost.segment_time")
        self.connect("battery_specific_energy", "tms_cost.battery_specific_energy")
        if cfg.mission.battery_efficiency_in_energy:
            self.connect("electrical.battery_op_efficiency", "tms_cost.battery_op_efficiency")
        self.set_input_defaults("tms_cost.battery_usable_fraction", cfg.value("mission.battery_usable_fraction"))
        self.nonlinear_solver = ColdRestartRunOnce()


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
MARGINS = ("margin_driver", "margin_motor", "margin_battery", "margin_coolant_driver", "margin_coolant_motor",
           "margin_coolant_battery")
#: h of the fixed configuration of the min-tms-weight problem (all-electric) and the start of max-range
ALL_ELECTRIC_H = 1.0
MAX_RANGE_START_H = 0.5


def rule_range(cfg: Config | None = None, h: float = ALL_ELECTRIC_H) -> float:
    """Range (nmi) at hybridization h with the paper's TMS rules (the fixed range of min-tms-weight)."""
    p = om.Problem(SizingModel(config=cfg or Config(), h=float(h)), reports=False)
    p.setup()
    p.run_model()
    return float(_val(p, "range.range", "nmi")[0])


def build_problem(problem: str = "max-range", cfg: Config | None = None, h: float | None = None,
                  maxiter: int = 100, tol: float = 1e-9, recorder: str | None = None,
                  range_min: float | None = None) -> om.Problem:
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
    s = {"range_nmi": float(_val(p, "range.range", "nmi")[0]),
         "tms_mass_lbm": float(_val(p, "tms_counted.mass", "lbm")[0]),
         "tms_energy_kWh": float(_val(p, "tms_cost.energy", "kW*h")[0]),
         "tms_weight_cost_lbm": float(_val(p, "tms_cost.total", "lbm")[0]),
         "hardware_mass_lbm": float(_val(p, "hardware_mass", "lbm")[0]),
         "battery_mass_lbm": float(_val(p, "storage.battery_mass", "lbm")[0]),
         "fuel_mass_lbm": float(_val(p, "storage.fuel_mass", "lbm")[0]),
         "min_margin_degR": {m: float(_val(p, f"margins.{m}", "degR").min()) for m in MARGINS},
         "design_variables": {d[0]: float(_val(p, d[0], d[3])[0]) for d in DESIGN_VARS}}
    return s


def _set_rules(p, cfg, h):
    for name, (val, units) in baseline_design(cfg, h).items():
        p.set_val(name, val, units=units)


def run_optimization(problem: str = "max-range", cfg: Config | None = None, json_path: str | Path | None = None,
                     out_dir: str | Path | None = None, h: float | None = None, maxiter: int = 100,
                     verbose: bool = True) -> dict[str, Any]:
    """Solve one optimization problem from the paper's baseline rules and report it.

    Parameters
    ----------
    problem : "max-range" or "min-tms-weight" (see the module docstring)
    cfg : Config (default: the paper's)
    json_path : write the result dict as JSON there
    out_dir : write the convergence-history plot ``optimize_<problem>.png`` (and the recorder file) there
    h : start hybridization (max-range, default 0.5) or the fixed one (min-tms-weight, default 1)

    Returns a dict: ``success``, ``message``, ``problem``, ``objective`` {name, units, before, after},
    ``design_variables`` {name: {before, after, units, lower, upper, at_bound}}, ``active_constraints``,
    ``iterations`` (SLSQP major iterations), ``model_evaluations``, ``gradient_evaluations``,
    ``baseline`` / ``optimum`` snapshots, ``rule_at_optimum_h`` (the paper's TMS rules at the optimum
    h, to isolate the TMS gain), ``gain``, ``history``, ``plot``, ``runtime_s``.
    """
    cfg = cfg or Config()
    out_dir = Path(out_dir) if out_dir is not None else None
    if out_dir is not None:
        out_dir.mkdir(parents=True, exist_ok=True)
        rec = str(out_dir / f"optimize_{problem}.sql")
    else:
        import tempfile
        rec = os.path.join(tempfile.mkdtemp(prefix="qe_opt_"), "history.sql")
    p = build_problem(problem, cfg, h=h, maxiter=maxiter, recorder=rec)
    dvs = DESIGN_VARS if problem == "max-range" else TMS_DESIGN_VARS
    h0 = float(_val(p, "h")[0])
    t0 = time.perf_counter()
    p.run_model()
    base = _snapshot(p)
    obj_name, obj_units, obj_key = (("range.range", "nmi", "range_nmi") if problem == "max-range"
                                    else ("tms_cost.total", "lbm", "tms_weight_cost_lbm"))
    dres = p.run_driver()
    sres = getattr(p.driver, "_scipy_optimize_result", None)      # scipy's OptimizeResult (nit, message)
    success = bool(dres.success) and (sres is None or bool(sres.success))
    opt = _snapshot(p)
    # design variables and their bounds
    dv_out = {}
    for name, lo, hi, units, _r0, _r in dvs:
        v = opt["design_variables"][name]
        tol = 1e-6 * (hi - lo)
        dv_out[name] = {"before": base["design_variables"][name], "after": v, "units": units or "-",
                        "lower": lo, "upper": hi,
                        "at_bound": "lower" if v <= lo + tol else ("upper" if v >= hi - tol else None)}
    active = []
    names = p.model._get_subsystem("system").profile.node_names
    for m in MARGINS:
        vals = _val(p, f"margins.{m}", "degR")
        for i, v in enumerate(vals):
            if v < 1e-3:
                active.append({"constraint": f"margins.{m}", "node": names[i], "value": float(v), "units": "degR",
                               "bound": "lower 0"})
    if problem == "min-tms-weight":
        r = opt["range_nmi"]
        if r < base["range_nmi"] + 1e-4 * max(1.0, base["range_nmi"]):   # the start is the rule design
            active.append({"constraint": "range.range", "node": None, "value": r, "units": "nmi",
                           "bound": f"lower {base['range_nmi']:.6g}"})
    for name, d in dv_out.items():
        if d["at_bound"]:
            active.append({"constraint": name, "node": None, "value": d["after"], "units": d["units"],
                           "bound": f"{d['at_bound']} {d[d['at_bound']]:g}"})
    # the paper's TMS rules at the optimum h (isolates the TMS-design gain from the h move)
    h_opt = opt["design_variables"]["h"]
    x_opt = {name: float(_val(p, name, units)[0]) for name, _lo, _hi, units, _a, _b in DESIGN_VARS}
    _set_rules(p, cfg, h_opt)
    p.run_model()
    rule = _snapshot(p)
    for (name, _lo, _hi, units, _a, _b) in DESIGN_VARS:   # leave the problem at the optimum
        p.set_val(name, x_opt[name], units=units)
    p.run_model()
    runtime = time.perf_counter() - t0
    history = _history(rec, obj_name, obj_units)
    gain = {"objective_vs_start": opt[obj_key] - base[obj_key],
            "range_nmi_vs_rule_at_optimum_h": opt["range_nmi"] - rule["range_nmi"],
            "tms_weight_cost_lbm_vs_rule_at_optimum_h": opt["tms_weight_cost_lbm"] - rule["tms_weight_cost_lbm"],
            "tms_mass_lbm_vs_rule_at_optimum_h": opt["tms_mass_lbm"] - rule["tms_mass_lbm"]}
    res = {"problem": problem, "success": success,
           "message": str(getattr(sres, "message", "")) or ("converged" if success else "failed"),
           "configuration": (f"h={h0:g} start, h free in [{H_VAR[1]}, {H_VAR[2]}]" if problem == "max-range"
                             else f"fixed h={h0:g} (all-electric)" if h0 == 1.0 else f"fixed h={h0:g}"),
           "objective": {"name": obj_name, "units": obj_units, "sense": "max" if problem == "max-range" else "min",
                         "before": base[obj_key], "after": opt[obj_key]},
           "design_variables": dv_out, "active_constraints": active,
           "iterations": int(getattr(sres, "nit", -1)),
           "model_evaluations": int(dres.model_evals), "gradient_evaluations": int(dres.deriv_evals),
           "cold_restarts": int(p.model.nonlinear_solver.restarts),
           "baseline": base, "optimum": opt, "rule_at_optimum_h": rule, "gain": gain,
           "history": history, "runtime_s": runtime, "plot": None}
    if out_dir is not None:
        res["plot"] = str(plot_history(history, out_dir / f"optimize_{problem}.png", problem, obj_name, obj_units))
    if json_path is not None:
        Path(json_path).write_text(json.dumps(_jsonable(res), indent=2) + "\n")
    if verbose:
        print(summary(res))
    return res


def _history(rec, obj_name, obj_units):
    cr = om.CaseReader(rec)
    hist = []
    for cid in cr.list_cases("driver", recurse=False, out_stream=None):
        c = cr.get_case(cid)
        cons = c.get_constraints(scaled=False)
        viol = 0.0
        for k, v in cons.items():
            if k.startswith("margins.") or k == "storage.cruise_time":
                viol = max(viol, float(np.max(-np.asarray(v))))
        hist.append({"eval": len(hist) + 1, "objective": float(np.asarray(c.get_val(obj_name, units=obj_units))[0]),
                     "max_margin_violation_degR": max(viol, 0.0)})
    return hist


def plot_history(history, path, problem, obj_name, obj_units):
    """Objective and worst temperature-margin violation per model evaluation (PNG, Agg)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    it = [h["eval"] for h in history]
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.6))
    a1.plot(it, [h["objective"] for h in history], "o-", ms=3)
    a1.set_ylabel(f"{obj_name} ({obj_units})")
    a1.set_title(f"SLSQP convergence: {problem}")
    a1.grid(True, alpha=0.3)
    a2.semilogy(it, [max(h["max_margin_violation_degR"], 1e-12) for h in history], "s-", ms=3, color="C3")
    a2.set_ylabel("worst margin violation (degR)")
    a2.set_xlabel("model evaluation")
    a2.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def summary(res: dict) -> str:
    o = res["objective"]
    L = [f"optimize {res['problem']} ({res['configuration']}): "
         f"{'SUCCESS' if res['success'] else 'FAILED'} - {res['message']}",
         f"  {o['sense']} {o['name']}: {o['before']:.4f} -> {o['after']:.4f} {o['units']}  "
         f"({res['iterations']} SLSQP iterations, {res['model_evaluations']} model evaluations, "
         f"{res['gradient_evaluations']} gradients, {res['runtime_s']:.1f} s)",
         "  design variables (start -> optimum):"]
    for k, d in res["design_variables"].items():
        L.append(f"    {k:28s} {d['before']:10.4f} -> {d['after']:10.4f} {d['units']:5s}"
                 f"{'  [' + d['at_bound'] + ' bound]' if d['at_bound'] else ''}")
    L.append("  active constraints:")
    for a in res["active_constraints"]:
        L.append(f"    {a['constraint']}{'[' + a['node'] + ']' if a['node'] else ''} = {a['value']:.4g} "
                 f"{a['units']} ({a['bound']})")
    r, g = res["rule_at_optimum_h"], res["gain"]
    L.append(f"  vs the paper's rules (30 degF exhaust rise, config fan PR and pump-inlet T) at the optimum h: "
             f"range {r['range_nmi']:.3f} -> {res['optimum']['range_nmi']:.3f} nmi "
             f"({g['range_nmi_vs_rule_at_optimum_h']:+.3f}); TMS weight cost {r['tms_weight_cost_lbm']:.3f} -> "
             f"{res['optimum']['tms_weight_cost_lbm']:.3f} lbm ({g['tms_weight_cost_lbm_vs_rule_at_optimum_h']:+.3f})")
    return "\n".join(L)

