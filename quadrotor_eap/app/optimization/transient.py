"""Transient TMS sizing (issue 20): the lightest TMS that keeps every Table 4 limit in time.

The paper sizes each cooling loop steady at top of climb on the ISA+49 degF day. Here the sized
loops are flown through the dynamic thermal mission (:mod:`quadrotor_eap.dynamic`: two flights and
the reserve, backward Euler with thermal masses, paper Eq. 8) and the sizing is chosen so that
every limit holds *in time*, at the least full TMS cost.

Model (:class:`TransientTMSModel`, one Problem; exact totals through the time history)::

    design             IndepVarComp: the design variables (below)
    conditions         IndepVarComp: the mission history (dt, T_amb, P_amb, V, fan_on per step)
    <loop>_heat        DesignHeatScale: design heat loads = heat_fraction_<loop> * the steady TOC loads
    <loop>_design      CoolingLoopDesign at TOC, ISA + design.tms_delta_isa (the steady sizing rule,
                       unchanged) with those loads and the loop's design choices
    <loop>_inventory   ResidenceMass: coolant inventory = thermal_mass.coolant_residence_time * W_coolant
    mission            DynamicThermalMission (both loop types), the sizing of <loop>_design as inputs
    <loop>_fan, _duct, _coolant   FanMass, AirDuctMass, CoolantInventoryMass (tms/full_cost.py)
    <loop>_drag        CoolingAirDrag at every step (tms/full_cost.py)
    drag_power         DragShaftPower D V / eta_hover (vehicle/cooling_drag_power.py)
    hardware           HX cores + pumps (CoolingLoopDesign.mass) + fans + ducts + coolant, all loops
    battery_power      TMSBatteryPower: pumps + fans of all loops + the battery's share of the drag power
    tms_cost           TMSWeightCost (optimize.py) over the steps: hardware + energy / (e u)
    ks_<limit>         KSComp over the steps (limit - KS >= 0 is the constraint)
    battery_time_above SmoothTimeAbove: time above the continuous battery limit

Design variables per loop type (``motor``, ``battery``): ``heat_fraction_<loop>`` (the loop is sized
steady at TOC for this fraction of the steady TOC heat: < 1 an undersized loop whose thermal masses
carry the rest; the sizing is linear in it: coolant flow, HX volume, air flow, nozzle throat), and
the three design choices of :data:`quadrotor_eap.app.optimization.problems.TMS_DESIGN_VARS`: ``exhaust_delta_t_<loop>``
(design air flow / nozzle), ``fan_pressure_ratio_<loop>`` (fan use; the fan runs in taxi and hover as
in the dynamic mission) and ``T_pump_in_<loop>_design`` (coolant flow vs HX volume).

Constraints (every step, aggregated with KS, ``thermal_mass.ks_rho``): driver exit <= driver limit;
motor exit <= min(motor, coolant limit) (the hottest coolant station of the motor loop); battery
exit <= min(short-term, coolant limit); and the duration rule: the (smoothed) total time above the
continuous battery limit <= ``thermal_mass.battery_short_term_duration`` (10 min). The total time
above bounds the longest stretch above, so it is a conservative, differentiable form of "above the
continuous limit for less than 10 minutes at a time"; the smoothing (``time_above_width``) counts
a step at the limit 0.95 of its length. The exact peaks and times above are reported afterwards.

Pumps and fans run at every step (both configurations here carry electrical load at every node, so
``PowerOnDemand`` is 1); the drag energy is charged to the battery in the node's battery share.
The optimum is flown again on the mission day (``mission.delta_isa``) and on the cold day (with and
without the on/off bypass thermostat) as checks; the range gain is first order (d range / d TMS
weight of the steady system times the cost saved).

Bounds: the heat fractions in [0.2, 2]; the fan pressure ratio >= 1.01 (below it the hover fan
cannot push the sized nozzle's air through the HX at V = 0); the exhaust temperature rise <=
:data:`EXHAUST_ROOM_SHARE` of the loop's design room (a design HX effectiveness >= 1 has no sizing).
A failed trial point (``AnalysisError``) restarts SLSQP from its best feasible recorded iterate.

Measured (2 shared cores, 10 s step, hot sizing day ISA+49): all-electric full TMS cost 97.50 ->
87.61 lbm (TMS 88.97 -> 81.87 lbm; the steady-sized TMS exceeds the 140 degF driver limit for 549 s
in the climbs, peak 156.3 degF: the TOC design point has the puller fan on, the mission climbs
with it off (+13.3 degF; fan on in the climbs: 143.0), and the climb below TOC is hotter at the
same heat (+2.6 degF; climbs at the TOC ambient with the fan on: 139.5)), motor loops +21 % (heat
fraction 1.21), battery loop -26 % (0.74); h = 0.5: 53.57 -> 45.93 lbm. SLSQP ~30 iterations,
10-45 s; one model evaluation ~1.4 s, one totals solve ~0.2 s.
"""

from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import openmdao.api as om

from ...atmosphere import isa
from ...config import Config
from ...dynamic.mission import (
    LOOP_LOADS,
    DynamicMission,
    DynamicThermalMission,
    LoopSizing,
    SizedDesign,
    ThermalMissionHistory,
    build_history,
    simulate_with_thermostat,
    time_above,
)
from ...limits import MOTOR_LOOP, battery_loop_limits
from ...tms.cooling_loop import CoolingLoopDesign
from ...tms.full_cost import AirDuctMass, CoolantInventoryMass, CoolingAirDrag, FanMass
from ...tms.tms import DESIGN_TO_OFF_DESIGN
from ...vehicle.cooling_drag_power import DragShaftPower
from ...vehicle.rotor_calibration import CALIBRATION_POINTS
from .components import TMSWeightCost, baseline_design, best_feasible_iterate
from .problems import TMS_DESIGN_VARS

