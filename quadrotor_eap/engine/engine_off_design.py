"""EngineOffDesign: fixed-geometry, constant-speed part-power operation of a sized turboshaft."""
from __future__ import annotations

import numpy as np
import openmdao.api as om

from ..config import Config
from . import _setup
from .combustor import Combustor
from .compressor import Compressor
from .compressor_map import CompressorMap
from .inlet import Inlet
from .load_match import LoadMatch
from .nozzle import Nozzle
from .shaft import Shaft
from .turbine import Turbine
from .turbine_map import TurbineMap
from ..guess import inputs_unchanged
#: bounds of the off-design unknowns (BoundsEnforceLS; also clip the computed initial guess)
PR_BOUNDS = (1.05, 30.0)
FAR_BOUNDS = (1e-5, 0.06)

#: design quantities an off-design instance takes (promoted input name, units); connect each from the
#: EngineDesign output named in DESIGN_SOURCES.
DESIGN_INPUTS = (("des_Tt2", "degR"), ("des_Pt2", "psi"), ("des_PR", None), ("des_T4", "degR"),
                 ("des_P4", "psi"), ("des_far", None), ("des_dh_is", "Btu/lbm"), ("des_eff_c", None),
                 ("des_eff_t", None), ("des_specific_power", "hp*s/lbm"), ("des_shaft_power", "hp"))
#: EngineDesign output (promoted, relative to the design group) feeding each design input
DESIGN_SOURCES = {"des_Tt2": "inlet.Tt", "des_Pt2": "inlet.Pt", "des_PR": "PR", "des_T4": "burner.Tt_out",
                  "des_P4": "burner.Pt_out", "des_far": "far", "des_dh_is": "turb.dh_is", "des_eff_c": "eff_c",
                  "des_eff_t": "eff_t", "des_specific_power": "specific_power",
                  "des_shaft_power": "shaft_power"}


def connect_design(model, design_path: str, off_design_path: str) -> None:
    """Connect the sized quantities of an EngineDesign at ``design_path`` to the EngineOffDesign at
    ``off_design_path`` (explicit design -> off-design connection, pyCycle style). ``des_PR`` and
    ``des_shaft_power`` correspond to design *inputs* (``PR``, ``shaft_power``), which OpenMDAO cannot
    connect input-to-input: the caller promotes both to one name (see tests/engine)."""
    for name, _ in DESIGN_INPUTS:
        src = DESIGN_SOURCES[name]
        if name in ("des_PR", "des_shaft_power"):
            continue
        model.connect(f"{design_path}.{src}", f"{off_design_path}.{name}")


