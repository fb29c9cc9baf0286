"""Time of one gradient of the integrated model: analytic (OpenMDAO linear solve through every
sub-group's Newton Jacobian) vs finite differences over the same design variables (issue 8).

Run:  /work/venv/bin/python benchmarks/totals.py [--h 0.5] [--repeat 3]

The gradient is of every optimization response (range, hardware mass, TMS mass, TMS weight cost,
six temperature margins at five nodes) w.r.t. the nine design variables of the derivative check
(h, power scale, exhaust rise x2, fan PR x2, design pump-inlet temperature x2, battery specific
energy). FD uses OpenMDAO's own ``approx_totals`` (forward, and central, relative step 1e-5) on an
identical model, each perturbed solve warm-started from the converged point, as in an optimizer.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
import warnings

os.environ.setdefault("OPENMDAO_REPORTS", "0")

import openmdao.api as om  # noqa: E402

from quadrotor_eap.app.optimization import MARGINS, SizingModel  # noqa: E402

DVS = [
    "h",
    "power_scale",
    "exhaust_delta_t_motor",
    "exhaust_delta_t_battery",
    "fan_pressure_ratio_motor",
    "fan_pressure_ratio_battery",
    "T_pump_in_motor_design",
    "T_pump_in_battery_design",
    "battery_specific_energy",
]
RESPONSES = ["hardware_mass", "tms_counted.mass", "tms_cost.total"] + [f"margins.{m}" for m in MARGINS]


def build(h: float, fd_form: str | None = None) -> om.Problem:
    p = om.Problem(SizingModel(h=h), reports=False)
    for d in DVS:
        p.model.add_design_var(d)
    p.model.add_objective("range.range")
    for r in RESPONSES:
        p.model.add_constraint(r, lower=0.0)
    if fd_form:
        p.model.approx_totals(method="fd", form=fd_form, step=1e-5, step_calc="rel_avg")
    p.setup()
    p.run_model()
    return p


def time_gradient(p: om.Problem, repeat: int) -> float:
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        p.compute_totals()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h", type=float, default=0.5)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    warnings.filterwarnings("ignore")
    res = {}
    p = build(a.h)
    res["analytic"] = time_gradient(p, a.repeat)
    res["model_run"] = min(_run_time(p) for _ in range(a.repeat))
    for form in ("forward", "central"):
        res[f"fd_{form}"] = time_gradient(build(a.h, form), a.repeat)
    n = len(DVS)
    nr = sum(p.get_val(r).size for r in RESPONSES) + 1
    print(f"gradient of {nr} responses w.r.t. {n} design variables at h = {a.h:g} (median of {a.repeat})")
    print(f"  one model solve (warm)            {res['model_run']:8.3f} s")
    print(f"  analytic (linear solve)           {res['analytic']:8.3f} s")
    for form in ("forward", "central"):
        print(
            f"  finite differences, {form:8s}      {res[f'fd_{form}']:8.3f} s   "
            f"ratio FD/analytic {res[f'fd_{form}'] / res['analytic']:6.1f}x"
        )
    return res


def _run_time(p):
    t0 = time.perf_counter()
    p.run_model()
    return time.perf_counter() - t0


if __name__ == "__main__":
    main()