__all__ = [
    "DesignHeatScale",
    "ResidenceMass",
    "SmoothTimeAbove",
    "TMSBatteryPower",
    "TransientData",
    "TransientTMSModel",
    "build_transient_problem",
    "evaluate",
    "optimize_transient",
    "run_transient",
    "transient_sized_design",
    "design_config",
    "cold_day_check",
    "exhaust_delta_t_upper",
    "TRANSIENT_VARS",
    "LOOPS",
    "KS_KEYS",
]

LOOPS = ("motor", "battery")
_DEG_F = 459.67
#: heat-fraction design variable per loop: (name, lower, upper, units, ref0, ref)
HEAT_VARS = tuple((f"heat_fraction_{lp}", 0.2, 2.0, None, 0.0, 1.0) for lp in LOOPS)
#: all design variables of the transient problem: the heat fractions and TMS_DESIGN_VARS, the fan
#: pressure ratio's lower bound raised to 1.01 (below it the hover fan cannot push the sized nozzle's
#: air through the HX at V = 0: no exhaust flow)
TRANSIENT_VARS = HEAT_VARS + tuple(
    (n, max(lo, 1.01) if n.startswith("fan_pressure_ratio") else lo, hi, u, r0, r)
    for n, lo, hi, u, r0, r in TMS_DESIGN_VARS
)
#: the KS-aggregated limits (driver exit; motor exit = the motor loop's hottest coolant; battery exit)
KS_KEYS = ("driver", "motor", "battery")


# ---- components ------------------------------------------------------------------------------------


class DesignHeatScale(om.ExplicitComponent):
    """Design heat loads of a loop: ``<load>_heat = fraction * <load>_heat_ref``.

    Inputs: ``fraction`` (-), ``<load>_heat_ref`` (kW).  Outputs: ``<load>_heat`` (kW).
    Options: ``loads`` (tuple of load names).
    """

    def initialize(self):
        self.options.declare("loads", types=tuple)

    def setup(self):
        self.add_input("fraction", val=1.0)
        for ld in self.options["loads"]:
            self.add_input(f"{ld}_heat_ref", val=1.0, units="kW")
            self.add_output(f"{ld}_heat", val=1.0, units="kW")
            self.declare_partials(f"{ld}_heat", ["fraction", f"{ld}_heat_ref"])

    def compute(self, inputs, outputs):
        for ld in self.options["loads"]:
            outputs[f"{ld}_heat"] = inputs["fraction"] * inputs[f"{ld}_heat_ref"]

    def compute_partials(self, inputs, J):
        for ld in self.options["loads"]:
            J[f"{ld}_heat", "fraction"] = inputs[f"{ld}_heat_ref"]
            J[f"{ld}_heat", f"{ld}_heat_ref"] = inputs["fraction"]


class ResidenceMass(om.ExplicitComponent):
    """Coolant inventory of a loop at every step: ``mass = residence_time * W_coolant`` (the dynamic
    mission's well-mixed inventory, ``thermal_mass.coolant_residence_time``).

    Inputs: ``W_coolant`` (lbm/s, design flow), ``residence_time`` (s).
    Outputs: ``mass`` (num_nodes, lbm).  Options: ``num_nodes``.
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("W_coolant", val=0.2, units="lbm/s")
        self.add_input("residence_time", val=20.0, units="s")
        self.add_output("mass", val=np.ones(nn), units="lbm")
        z = np.zeros(nn, dtype=int)
        self.declare_partials("mass", ["W_coolant", "residence_time"], rows=np.arange(nn), cols=z)

    def compute(self, inputs, outputs):
        outputs["mass"] = inputs["residence_time"] * inputs["W_coolant"] * np.ones(self.options["num_nodes"])

    def compute_partials(self, inputs, J):
        nn = self.options["num_nodes"]
        J["mass", "W_coolant"] = inputs["residence_time"] * np.ones(nn)
        J["mass", "residence_time"] = inputs["W_coolant"] * np.ones(nn)


class SmoothTimeAbove(om.ExplicitComponent):
    """Smoothed total time a temperature spends above a limit:
    ``time = sum_i dt_i s((T_i - limit + 3 w) / w)``, ``s(x) = 1 / (1 + exp(-x))`` (a step at the
    limit counts 0.95 of its length, one ``w`` below 0.88; well below 0).

    Inputs: ``T`` (num_nodes, degR), ``dt`` (num_nodes, s), ``limit`` (degR), ``width`` w (degR).
    Outputs: ``time`` (s).  Options: ``num_nodes``.
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("T", val=500.0 * np.ones(nn), units="degR")
        self.add_input("dt", val=np.ones(nn), units="s")
        self.add_input("limit", val=572.67, units="degR")
        self.add_input("width", val=0.5, units="degR")
        self.add_output("time", val=0.0, units="s")
        self.declare_partials("time", ["T", "dt", "limit", "width"])

    def _s(self, inputs):
        w = inputs["width"][0]
        if np.real(w) <= 0.0:
            raise om.AnalysisError(f"{self.msginfo}: width must be > 0")
        x = (inputs["T"] - inputs["limit"][0] + 3.0 * w) / w
        s = 0.5 * (1.0 + np.tanh(0.5 * x))  # the logistic, overflow-free
        return x, s, s * (1.0 - s), w

    def compute(self, inputs, outputs):
        _x, s, _d, _w = self._s(inputs)
        outputs["time"] = np.sum(inputs["dt"] * s)

    def compute_partials(self, inputs, J):
        x, s, ds, w = self._s(inputs)
        dt = inputs["dt"]
        J["time", "T"] = dt * ds / w
        J["time", "dt"] = s
        J["time", "limit"] = -np.sum(dt * ds) / w
        # dx/dw = (3 w - (T - limit + 3 w)) / w^2 = 3/w - x/w
        J["time", "width"] = np.sum(dt * ds * (3.0 / w - x / w))


