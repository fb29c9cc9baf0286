"""One cooling loop in the time domain (paper Eq. 8 with thermal masses; issue 11).

The steady network of :class:`quadrotor_eap.tms.CoolingLoop` (pump, loads in series, piping, HX
map, inlet, ducting, puller fan, exhaust nozzle) is reused unchanged, vectorized over the time
steps, with the sizing of the steady design as inputs (pyCycle design -> off-design pattern). Three
things make it transient:

* each load's component (driver, motor, battery) is a thermal mass: a second
  :class:`~quadrotor_eap.tms.CoolantLoad` per load, ``<load>_thermal``, evaluates Eqs. 4-5 at the
  component temperature ``T_<load>_surface`` (a state) and Eq. 8 ``dT_dt = (Q_loss - Q_coolant)/(m
  cp)``; the heat that actually reaches the coolant, ``Q_coolant``, is what the network's load
  passes to the coolant (its ``<load>_heat``), so the coolant stations downstream are transient too;
* the coolant inventory and HX core are one well-mixed thermal mass at the pump inlet
  (:class:`CoolantReservoir`, state ``T_pump_in``) instead of the steady closure HX exit = pump inlet;
* :class:`BackwardEulerIntegrator` ties the states of all time steps together; one Newton solve
  (sparse assembled Jacobian) finds every state at every step, and the air flow the sized nozzle
  passes (``LoopClosure``), at once.

In steady state (rates zero) ``Q_coolant = Q_loss`` and ``T_return = T_pump_in``: exactly the
equations of :class:`~quadrotor_eap.tms.CoolingLoopOffDesign`.
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om

from quadrotor_eap.tms.coolant_load import CoolantLoad
from quadrotor_eap.tms.cooling_loop import CoolingLoop, LoopGroup, nozzle_flux
from quadrotor_eap.tms.heat_exchanger import load_hx_map
from quadrotor_eap.tms.loop_closure import LoopClosure

from .backward_euler import BackwardEulerIntegrator
from .coolant_reservoir import CoolantReservoir

__all__ = ["TransientCoolingLoop"]


class TransientCoolingLoop(LoopGroup):
    """One cooling loop over ``num_nodes`` backward-Euler time steps (see module docstring).

    Inputs (promoted; vectors over the steps unless noted)
    ------------------------------------------------------
    From the design group (``CoolingLoopDesign``; constant vectors): ``W_coolant``, ``W1_des``,
    ``W_coolant_rated`` (lbm/s), ``V_hx`` (ft**3), ``A_nozzle`` (inch**2), ``W2_des``, ``W_air_rated``
    (lbm/s), ``T1_des``, ``T2_des`` (degR).
    Operating conditions: ``dt`` (s), ``T_amb`` (degR), ``P_amb`` (psi), ``V`` (kn), ``fan_on``
    (1/0), ``bypass`` (0 normal / 1 HX bypassed), ``<load>_loss`` (kW, the component's electrical loss).
    Thermal masses: ``<load>_thermal_mass`` (lbm), ``<load>_cp`` (Btu/(lbm*degR)), ``coolant_mass``
    (lbm), ``hx_specific_heat`` (Btu/(lbm*degR)); ``<state>_init`` (scalars, degR: each state at the start
    of the first step, e.g. ``T_pump_in_init``, ``T_driver_surface_init``).

    Outputs (promoted)
    ------------------
    States: ``T_pump_in`` (coolant inventory = pump inlet), ``T_<load>_surface`` (component) (degR).
    Coolant stations: ``pump.T_out``, ``T_<load>_out`` (load exits), ``T_hx_out`` (HX exit),
    ``reservoir.T_return`` (degR); ``W_air`` (lbm/s), ``power_draw`` (kW), ``Q_hx`` (Btu/s),
    ``reservoir.Q_rejected`` (kW), ``reservoir.heat_capacity`` (Btu/degR), margins of the network.

    Options
    -------
    num_nodes : int, time steps
    loads : ((load name, limit config path), ...) in flow order (as ``CoolingLoop``)
    config : Config
    """

    def setup(self):
        nn = self.options["num_nodes"]
        cfg = self._cfg()
        names = [ld for ld, _p in self.options["loads"]]
        states = ("T_pump_in",) + tuple(f"T_{ld}_surface" for ld in names)
        self._guessed = False
        self.add_subsystem("loop", CoolingLoop(num_nodes=nn, loads=self.options["loads"], config=cfg), promotes=["*"])
        up_T = "pump.T_out"
        for ld in names:
            self.add_subsystem(
                f"{ld}_thermal",
                CoolantLoad(num_nodes=nn),
                promotes_inputs=[
                    ("W", "W_coolant"),
                    ("Q_load", f"{ld}_loss"),
                    ("effectiveness", "load_effectiveness"),
                    ("thermal_mass", f"{ld}_thermal_mass"),
                    ("cp_thermal", f"{ld}_cp"),
                ],
            )
            self.connect(up_T, f"{ld}_thermal.T_in")
            self.connect(f"T_{ld}_surface", f"{ld}_thermal.T_surface")
            self.connect(f"{ld}_thermal.Q_coolant", f"{ld}_heat")
            self.connect(f"{ld}_thermal.dT_dt", f"integrator.T_{ld}_surface_rate")
            up_T = f"T_{ld}_out"
        self.add_subsystem(
            "reservoir",
            CoolantReservoir(num_nodes=nn),
            promotes_inputs=[("W", "W_coolant"), "bypass", "coolant_mass", ("hx_cp", "hx_specific_heat")],
        )
        self.connect("T_pump_in", "reservoir.T")
        self.connect(up_T, "reservoir.T_hx_in")  # piping is adiabatic: HX inlet = last load exit
        self.connect("T_hx_out", "reservoir.T_hx_out")
        self.connect("hx.mass", "reservoir.hx_mass")
        self.connect("reservoir.dT_dt", "integrator.T_pump_in_rate")
        self.add_subsystem(
            "integrator",
            BackwardEulerIntegrator(num_nodes=nn, states=states),
            promotes_inputs=["dt"] + [f"{s}_init" for s in states],
            promotes_outputs=list(states),
        )
        self.add_subsystem(
            "closure", LoopClosure(num_nodes=nn, pairs=(("W_air", "W_nozzle", "lbm/s", 1e-9, 1.0),)), promotes=["*"]
        )

        tm = cfg.thermal_mass
        self.set_input_defaults(
            "hx_specific_heat", np.full(nn, tm.hx_specific_heat), units=cfg.units("thermal_mass.hx_specific_heat")
        )
        self.set_input_defaults("load_effectiveness", np.full(nn, cfg.value("tms.load_effectiveness")))
        # placeholders until the design sizing is connected or set (the HX map design flows)
        hx_map = load_hx_map(cfg.get("tms.hx_map"))
        w1, w2 = hx_map.scalars["W1MapDes"], hx_map.scalars["W2MapDes"]
        for name, val in (
            ("W_coolant", w1),
            ("W_coolant_rated", w1),
            ("W1_des", w1),
            ("W2_des", w2),
            ("W_air_rated", w2),
        ):
            self.set_input_defaults(name, np.full(nn, val), units="lbm/s")

        newton = self.nonlinear_solver = om.NewtonSolver(
            solve_subsystems=True, maxiter=40, iprint=-1, atol=1e-9, rtol=1e-14, err_on_non_converge=True
        )
        newton.linesearch = om.ArmijoGoldsteinLS(bound_enforcement="scalar", iprint=-1, maxiter=8)
        # all steps at once: an assembled sparse (CSC) Jacobian, factorized once per Newton iteration
        self.linear_solver = om.DirectSolver(assemble_jac=True)

    def reset_guess(self):
        """Use the initial guess again at the next solve (e.g. a new time window)."""
        self._guessed = False

    def guess_nonlinear(self, inputs, outputs, residuals):
        """First solve only (later solves warm-start from the last solution, e.g. the passes of a
        thermostat schedule): every state at its initial value; the air flow the sized nozzle passes
        at the inlet (+ fan) pressure with the HX drop neglected (as ``CoolingLoopOffDesign``)."""
        if self._guessed:
            return
        self._guessed = True
        for s in ["T_pump_in"] + [f"T_{ld}_surface" for ld, _p in self.options["loads"]]:
            outputs[s] = np.real(inputs[f"integrator.{s}_init"]).ravel()[0]
        g = self._common(inputs)
        pre = 1.0 + g["fan_on"] * (g["fan_pressure_ratio"] - 1.0)
        Pn = (g["Pt"] - g["air_duct_dP"] - g["dP2_des"]) * pre
        if np.all(Pn > g["P_amb"]):
            outputs["W_air"] = self._val(inputs, "A_nozzle") * nozzle_flux(
                Pn, g["Tt"], g["P_amb"], g["nozzle_discharge_coefficient"]
            )
