"""Envelope robustness study: every design across the input envelope, each started cold.

The four inputs and their ranges (issue 10):

=========================  ================  ====================================================
input                      range             model input
=========================  ================  ====================================================
hybridization h            0 .. 1            the configuration ``hybrid(h)`` (sizing fractions,
                                             battery share)
power scale                0.7 .. 1.3        ``power_scale``
ISA offset of the mission  -40 .. +60 degF   ``node_delta_isa`` (every mission node)
battery specific energy    250 .. 600        ``battery_specific_energy`` (W*h/kg)
=========================  ================  ====================================================

**The design points do not move** (default ``design_follows=False``): the vehicle is sized as the
paper sizes it (powertrain at top of climb ISA+27, TMS at top of climb ISA+49) and then flies the
mission on a day at ISA + offset. This is the harder test (off-design solves far from the design
point) and the physically meaningful one: a hot day beyond the TMS sizing day can exceed a
temperature limit, a hot day can make the engine power-limited; such cases are *flagged
infeasible with the reason*, not counted as solver failures. With ``design_follows=True`` the
two design points move by the same offset (the vehicle is re-sized for each day).

Cases: the 16 corners of the box plus a Latin hypercube (scipy ``qmc.LatinHypercube``, fixed
seed), all run through :func:`quadrotor_eap.app.designs.sweep_designs` (one reused Problem,
per-case CSV rows, ``resume``) with ``cold=True``: every case starts from the default initial state,
never from the previous case's solution.

Outputs in ``DIR``: ``envelope.csv`` (one row per case: inputs, ``converged``, ``status``
(converged / infeasible / failed), ``reason``, flags and results), ``envelope-summary.json`` and
``envelope-summary.txt`` (converged fraction of the feasible cases, median Newton iterations,
every non-converged or infeasible case with its reason).
"""

from __future__ import annotations

import itertools
import json
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np

from ..config import Config, ConfigError
from ..configurations import hybrid
from ..mission.profile import build_profile

__all__ = ["ENVELOPE", "envelope_cases", "envelope_study", "summarize", "reason_class"]

#: (name, low, high, units) of the envelope inputs
ENVELOPE = (
    ("hybridization", 0.0, 1.0, "-"),
    ("power_scale", 0.7, 1.3, "-"),
    ("delta_isa", -40.0, 60.0, "degF (temperature difference)"),
    ("battery_specific_energy", 250.0, 600.0, "W*h/kg"),
)
DEFAULT_LHS = 128  # + 16 corners = 144 cases (about 1.5 min on one core)
SEED = 20261213


def envelope_cases(
    n_lhs: int = DEFAULT_LHS,
    corners: bool = True,
    seed: int = SEED,
    cfg: Config | None = None,
    design_follows: bool = False,
):
    """The case list (``studies.Case``) of the envelope study: corners + a Latin hypercube."""
    from .designs import Case

    if isinstance(n_lhs, bool) or not isinstance(n_lhs, int) or n_lhs < 0:
        raise ConfigError(f"envelope: n_lhs must be an integer >= 0, got {n_lhs!r}")
    cfg = cfg or Config()
    nn = build_profile(cfg).num_nodes
    lo = np.array([e[1] for e in ENVELOPE])
    hi = np.array([e[2] for e in ENVELOPE])
    pts = [lo + (hi - lo) * np.array(c, dtype=float) for c in itertools.product((0, 1), repeat=4)] if corners else []
    if n_lhs:
        from scipy.stats import qmc

        u = qmc.LatinHypercube(d=len(ENVELOPE), seed=seed).random(n_lhs)
        pts += list(lo + (hi - lo) * u)
    design = np.array([cfg.value("design.powertrain_delta_isa", "degR"), cfg.value("design.tms_delta_isa", "degR")])
    node_base = cfg.value("mission.delta_isa", "degR")
    cases = []
    for h, s, d, e in pts:
        h, s, d, e = (round(float(x), 6) for x in (h, s, d, e))
        extra = [("node_delta_isa", np.full(nn, d)), ("battery_specific_energy", e)]
        if design_follows:
            extra.append(("design_delta_isa", design + (d - node_base)))
        cases.append(
            Case(hybrid(h, cfg), power_scale=s, extra=tuple(extra), label=f"h={h:g} x{s:g} ISA{d:+g} {e:g}Wh/kg")
        )
    return cases


def reason_class(status: str, reason: str) -> str:
    """A short class of a case's outcome (for the summary counts)."""
    r = (reason or "").lower()
    if status == "converged":
        return "converged"
    if status == "failed":
        return "solver failure"
    if "cruise time" in r:
        return "infeasible: no energy left for cruise (cruise time < 0)"
    if "voltage collapse" in r:
        return "infeasible: battery voltage collapse"
    if "temperature limits exceeded" in r and "power-limited" in r:
        return "infeasible: temperature limit exceeded and engine power-limited"
    if "temperature limits exceeded" in r:
        return "infeasible: temperature limit exceeded"
    if "power-limited" in r:
        return "infeasible: engine power-limited (T4 > T4_max)"
    return "infeasible: cooling loop cannot be sized"