class TMSBatteryPower(om.ExplicitComponent):
    """Battery power the TMS costs at every step: pumps + fans of all loops + the battery's share of
    the cooling-drag shaft power: ``power = sum_loops count * power_draw + share * drag_power``.

    Inputs (num_nodes): ``<loop>_power`` (kW, one loop), ``drag_power`` (hp, all loops),
    ``battery_share`` (-).  Outputs: ``power`` (num_nodes, kW).
    Options: ``num_nodes``, ``loops`` ((name, count), ...).
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int, lower=1)
        self.options.declare("loops", types=tuple)

    _KW_PER_HP = 0.745699872

    def setup(self):
        nn = self.options["num_nodes"]
        ar = np.arange(nn)
        self.add_output("power", val=np.zeros(nn), units="kW")
        for lp, n in self.options["loops"]:
            self.add_input(f"{lp}_power", val=np.zeros(nn), units="kW")
            self.declare_partials("power", f"{lp}_power", rows=ar, cols=ar, val=float(n))
        self.add_input("drag_power", val=np.zeros(nn), units="hp")
        self.add_input("battery_share", val=np.ones(nn))
        self.declare_partials("power", ["drag_power", "battery_share"], rows=ar, cols=ar)

    def compute(self, inputs, outputs):
        outputs["power"] = (
            sum(n * inputs[f"{lp}_power"] for lp, n in self.options["loops"])
            + inputs["battery_share"] * inputs["drag_power"] * self._KW_PER_HP
        )

    def compute_partials(self, inputs, J):
        J["power", "drag_power"] = inputs["battery_share"] * self._KW_PER_HP
        J["power", "battery_share"] = inputs["drag_power"] * self._KW_PER_HP


# ---- data of a steady design -----------------------------------------------------------------------


@dataclass
class TransientData:
    """What the transient sizing needs from a converged steady design (full TMS accounting)."""

    design: SizedDesign
    design_heat_kW: dict  # loop -> {load: kW at the actual electrical size}
    rotor_efficiency: np.ndarray  # the rotor calibration's (hover, climb, cruise) factors
    battery_share: dict  # node -> battery share of the shaft power
    steady_counted_mass_lbm: float  # the steady system's counted TMS mass (HX + pumps)
    steady_full_mass_lbm: float  # ... its fans + ducts + coolant
    steady_range_nmi: float
    extras: dict = field(default_factory=dict)

    @classmethod
    def from_model(cls, model, arch) -> TransientData:
        """The sized design's data for the transient problem, read from a solved ``QuadrotorModel``."""
        design = SizedDesign.from_model(model, arch)
        p = model.problem()
        g = lambda n, u=None: np.asarray(p.get_val(n, units=u), float).ravel()  # noqa: E731
        size = float(g("electric_share.size_fraction")[0])
        heat = {
            "motor": {ld: size * float(g(f"tms.{ld}_heat_design", "kW")[0]) for ld, _p in MOTOR_LOOP},
            "battery": {"battery": size * float(g("tms.battery_heat_design", "kW")[0])},
        }
        names = p.model.profile.node_names
        share = dict(zip(names, g("battery_share")))
        full = float(g("tms_full_mass.mass", "lbm")[0]) if model.config.get("tms.cost_accounting") == "full" else 0.0
        return cls(
            design=design,
            design_heat_kW=heat,
            rotor_efficiency=g("rotor.efficiency"),
            battery_share=share,
            steady_counted_mass_lbm=float(g("tms_counted.mass", "lbm")[0]),
            steady_full_mass_lbm=full,
            steady_range_nmi=float(g("range.range", "nmi")[0]),
        )


# ---- the model -------------------------------------------------------------------------------------


