"""Time one off-design engine point (EngineOffDesign, num_nodes=1) in a reused Problem.

Cold = the first run_model after setup (includes final_setup and the first Newton solve from the
design-point guess); warm = later run_model calls on the same Problem after the demanded power
changes (Newton starts from the previous solution). The design point is solved once, as an
independent Problem, and its sized values are fed in as inputs.

    /work/venv/bin/python benchmarks/engine_point.py
"""

from __future__ import annotations

import time

import numpy as np
import openmdao.api as om

from quadrotor_eap.config import Config
from quadrotor_eap.engine import DESIGN_INPUTS, DESIGN_SOURCES, EngineDesign, EngineOffDesign


def isa(alt_ft, dT):
    t_isa = 518.67 - 0.00356616 * alt_ft
    return t_isa + dT, 14.696 * (t_isa / 518.67) ** 5.2559


def _spread(nn):
    """Demand fractions of cruise power for nn points (exactly cruise for one point)."""
    return np.linspace(0.6, 1.0, nn) if nn > 1 else np.ones(1)


def build(num_nodes: int = 1, cfg: Config | None = None):
    """The design point solved as its own Problem, and a set-up off-design Problem fed its sized values
    at the design altitude and day, cruise speed and cruise power (``num_nodes`` points spread over
    60-100 % of it). Returns ``(design, off_design)``; the off-design one is not yet run."""
    cfg = cfg or Config()
    T, P = isa(cfg.design.altitude, cfg.design.powertrain_delta_isa)
    des = om.Problem(reports=False)
    des.model.add_subsystem("eng", EngineDesign(config=cfg), promotes=["*"])
    des.setup()
    des.set_val("T_amb", T, units="degR")
    des.set_val("P_amb", P, units="psi")
    des.run_model()
    off = om.Problem(reports=False)
    off.model.add_subsystem("eng", EngineOffDesign(num_nodes=num_nodes, config=cfg), promotes=["*"])
    off.setup()
    for name, units in DESIGN_INPUTS:
        off.set_val(name, des.get_val(DESIGN_SOURCES[name], units=units), units=units)
    off.set_val("T_amb", T, units="degR")
    off.set_val("P_amb", P, units="psi")
    off.set_val("V", cfg.power.cruise_speed, units="kn")
    off.set_val("shaft_power", cfg.power.cruise_power * _spread(num_nodes), units="hp")
    return des, off


def warm_time(off, n_warm: int = 50, num_nodes: int = 1, cfg: Config | None = None) -> float:
    """Mean time of one warm off-design solve after a small change of the demanded power."""
    cfg = cfg or Config()
    powers = cfg.power.cruise_power * (1.0 + 0.01 * np.sin(np.arange(n_warm)))
    t0 = time.perf_counter()
    for pw in powers:
        off.set_val("shaft_power", pw * _spread(num_nodes), units="hp")
        off.run_model()
    return (time.perf_counter() - t0) / n_warm


def main(n_warm: int = 50, num_nodes: int = 1) -> None:
    cfg = Config()
    des, off = build(num_nodes, cfg)
    t0 = time.perf_counter()
    off.run_model()
    cold = time.perf_counter() - t0
    psfc_cruise = off.get_val("psfc")[-1]
    warm = warm_time(off, n_warm, num_nodes, cfg)
    print(f"design psfc {des.get_val('psfc')[0]:.4f} lbm/h/hp; cruise psfc {psfc_cruise:.4f}")
    print(
        f"off-design engine, num_nodes={num_nodes}: cold {cold * 1e3:.1f} ms, warm {warm * 1e3:.2f} ms "
        f"(mean of {n_warm}), cold/warm = {cold / warm:.1f}"
    )


if __name__ == "__main__":
    main(num_nodes=1)
    main(num_nodes=20)  # the same Newton solves every node at once: cost per point amortises