def _as_bool(v) -> bool:
    return v is True or str(v).strip().lower() in ("true", "1")


def summarize(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Converged fraction (of all cases and of the feasible ones), median Newton iterations, and
    every case that did not converge or is infeasible, with its reason."""
    n = len(rows)
    status = [str(r.get("status", "")) for r in rows]
    reasons = [
        "" if (isinstance(r.get("reason"), float) and math.isnan(r["reason"])) else str(r.get("reason", ""))
        for r in rows
    ]
    n_conv = sum(1 for r in rows if _as_bool(r.get("converged")))
    n_inf = sum(1 for s in status if s == "infeasible")
    n_fail = sum(1 for s in status if s == "failed")
    n_ok = sum(1 for s in status if s == "converged")
    feasible = n - n_inf
    its = [
        float(r["newton_iterations"])
        for r in rows
        if _as_bool(r.get("converged"))
        and isinstance(r.get("newton_iterations"), (int, float))
        and math.isfinite(float(r["newton_iterations"]))
    ]
    classes: dict[str, int] = {}
    for s, rs in zip(status, reasons):
        c = reason_class(s, rs)
        classes[c] = classes.get(c, 0) + 1
    listed = [
        {
            "case": int(r["case"]),
            "label": r.get("label", ""),
            "converged": _as_bool(r.get("converged")),
            "status": s,
            "reason": rs,
        }
        for r, s, rs in zip(rows, status, reasons)
        if s != "converged"
    ]
    return {
        "n_cases": n,
        "n_converged": n_conv,
        "n_feasible_converged": n_ok,
        "n_infeasible": n_inf,
        "n_failed": n_fail,
        "converged_fraction": n_conv / n if n else float("nan"),
        "feasible_converged_fraction": n_ok / feasible if feasible else float("nan"),
        "median_newton_iterations": float(np.median(its)) if its else float("nan"),
        "max_newton_iterations": float(np.max(its)) if its else float("nan"),
        "classes": classes,
        "not_converged_or_infeasible": listed,
    }


def _summary_text(sm: dict[str, Any], wall: float | None = None) -> str:
    L = [
        f"envelope: {sm['n_cases']} cases (each started cold)" + (f" in {wall:.1f} s" if wall is not None else ""),
        f"  converged (numerically)      {sm['n_converged']}/{sm['n_cases']} ({100 * sm['converged_fraction']:.1f} %)",
        f"  infeasible (with a reason)   {sm['n_infeasible']}",
        f"  solver failures              {sm['n_failed']}",
        f"  feasible cases converged     {sm['n_feasible_converged']}/{sm['n_cases'] - sm['n_infeasible']} "
        f"({100 * sm['feasible_converged_fraction']:.1f} %)",
        f"  Newton iterations per case   median {sm['median_newton_iterations']:g}, max "
        f"{sm['max_newton_iterations']:g} (all groups' Newton solvers, converged cases)",
        "  outcome classes:",
    ]
    for c, k in sorted(sm["classes"].items(), key=lambda kv: -kv[1]):
        L.append(f"    {k:4d}  {c}")
    if sm["not_converged_or_infeasible"]:
        L.append("  every case not converged or infeasible:")
        for c in sm["not_converged_or_infeasible"]:
            L.append(f"    case {c['case']:3d} {c['label']:<32s} {c['status']:<10s} {c['reason']}")
    return "\n".join(L)


def envelope_study(
    out_dir: str | Path,
    cfg: Config | None = None,
    progress: bool = True,
    resume: bool = False,
    n_lhs: int = DEFAULT_LHS,
    corners: bool = True,
    seed: int = SEED,
    design_follows: bool = False,
    name: str = "envelope",
) -> dict[str, Any]:
    """Run the envelope sweep into ``out_dir``; returns the summary (see :func:`summarize`) with the
    rows under ``"rows"``."""
    import time

    from .designs import sweep_designs

    cfg = cfg or Config()
    cases = envelope_cases(n_lhs, corners, seed, cfg, design_follows)
    t0 = time.perf_counter()
    rows = sweep_designs(cases, out_dir, name, cfg, progress=progress, resume=resume, cold=True, record=False)
    wall = time.perf_counter() - t0
    sm = summarize(rows)
    out = Path(out_dir)
    (out / f"{name}-summary.json").write_text(
        json.dumps({**sm, "wall_time_s": wall, "design_follows": design_follows, "envelope": ENVELOPE}, indent=2) + "\n"
    )
    text = _summary_text(sm, wall)
    (out / f"{name}-summary.txt").write_text(text + "\n")
    if progress:
        sys.stderr.write(text + "\n")
    sm["rows"] = rows
    sm["wall_time_s"] = wall
    return sm