class TransientTMSModel(om.Group):
    """The transient TMS sizing model (module docstring).

    Options: ``data`` (:class:`TransientData`), ``history`` (:class:`ThermalMissionHistory`, the
    sizing day's), ``config`` (Config).
    """

    def initialize(self):
        self.options.declare("data", types=TransientData)
        self.options.declare("history", types=ThermalMissionHistory)
        self.options.declare("config", default=None, types=(Config, type(None)))

    def setup(self):
        cfg = self.options["config"] or Config()
        data, h = self.options["data"], self.options["history"]
        nn = h.num_nodes
        n_rot = float(data.design.n_rotors)
        counts = {"motor": n_rot, "battery": 1.0}
        z = np.zeros(nn, dtype=int)

        dv = self.add_subsystem("design", om.IndepVarComp(), promotes=["*"])
        for name, *_r in HEAT_VARS:
            dv.add_output(name, 1.0)
        for name, (val, units) in baseline_design(cfg, 0.5).items():
            if name != "h":
                dv.add_output(name, val, units=units)
        cond = self.add_subsystem("conditions", om.IndepVarComp())
        cond.add_output("dt", h.dt, units="s")
        cond.add_output("T_amb", h.T_amb, units="degR")
        cond.add_output("P_amb", h.P_amb, units="psi")
        cond.add_output("V", h.V_kn, units="kn")
        cond.add_output("fan_on", h.fan_on)
        cond.add_output("battery_share", np.array([data.battery_share[nd] for nd in h.node]))

        _T, P_d, rho_d, _a = isa(cfg.value("design.altitude", "ft"), cfg.value("design.tms_delta_isa", "degR"))
        loads = {
            "motor": (MOTOR_LOOP, MOTOR_LOOP, "tms.motor_loop_pump_inlet_temperature"),
            "battery": (
                battery_loop_limits(cfg, True),
                battery_loop_limits(cfg, False),
                "tms.battery_loop_pump_inlet_temperature",
            ),
        }
        for lp in LOOPS:
            dloads, _ol, path = loads[lp]
            names = tuple(ld for ld, _p in dloads)
            self.add_subsystem(f"{lp}_heat", DesignHeatScale(loads=names))
            self.connect(f"heat_fraction_{lp}", f"{lp}_heat.fraction")
            for ld in names:
                self.set_input_defaults(f"{lp}_heat.{ld}_heat_ref", data.design_heat_kW[lp][ld], units="kW")
            self.add_subsystem(f"{lp}_design", CoolingLoopDesign(loads=dloads, config=cfg, pump_inlet_path=path))
            for ld in names:
                self.connect(f"{lp}_heat.{ld}_heat", f"{lp}_design.{ld}_heat")
            self.set_input_defaults(f"{lp}_design.P_amb", float(P_d), units="psi")
            self.set_input_defaults(f"{lp}_design.V", cfg.value("design.speed", "kn"), units="kn")
            self.connect(f"exhaust_delta_t_{lp}", f"{lp}_design.exhaust_delta_t")
            self.connect(f"fan_pressure_ratio_{lp}", f"{lp}_design.fan_pressure_ratio")
            self.connect(f"T_pump_in_{lp}_design", f"{lp}_design.T_pump_in")
            self.add_subsystem(f"{lp}_inventory", ResidenceMass(num_nodes=nn))
            self.connect(f"{lp}_design.W_coolant", f"{lp}_inventory.W_coolant")
            self.set_input_defaults(
                f"{lp}_inventory.residence_time", cfg.value("thermal_mass.coolant_residence_time", "s"), units="s"
            )

        self.add_subsystem("mission", DynamicThermalMission(num_nodes=nn, loops=LOOPS, config=cfg))
        for k in ("dt", "T_amb", "P_amb", "V", "fan_on"):
            self.connect(f"conditions.{k}", f"mission.{k}")
        for lp in LOOPS:
            ml = f"mission.{lp}_loop"
            for tgt, src in DESIGN_TO_OFF_DESIGN:
                self.connect(f"{lp}_design.{src}", f"{ml}.{tgt}", src_indices=z)
            last = loads[lp][0][-1][0]
            self.connect(f"{lp}_design.T_{last}_out", f"{ml}.T1_des", src_indices=z)
            self.connect(f"fan_pressure_ratio_{lp}", f"{ml}.fan_pressure_ratio", src_indices=z)
            self.connect(f"{lp}_inventory.mass", f"{ml}.coolant_mass")

        # full TMS costs (tms/full_cost.py, the same correlations and config as tms/full_accounting.py)
        t = "tms."
        parts = []
        for lp in LOOPS:
            n = counts[lp]
            self.add_subsystem(f"{lp}_fan", FanMass(count=n))
            self.add_subsystem(f"{lp}_duct", AirDuctMass(count=n))
            self.add_subsystem(f"{lp}_coolant", CoolantInventoryMass(count=n))
            self.connect(f"{lp}_design.fan.power_draw", f"{lp}_fan.fan_power")
            self.connect(f"{lp}_design.W_air", f"{lp}_duct.W_air")
            self.connect(f"{lp}_design.V_hx", f"{lp}_coolant.V_hx")
            self.connect(f"{lp}_design.W_coolant", f"{lp}_coolant.W_coolant")
            self.connect(f"{lp}_design.coolant_props.rho", f"{lp}_coolant.rho")
            self.set_input_defaults(f"{lp}_duct.rho", float(rho_d), units="slug/ft**3")
            for name, cpath in (
                (f"{lp}_fan.specific_power", "fan_specific_power"),
                (f"{lp}_duct.wall_areal_density", "air_duct_wall_areal_density"),
                (f"{lp}_duct.length_ratio", "air_duct_length_ratio"),
                (f"{lp}_duct.duct_velocity", "air_duct_velocity"),
                (f"{lp}_coolant.volume_fraction", "hx_coolant_volume_fraction"),
                (f"{lp}_coolant.line_length", "coolant_line_length"),
                (f"{lp}_coolant.line_velocity", "coolant_line_velocity"),
            ):
                self.set_input_defaults(name, cfg.value(t + cpath), units=cfg.units(t + cpath))
            self.add_subsystem(f"{lp}_drag", CoolingAirDrag(num_nodes=nn, count=n))
            self.connect(f"mission.{lp}_loop.W_air", f"{lp}_drag.W_air")
            self.connect(f"mission.{lp}_loop.fan.Pt_out", f"{lp}_drag.Pt")
            self.connect(f"mission.{lp}_loop.fan.Tt_out", f"{lp}_drag.Tt")
            self.connect("conditions.P_amb", f"{lp}_drag.P_amb")
            self.connect("conditions.V", f"{lp}_drag.V")
            parts += [
                (f"{lp}_hx_pump", f"{lp}_design.mass", n),
                (f"{lp}_fan", f"{lp}_fan.mass", 1.0),
                (f"{lp}_duct", f"{lp}_duct.mass", 1.0),
                (f"{lp}_coolant", f"{lp}_coolant.mass", 1.0),
            ]
        self.add_subsystem(
            "hardware",
            om.AddSubtractComp(
                "mass", [f"{k}_mass" for k, _s, _n in parts], units="lbm", scaling_factors=[c for _k, _s, c in parts]
            ),
        )
        for k, src, _n in parts:
            self.connect(src, f"hardware.{k}_mass")
        self.add_subsystem("drag", om.AddSubtractComp("drag", [f"{lp}_drag" for lp in LOOPS], vec_size=nn, units="lbf"))
        for lp in LOOPS:
            self.connect(f"{lp}_drag.drag", f"drag.{lp}_drag")
        hover = CALIBRATION_POINTS.index("hover")
        self.add_subsystem("drag_power", DragShaftPower(num_nodes=nn, kind_index=(hover,) * nn))
        self.connect("drag.drag", "drag_power.drag")
        self.connect("conditions.V", "drag_power.V")
        self.set_input_defaults("drag_power.efficiency", np.asarray(data.rotor_efficiency, float))
        self.add_subsystem("battery_power", TMSBatteryPower(num_nodes=nn, loops=tuple(counts.items())))
        for lp in LOOPS:
            self.connect(f"mission.{lp}_loop.power_draw", f"battery_power.{lp}_power")
        self.connect("drag_power.power", "battery_power.drag_power")
        self.connect("conditions.battery_share", "battery_power.battery_share")
        self.add_subsystem("tms_cost", TMSWeightCost(num_nodes=nn, segment_nodes=np.arange(nn)))
        self.connect("hardware.mass", "tms_cost.tms_mass")
        self.connect("battery_power.power", "tms_cost.tms_power")
        self.connect("conditions.dt", "tms_cost.segment_time")
        self.set_input_defaults(
            "tms_cost.battery_specific_energy",
            cfg.value("electrical.battery_specific_energy", "W*h/kg"),
            units="W*h/kg",
        )
        self.set_input_defaults("tms_cost.battery_usable_fraction", cfg.value("mission.battery_usable_fraction"))

        # limits in time (KS over the steps, degR)
        lim = {
            k: cfg.value(f"limits.{k}", "degR")
            for k in ("driver", "motor", "coolant", "battery_short_term", "battery_continuous")
        }
        rho = cfg.value("thermal_mass.ks_rho", "1/degR")
        self._ks = (
            ("driver", "mission.motor_loop.T_driver_out", lim["driver"]),
            ("motor", "mission.motor_loop.T_motor_out", min(lim["motor"], lim["coolant"])),
            ("battery", "mission.battery_loop.T_battery_out", min(lim["battery_short_term"], lim["coolant"])),
        )
        for key, src, L in self._ks:
            self.add_subsystem(f"ks_{key}", om.KSComp(width=nn, upper=L, rho=rho, units="degR"))
            self.connect(src, f"ks_{key}.g")
        self.add_subsystem("battery_time_above", SmoothTimeAbove(num_nodes=nn))
        self.connect("mission.battery_loop.T_battery_out", "battery_time_above.T")
        self.connect("conditions.dt", "battery_time_above.dt")
        self.set_input_defaults("battery_time_above.limit", lim["battery_continuous"], units="degR")
        self.set_input_defaults(
            "battery_time_above.width", cfg.value("thermal_mass.time_above_width", "degR"), units="degR"
        )