class EngineOffDesign(om.Group):
    """Off-design operation of the sized turboshaft (fixed geometry, constant shaft speed).

    **Constant-speed model (stated):** the rotors turn at constant speed (paper Sec. III.A:
    collective pitch modulates thrust), so the single spool runs at constant mechanical speed and
    its corrected speed varies only with the compressor inlet temperature. Power is modulated by
    fuel flow (T4). The operating point follows single-shaft matching (Saravanamuttoo, Rogers &
    Cohen, *Gas Turbine Theory*, ch. 8): the compressor works on its constant-speed line
    (:class:`CompressorMap`, linearised speed line, quadratic efficiency fall-off), the turbine is
    choked (``W sqrt(T4)/P4`` = design, :class:`TurbineMap`) and its efficiency follows the
    blade-speed-ratio parabola, the exhaust sets the turbine exit pressure. At reduced power T4
    falls, the choked turbine swallows the same corrected flow at lower pressure ratio, and PSFC
    rises (the known poor part-load economy of constant-speed single-shaft engines).

    Newton unknowns (BalanceComp): compressor pressure ratio ``PR`` (turbine flow compatibility,
    ``flow_error = 0``) and fuel-air ratio ``far`` (demanded power, ``load_error = 0``, written
    per unit of design size in :class:`LoadMatch` so a zero-size engine stays regular). Air flow
    and fuel flow are explicit: ``W = shaft_power / specific_power``, ``fuel_flow = psfc *
    shaft_power``. One Newton over the group (DirectSolver; solve_subsystems=True with
    max_sub_solves=0: a single forward pass in flow order before the first residual, as in
    EngineDesign), BoundsEnforceLS (PR in (1.05, 30), far in (1e-5, 0.06)). Starting point
    computed from the demanded load (see ``guess_nonlinear``): the design PR and far on the first
    solve and whenever the load falls, a secant guess towards the design point when it rises.
    A zero-size engine (des_shaft_power = 0) must be given zero demand.

    **Power limit:** ``sizing_margin = t4_max - T4`` (degR) is an output; a negative value means
    the demanded power needs more than the allowed T4 at that condition (the point is solved, but
    is power-limited: the caller must constrain ``sizing_margin >= 0`` or reduce the demand).

    Inputs (promoted)
    -----------------
    shaft_power : demanded shaft power (vector, hp)
    T_amb, P_amb, V : ambient temperature (degR), pressure (psi), speed (kn) (vectors)
    N_rel : mechanical speed / design (vector, default 1)
    des_* : the design quantities in ``DESIGN_INPUTS`` (scalars, broadcast to every node)
    Configuration-set: ram_recovery, combustor_efficiency, combustor_pressure_loss, fuel_lhv,
    mechanical_efficiency, exhaust_pressure_ratio, T4_max, map coefficients, power_floor.

    Outputs (promoted)
    ------------------
    W (lbm/s), fuel_flow (lbm/h), psfc (lbm/h/hp), specific_power (hp*s/lbm), far, PR,
    heat_loss (kW), sizing_margin (degR), load (demanded power fraction), load_eff (fraction the
    cycle is matched at; = load above ~2 min_load, see LoadMatch: zero demand = engine off),
    stations as in EngineDesign.

    Options
    -------
    num_nodes : number of operating points
    config : Config (default: paper baseline)
    """

    def initialize(self):
        self.options.declare("num_nodes", default=1, types=int)
        self.options.declare("config", default=None, types=(Config, type(None)))

    def setup(self):
        nn = self.options["num_nodes"]
        cfg = self.options["config"] or Config()
        self.add_subsystem("inlet", Inlet(num_nodes=nn), promotes_inputs=["T_amb", "P_amb", "V", "ram_recovery"])
        self.add_subsystem("cmap", CompressorMap(num_nodes=nn),
                           promotes_inputs=["PR", "N_rel", ("speedline_slope", "compressor_speedline_slope"),
                                            ("speed_exponent", "compressor_speed_exponent"),
                                            ("loss_flow", "compressor_loss_flow"),
                                            ("loss_speed", "compressor_loss_speed")],
                           promotes_outputs=["W_rel", ("eff", "eff_c")])
        self.add_subsystem("comp", Compressor(num_nodes=nn), promotes_inputs=["PR", ("eff", "eff_c")])
        self.add_subsystem("burner", Combustor(num_nodes=nn),
                           promotes_inputs=["far", ("eff", "combustor_efficiency"),
                                            ("dPqP", "combustor_pressure_loss"), ("LHV", "fuel_lhv"),
                                            ("T4_max", "T4_max")],
                           promotes_outputs=["sizing_margin"])
        self.add_subsystem("tmap", TurbineMap(num_nodes=nn),
                           promotes_inputs=["far", "W_rel", ("P_back", "P_amb"), "exhaust_pressure_ratio", "N_rel",
                                            ("loss_velocity_ratio", "turbine_loss_velocity_ratio")],
                           promotes_outputs=[("eff", "eff_t")])
        self.add_subsystem("turb", Turbine(num_nodes=nn),
                           promotes_inputs=["far", ("P_back", "P_amb"), "exhaust_pressure_ratio", ("eff", "eff_t")])
        self.add_subsystem("nozzle", Nozzle(num_nodes=nn), promotes_inputs=["far", "P_amb"])
        self.add_subsystem("shaft", Shaft(num_nodes=nn),
                           promotes_inputs=["far", ("eff_mech", "mechanical_efficiency"), "shaft_power"],
                           promotes_outputs=["W", "psfc", "fuel_flow", "specific_power", "heat_loss"])
        self.add_subsystem("load", LoadMatch(num_nodes=nn),
                           promotes_inputs=["W_rel", "specific_power", "shaft_power", "power_floor", "min_load"],
                           promotes_outputs=["load", "load_eff"])
        bal = om.BalanceComp()
        bal.add_balance("PR", val=np.zeros(nn), lower=PR_BOUNDS[0], upper=PR_BOUNDS[1],
                        lhs_name="flow_error", rhs_val=0.0)
        bal.add_balance("far", val=np.zeros(nn), lower=FAR_BOUNDS[0], upper=FAR_BOUNDS[1],
                        lhs_name="load_error", rhs_val=0.0)
        self.add_subsystem("balance", bal, promotes_outputs=["PR", "far"])
        for a, b in (("inlet.Tt", "cmap.Tt_in"), ("inlet.Pt", "cmap.Pt_in"), ("inlet.Tt", "comp.Tt_in"),
                     ("inlet.Pt", "comp.Pt_in"), ("comp.Tt_out", "burner.Tt_in"),
                     ("comp.Pt_out", "burner.Pt_in"), ("burner.Tt_out", "tmap.Tt_in"),
                     ("burner.Pt_out", "tmap.Pt_in"), ("burner.Tt_out", "turb.Tt_in"),
                     ("burner.Pt_out", "turb.Pt_in"), ("turb.Tt_out", "nozzle.Tt_in"),
                     ("turb.Pt_out", "nozzle.Pt_in"), ("comp.work", "shaft.work_c"),
                     ("turb.work", "shaft.work_t"), ("tmap.flow_error", "balance.flow_error"),
                     ("load.load_error", "balance.load_error")):
            self.connect(a, b)
        # design quantities: scalars broadcast to every node
        zeros = np.zeros(nn, dtype=int)
        for sub, pairs in (("cmap", (("Tt_in_des", "des_Tt2"), ("Pt_in_des", "des_Pt2"), ("PR_des", "des_PR"),
                                     ("eff_des", "des_eff_c"))),
                           ("tmap", (("Tt_in_des", "des_T4"), ("Pt_in_des", "des_P4"), ("far_des", "des_far"),
                                     ("dh_is_des", "des_dh_is"), ("eff_des", "des_eff_t"))),
                           ("load", (("specific_power_des", "des_specific_power"),
                                     ("shaft_power_des", "des_shaft_power")))):
            for a, b in pairs:
                self.promotes(sub, inputs=[(a, b)], src_indices=zeros, src_shape=(1,))
        e = cfg.engine
        _setup.set_defaults(self, cfg, _setup.COMMON_INPUTS + (
            ("T4_max", "engine.t4_max"), ("compressor_speedline_slope", "engine.compressor_speedline_slope"),
            ("compressor_speed_exponent", "engine.compressor_speed_exponent"),
            ("compressor_loss_flow", "engine.compressor_loss_flow"),
            ("compressor_loss_speed", "engine.compressor_loss_speed"),
            ("turbine_loss_velocity_ratio", "engine.turbine_loss_velocity_ratio"),
            ("power_floor", "engine.power_floor"), ("min_load", "engine.min_load")), nn)
        self.set_input_defaults("N_rel", val=np.ones(nn))
        self.set_input_defaults("des_PR", val=e.pressure_ratio, src_shape=(1,))
        self.set_input_defaults("des_T4", val=e.t4_design, units="degR", src_shape=(1,))
        for name, units in DESIGN_INPUTS:
            if name not in ("des_PR", "des_T4"):
                self.set_input_defaults(name, units=units, src_shape=(1,))

        newton = self.nonlinear_solver = om.NewtonSolver(solve_subsystems=True, maxiter=30, iprint=-1,
                                                         atol=1e-10, rtol=1e-12, err_on_non_converge=True,
                                                         max_sub_solves=0)
        newton.linesearch = om.BoundsEnforceLS(bound_enforcement="scalar")
        self.linear_solver = om.DirectSolver()

    def guess_nonlinear(self, inputs, outputs, residuals):
        """Starting point computed from the demanded load (real parts only).

        First solve (outputs still at their zero initial values): the design PR and far. Later
        solves (a reused Problem), per node, from the new matched load ``load_eff`` (computed from
        the inputs as LoadMatch does) and the last converged state (load_eff_prev, PR_prev, far_prev):

        - load rising: the secant guess between the last state and the design point
          (1, PR_des, far_des'), so an unchanged load keeps its state exactly and a jump to the
          design load (h = 0.5 -> h = 1: zero-size engine at load 1) starts at the design point;
        - load falling: the design point, as a cold start.

        ``far_des'`` is the design far corrected for the node's ambient temperature (same corrected
        T4/T2, burner energy balance); it equals far_des at the design temperature. From a part-load state below the
          solution, the first Newton step of the cycle can drive the turbine work under the
          compressor work (negative specific power); from the high-power side it does not.
        """
        if inputs_unchanged(self, inputs):   # converged state of the same inputs: keep it
            return
        pr_des = np.real(inputs["cmap.PR_des"])
        # design far corrected for the node's ambient (the same corrected T4 / T2, burner energy
        # balance as EngineDesign's guess): on a hot day the load-1 point needs more fuel, and
        # Newton must start on the high-power side of the solution (see below)
        T = np.real(inputs["inlet.T_amb"])
        T2d, T4d = np.real(inputs["cmap.Tt_in_des"]), np.real(inputs["tmap.Tt_in_des"])
        if np.any(T <= 0.0) or np.any(T2d <= 0.0):
            return   # Inlet raises the clear error
        args = (np.real(inputs["cmap.eff_des"]), np.real(inputs["burner.eff"]), np.real(inputs["burner.LHV"]))
        f_node = _setup.guess_far(T, pr_des, args[0], T4d * T / T2d, args[1], args[2])
        f_des = _setup.guess_far(T2d, pr_des, args[0], T4d, args[1], args[2])
        far_des = np.real(inputs["tmap.far_des"]) * f_node / f_des
        pr = np.real(outputs["PR"])
        far = np.real(outputs["far"])
        first = pr < 1.0
        k = self.load.options["floor_sharpness"]
        P = np.real(inputs["load.shaft_power"])
        Pd = np.real(inputs["load.shaft_power_des"])
        fl = np.real(inputs["load.power_floor"])
        m = np.real(inputs["load.min_load"])
        if np.any(P < 0.0) or np.any(Pd < 0.0) or np.any(fl <= 0.0) or np.any(m <= 0.0):
            return   # LoadMatch raises the clear error
        L_new = (((P + fl) / (Pd + fl)) ** k + m ** k) ** (1.0 / k)
        L_prev = np.real(outputs["load_eff"])
        span = 1.0 - L_prev
        ok = np.abs(span) > 1e-9
        w = np.where(ok, (L_new - L_prev) / np.where(ok, span, 1.0), 1.0)
        w = np.where(w < 0.0, 1.0, w)          # load falling: start from the design point
        pr_g = np.where(first, pr_des, pr + w * (pr_des - pr))
        far_g = np.where(first, far_des, far + w * (far_des - far))
        outputs["PR"] = np.clip(pr_g, *PR_BOUNDS)
        outputs["far"] = np.clip(far_g, *FAR_BOUNDS)