def _init_states(p: om.Problem, data: TransientData, h: ThermalMissionHistory, cfg: Config) -> None:
    """Thermal masses, cp, heat loads and initial states of the mission's loops (as DynamicMission)."""
    nn = h.num_nodes
    tm = "thermal_mass."
    mass = {
        "driver": data.design.driver_mass_lbm,
        "motor": data.design.motor_mass_lbm,
        "battery": data.design.battery_mass_lbm,
    }
    T0 = h.T_ground + cfg.value(tm + "initial_temperature_offset", "degR")
    for lp in LOOPS:
        ml = f"mission.{lp}_loop."
        p.set_val(ml + "bypass", np.zeros(nn))
        p.set_val(ml + "T_pump_in_init", T0, units="degR")
        for ld, _p in LOOP_LOADS[lp](cfg):
            p.set_val(ml + f"{ld}_thermal_mass", np.full(nn, mass[ld]), units="lbm")
            p.set_val(
                ml + f"{ld}_cp",
                np.full(nn, cfg.value(tm + f"{ld}_specific_heat", "Btu/(lbm*degR)")),
                units="Btu/(lbm*degR)",
            )
            p.set_val(ml + f"{ld}_loss", h.heat_kW[ld], units="kW")
            p.set_val(ml + f"T_{ld}_surface_init", T0, units="degR")


#: share of the room between the loop's lowest design limit and the TMS design ambient that the
#: design exhaust air temperature rise may take (its upper bound; above ~0.95 the design HX
#: effectiveness reaches 1 and the sizing has no solution, a trial point SLSQP otherwise visits)
EXHAUST_ROOM_SHARE = 0.75


def exhaust_delta_t_upper(cfg: Config, loop: str) -> float:
    """Upper bound of ``exhaust_delta_t_<loop>`` (degR): ``EXHAUST_ROOM_SHARE`` x (the loop's lowest
    design limit - the TMS design ambient)."""
    loads = MOTOR_LOOP if loop == "motor" else battery_loop_limits(cfg, True)
    hot = min([cfg.value(path, "degR") for _ld, path in loads] + [cfg.value("limits.coolant", "degR")])
    T_d = float(isa(cfg.value("design.altitude", "ft"), cfg.value("design.tms_delta_isa", "degR"))[0])
    return EXHAUST_ROOM_SHARE * (hot - T_d)


def build_transient_problem(
    data: TransientData,
    cfg: Config,
    delta_isa: float | None = None,
    time_step: float | None = None,
    driver: bool = False,
    maxiter: int = 60,
    force_alloc_complex: bool = False,
) -> om.Problem:
    """The set-up transient sizing Problem on the day ISA + ``delta_isa`` (default the TMS sizing day
    ``design.tms_delta_isa``) with steps no longer than ``time_step`` (default
    ``thermal_mass.time_step``); ``driver``: with SLSQP, design variables, constraints, objective."""
    dT = cfg.value("design.tms_delta_isa", "degR") if delta_isa is None else float(delta_isa)
    h = build_history(data.design, cfg, dT, time_step)
    p = om.Problem(TransientTMSModel(data=data, history=h, config=cfg), reports=False)
    if driver:
        p.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", maxiter=maxiter, tol=1e-6, disp=False)
        for name, lo, hi, units, ref0, ref in TRANSIENT_VARS:
            if name.startswith("exhaust_delta_t_"):
                hi = min(hi, exhaust_delta_t_upper(cfg, name[len("exhaust_delta_t_") :]))
            p.model.add_design_var(name, lower=lo, upper=hi, units=units, ref0=ref0, ref=ref)
        p.model.add_objective("tms_cost.total", ref=50.0)
        for key in KS_KEYS:
            p.model.add_constraint(f"ks_{key}.KS", upper=0.0, ref=10.0)
        p.model.add_constraint(
            "battery_time_above.time", upper=cfg.value("thermal_mass.battery_short_term_duration", "s"), ref=600.0
        )
    p.setup(mode="auto", force_alloc_complex=force_alloc_complex)
    _init_states(p, data, h, cfg)
    return p


def design_values(p: om.Problem) -> dict:
    """The design variables' values (their driver units)."""
    return {
        name: float(np.asarray(p.get_val(name, units=units)).ravel()[0])
        for name, _lo, _hi, units, _r0, _r in TRANSIENT_VARS
    }


def set_design(p: om.Problem, x: dict) -> None:
    units = {name: u for name, _lo, _hi, u, _r0, _r in TRANSIENT_VARS}
    for k, v in x.items():
        p.set_val(k, v, units=units[k])


def evaluate(p: om.Problem, cfg: Config) -> dict:
    """Weight, cost and every limit's peak and time beyond it (exact, per step) of the solved ``p``."""
    h = p.model.options["history"]
    g = lambda n, u=None: np.asarray(p.get_val(n, units=u), float).ravel()  # noqa: E731
    F = lambda n: g(n, "degR") - _DEG_F  # noqa: E731
    lim = cfg.limits
    dt = h.dt
    cols = {
        "driver": (F("mission.motor_loop.T_driver_out"), lim.driver),
        "motor": (F("mission.motor_loop.T_motor_out"), lim.motor),
        "motor_coolant_max": (F("mission.motor_loop.T_motor_out"), lim.coolant),
        "battery_continuous": (F("mission.battery_loop.T_battery_out"), lim.battery_continuous),
        "battery_short_term": (F("mission.battery_loop.T_battery_out"), lim.battery_short_term),
        "battery_coolant_max": (F("mission.battery_loop.T_battery_out"), lim.coolant),
    }
    short = cfg.value("thermal_mass.battery_short_term_duration", "s")
    limits = {}
    for key, (col, L) in cols.items():
        tot, longest = time_above(col, L, dt)
        ok = longest < short if key == "battery_continuous" else tot == 0.0
        i = int(np.argmax(col))
        limits[key] = {
            "limit_degF": L,
            "peak_degF": float(col[i]),
            "peak_at_s": float(h.t[i]),
            "peak_segment": h.label[i],
            "time_beyond_s": tot,
            "longest_beyond_s": longest,
            "ok": bool(ok),
        }
    parts = {k: float(g(f"{k}.mass", "lbm")[0]) for lp in LOOPS for k in (f"{lp}_fan", f"{lp}_duct", f"{lp}_coolant")}
    n_rot = float(p.model.options["data"].design.n_rotors)
    parts["motor_hx_pump"] = n_rot * float(g("motor_design.mass", "lbm")[0])
    parts["battery_hx_pump"] = float(g("battery_design.mass", "lbm")[0])
    sizing = {
        lp: {
            "W_coolant_lbm_s": float(g(f"{lp}_design.W_coolant", "lbm/s")[0]),
            "V_hx_ft3": float(g(f"{lp}_design.V_hx", "ft**3")[0]),
            "A_nozzle_in2": float(g(f"{lp}_design.A_nozzle", "inch**2")[0]),
            "W_air_design_lbm_s": float(g(f"{lp}_design.W_air", "lbm/s")[0]),
        }
        for lp in LOOPS
    }
    return {
        "design": design_values(p),
        "tms_mass_lbm": float(g("hardware.mass", "lbm")[0]),
        "energy_kWh": float(g("tms_cost.energy", "kW*h")[0]),
        "energy_battery_mass_lbm": float(g("tms_cost.storage_mass", "lbm")[0]),
        "tms_cost_lbm": float(g("tms_cost.total", "lbm")[0]),
        "mass_parts_lbm": parts,
        "sizing": sizing,
        "ks_margin_degR": {k: -float(g(f"ks_{k}.KS")[0]) for k in KS_KEYS},
        "battery_smooth_time_above_s": float(g("battery_time_above.time", "s")[0]),
        "limits": limits,
        "all_ok": all(v["ok"] for v in limits.values()),
        "steps": h.num_nodes,
        "max_step_s": float(np.max(dt)),
        "delta_isa_degR": h.delta_isa_degR,
    }


def series(p: om.Problem) -> dict:
    """Time histories (degF) of the solved ``p`` for plots."""
    h = p.model.options["history"]
    g = lambda n: np.asarray(p.get_val(n, units="degR"), float).ravel() - _DEG_F  # noqa: E731
    return {
        "t_min": h.t / 60.0,
        "driver_out": g("mission.motor_loop.T_driver_out"),
        "motor_out": g("mission.motor_loop.T_motor_out"),
        "battery_out": g("mission.battery_loop.T_battery_out"),
        "T_amb": h.T_amb - _DEG_F,
    }


def optimize_transient(
    data: TransientData,
    cfg: Config,
    time_step: float | None = None,
    maxiter: int = 60,
    start: dict | None = None,
    restarts: int = 2,
) -> tuple[om.Problem, dict]:
    """Solve the transient sizing problem (SLSQP) from ``start`` (default: the steady rules); returns
    the Problem (at the optimum) and a summary. A run that fails (an ``AnalysisError`` at a trial
    point, e.g. a design HX effectiveness >= 1) is restarted, up to ``restarts`` times, from its best
    feasible recorded iterate."""
    import os
    import tempfile

    tmp = tempfile.mkdtemp(prefix="qe_transient_")
    t0 = time.perf_counter()
    x, tries, nit = start, [], 0
    for attempt in range(restarts + 1):
        p = build_transient_problem(data, cfg, time_step=time_step, driver=True, maxiter=maxiter)
        if x:
            set_design(p, x)
        rec = os.path.join(tmp, f"run{attempt}.sql")
        p.driver.add_recorder(om.SqliteRecorder(rec))
        try:
            dres = p.run_driver()
            sres = getattr(p.driver, "_scipy_optimize_result", None)
            ok = bool(dres.success) and (sres is None or bool(sres.success))
            nit += int(getattr(sres, "nit", 0) or 0)
            msg = str(getattr(sres, "message", "")) or ("converged" if ok else "failed")
        except om.AnalysisError as err:
            ok, msg = False, f"AnalysisError: {str(err).splitlines()[-1][:160]}"
        tries.append(msg)
        if ok:
            break
        p.driver.cleanup()
        best = best_feasible_iterate(rec, p, tol=1e-5)
        if best is None:
            break
        x = best[0]
    import shutil

    p.driver.cleanup()  # closes the recorder
    shutil.rmtree(tmp, ignore_errors=True)  # the recorded iterates were only needed for the restarts
    if not ok and x:
        set_design(p, x)
    wall = time.perf_counter() - t0
    p.run_model()
    res = evaluate(p, cfg)
    res.update({"success": ok, "message": msg, "attempts": tries, "optimizer_wall_s": wall, "iterations": nit})
    return p, res


def transient_sized_design(p: om.Problem) -> SizedDesign:
    """The design of the solved transient problem ``p`` as a :class:`SizedDesign` (the same steady
    design, its loops re-sized): fly it with :class:`~quadrotor_eap.dynamic.mission.DynamicMission`
    or :func:`~quadrotor_eap.dynamic.mission.simulate_with_thermostat` (with a Config whose
    ``tms.fan_pressure_ratio`` is the optimum's, see :func:`design_config`)."""
    data = p.model.options["data"]
    cfg = p.model.options["config"] or Config()
    loops = {lp: LoopSizing.from_problem(p, f"{lp}_design", LOOP_LOADS[lp](cfg)[-1][0]) for lp in LOOPS}
    return dataclasses.replace(data.design, loops=loops)


def design_config(p: om.Problem, cfg: Config) -> Config:
    """``cfg`` with the optimum's fan pressure ratio (``tms.fan_pressure_ratio``, one value for every
    loop: raises if the loops' differ)."""
    pr = {lp: float(np.asarray(p.get_val(f"fan_pressure_ratio_{lp}")).ravel()[0]) for lp in LOOPS}
    if abs(pr["motor"] - pr["battery"]) > 1e-9:
        raise ValueError(f"design_config: the loops' fan pressure ratios differ ({pr}); tms.fan_pressure_ratio is one")
    return cfg.with_overrides({"tms": {"fan_pressure_ratio": pr["motor"]}})


def cold_day_check(p: om.Problem, cfg: Config) -> dict:
    """The solved design of ``p`` on the cold day (``thermal_mass.cold_day_delta_isa``), without and
    with the on/off coolant bypass thermostat: the lowest coolant and driver-exit temperatures against
    the freezing point and the driver minimum (a check: the thermostat schedule is discrete)."""
    design = transient_sized_design(p)
    try:
        c = design_config(p, cfg)
    except ValueError as err:
        return {"skipped": str(err)}
    dT = c.value("thermal_mass.cold_day_delta_isa", "degR")
    out = {}
    plain = DynamicMission(design, c, dT, day="cold").run()
    bypassed, passes, ok = simulate_with_thermostat(design, c, dT, day="cold + bypass")
    for case, res in (("cold", plain), ("cold + bypass", bypassed)):
        out[case] = {
            k: {"limit_degF": v["limit_degF"], "min_degF": v["min_degF"], "time_beyond_s": v["time_s"], "ok": v["ok"]}
            for k, v in res.limits.items()
            if "min_degF" in v
        }
    out["cold + bypass"]["thermostat"] = {"passes": passes, "converged": ok}
    return out


def _with_design(data: TransientData, cfg: Config, x: dict, delta_isa: float | None, time_step=None) -> om.Problem:
    """The transient problem on the day ISA + ``delta_isa`` solved at the design ``x``."""
    p = build_transient_problem(data, cfg, delta_isa=delta_isa, time_step=time_step)
    set_design(p, x)
    p.run_model()
    return p


def run_transient(
    configurations=("all-electric", "h=0.5"),
    cfg: Config | None = None,
    json_path=None,
    out_dir=None,
    time_steps=(),
    maxiter: int = 60,
    verbose: bool = False,
    cold_day: bool = True,
) -> dict:
    """For each configuration: the steady-sized TMS (heat fraction 1 and the paper's design choices)
    and the transient-sized optimum, both flown on the sizing day (ISA + design.tms_delta_isa) and the
    mission day (mission.delta_isa); ``time_steps``: re-solve the optimum at these steps (s);
    ``cold_day``: also fly both on the cold day with the bypass thermostat (:func:`cold_day_check`)."""
    from ..runner import QuadrotorModel
    from .architecture import full_config

    cfg = full_config(cfg)
    model = QuadrotorModel(cfg)
    out = {"configurations": {}, "time_step_s": cfg.value("thermal_mass.time_step", "s")}
    for name in configurations:
        t0 = time.perf_counter()
        data = TransientData.from_model(model, name)
        p_opt, opt = optimize_transient(data, cfg, maxiter=maxiter)
        x_opt = opt["design"]
        p_st = build_transient_problem(data, cfg)
        p_st.run_model()
        steady = evaluate(p_st, cfg)
        mday = cfg.value("mission.delta_isa", "degR")
        steady_m = evaluate(_with_design(data, cfg, steady["design"], mday), cfg)
        opt_m = evaluate(_with_design(data, cfg, x_opt, mday), cfg)
        rec = {
            "steady_sized": {"sizing_day": steady, "mission_day": steady_m},
            "transient_sized": {"sizing_day": opt, "mission_day": opt_m},
            "steady_system_counted_mass_lbm": data.steady_counted_mass_lbm,
            "steady_system_full_mass_lbm": data.steady_full_mass_lbm,
            "steady_range_nmi": data.steady_range_nmi,
        }
        rec["range_gain"] = _range_gain(
            model, name, data.steady_counted_mass_lbm, steady["tms_cost_lbm"] - opt["tms_cost_lbm"]
        )
        if cold_day:
            rec["cold_day"] = {"steady_sized": cold_day_check(p_st, cfg), "transient_sized": cold_day_check(p_opt, cfg)}
        conv = []
        for dt in time_steps:
            tc = time.perf_counter()
            _p, r = optimize_transient(data, cfg, time_step=dt, maxiter=maxiter, start=x_opt)
            conv.append(
                {
                    "time_step_s": dt,
                    "steps": r["steps"],
                    "tms_mass_lbm": r["tms_mass_lbm"],
                    "tms_cost_lbm": r["tms_cost_lbm"],
                    "design": r["design"],
                    "success": r["success"],
                    "peaks_degF": {k: v["peak_degF"] for k, v in r["limits"].items()},
                    "wall_s": time.perf_counter() - tc,
                }
            )
        rec["time_step_convergence"] = conv
        rec["wall_s"] = time.perf_counter() - t0
        rec["_series"] = {"steady": series(p_st), "transient": series(p_opt)}
        out["configurations"][name] = rec
        if verbose:
            print(summary_lines(name, rec))
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        out["figure"] = str(Path(out_dir) / "transient_tms.png")
        plot(out, out["figure"], cfg)
    for rec in out["configurations"].values():
        rec.pop("_series", None)
    out["success"] = all(
        r["transient_sized"]["sizing_day"]["success"]
        and r["transient_sized"]["sizing_day"]["all_ok"]
        and r["transient_sized"]["mission_day"]["all_ok"]
        for r in out["configurations"].values()
    )
    if json_path is not None:
        Path(json_path).write_text(json.dumps(out, indent=1, default=float))
    return out


def _range_gain(model, arch, counted_mass_lbm: float, cost_saved_lbm: float) -> dict:
    """First-order range gain of a TMS ``cost_saved_lbm`` lighter: d(range)/d(TMS weight) of the steady
    system (``tms_weight_factor`` 0.9 vs 1, it may not exceed 1; the closure is linear in the weight
    there) times the weight saved."""
    r1 = model.run(arch, inputs={"tms_weight_factor": 1.0}).range_nmi
    r09 = model.run(arch, inputs={"tms_weight_factor": 0.9}).range_nmi
    model.run(arch, inputs={"tms_weight_factor": 1.0})  # the set input persists in the Problem
    dR_dm = (r1 - r09) / (0.1 * counted_mass_lbm)
    return {
        "d_range_d_tms_mass_nmi_per_lbm": dR_dm,
        "cost_saved_lbm": cost_saved_lbm,
        "range_gain_nmi": -dR_dm * cost_saved_lbm,
        "steady_range_nmi": r1,
        "method": "first order: d(range)/d(TMS weight) of the steady system x the full TMS cost saved",
    }


def summary_lines(name: str, rec: dict) -> str:
    L = [f"{name}:"]
    for lab, key in (("steady-sized", "steady_sized"), ("transient-sized", "transient_sized")):
        s = rec[key]["sizing_day"]
        L.append(
            f"  {lab}: TMS {s['tms_mass_lbm']:.2f} lbm, cost {s['tms_cost_lbm']:.2f} lbm "
            f"(energy {s['energy_battery_mass_lbm']:.2f} lbm), all limits {'met' if s['all_ok'] else 'NOT met'}"
        )
        for day in ("sizing_day", "mission_day"):
            lims = rec[key][day]["limits"]
            L.append(
                f"    {day}: "
                + "; ".join(
                    f"{k} {v['peak_degF']:.1f}/{v['limit_degF']:g} degF ({v['time_beyond_s']:.0f} s)"
                    for k, v in lims.items()
                )
            )
    L.append(f"  range gain {rec['range_gain']['range_gain_nmi']:+.2f} nmi")
    return "\n".join(L)


def plot(out: dict, path, cfg: Config) -> None:
    """Time histories of the transient optimum against the steady-sized TMS (sizing day)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    confs = list(out["configurations"])
    lim = cfg.limits
    panels = (
        ("driver exit", "driver_out", [lim.driver]),
        ("motor exit", "motor_out", [lim.motor]),
        ("battery exit", "battery_out", [lim.battery_continuous, lim.battery_short_term]),
    )
    fig, axes = plt.subplots(len(confs), 3, figsize=(14, 4 * len(confs)), squeeze=False)
    for r, name in enumerate(confs):
        s = out["configurations"][name]["_series"]
        for c, (ttl, col, lims) in enumerate(panels):
            ax = axes[r, c]
            for lab, ls in (("steady", "--"), ("transient", "-")):
                ax.plot(s[lab]["t_min"], s[lab][col], ls, label=f"{lab}-sized TMS")
            ax.plot(s["steady"]["t_min"], s["steady"]["T_amb"], color="0.6", lw=0.8, label="ambient")
            for L in lims:
                ax.axhline(L, color="k", lw=1.0, alpha=0.6)
            ax.set_title(f"{name}: {ttl} coolant", fontsize=10)
            ax.set_xlabel("mission time, min")
            ax.set_ylabel("degF")
            ax.grid(alpha=0.3)
        axes[r, 0].legend(fontsize=7)
    fig.suptitle("Transient-sized vs steady-sized TMS, TMS sizing day")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
