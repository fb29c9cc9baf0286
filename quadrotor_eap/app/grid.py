"""The large sweep that only makes sense in parallel: ``quadrotor-eap study grid``.

hybridization (11: 0, 0.1, ..., 1) x power scale (5: 0.9-1.1) x mission-day ISA offset (3: 0, +27,
+49 degF: standard day, the paper's hot mission day, the TMS design day) x battery specific energy
(3: 300, 400, 500 Wh/kg) = 495 designs. The ISA offset moves the mission nodes only; the powertrain
and the TMS stay sized on the paper's design days (TOC ISA+27 / ISA+49 degF), so the grid answers
"how does this design fly on another day". Writes ``grid.csv`` and ``fig_grid_range.png``, a heat map
of range per (ISA offset, specific energy) panel, infeasible designs (a temperature limit exceeded,
engine power-limited, ...) marked with a cross.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..config import Config
from ..configurations import hybrid
from .plotting import save_figure, subplots

__all__ = ["grid_cases", "grid_sharing", "grid_study", "plot_grid"]

H = tuple(round(0.1 * i, 10) for i in range(11))
SCALES = (0.9, 0.95, 1.0, 1.05, 1.1)
ISA = (0.0, 27.0, 49.0)
E_SPEC = (300.0, 400.0, 500.0)


def grid_cases(cfg: Config, h=H, scales=SCALES, isa=ISA, especs=E_SPEC):
    """The grid's cases: every mission-day ISA offset x battery specific energy x power scale x h."""
    from ..mission.profile import build_profile
    from .designs import Case

    nn = build_profile(cfg).num_nodes
    cases = []
    for dt in isa:
        for e in especs:
            for s in scales:
                for hh in h:
                    extra = (("node_delta_isa", np.full(nn, dt)), ("battery_specific_energy", e))
                    cases.append(
                        Case(hybrid(hh, cfg), power_scale=s, extra=extra, label=f"h={hh:g} x{s:g} ISA{dt:+g} e={e:g}")
                    )
    return cases


def grid_sharing(cases) -> list[tuple[float, float]]:
    """The MPI sharing key of each grid case (:func:`~quadrotor_eap.app.parallel.my_cases`): its ISA
    offset and power scale. Every hybridization and battery specific energy of one (ISA offset, power
    scale) reads the same memoized reference-size electrical chain and cooling loops (the specific
    energy reaches the stores only), so one rank runs them all; split by specific energy, both ranks
    solved those sub-problems cold (the two ranks spent 1.56x the serial CPU on the grid)."""
    return [(float(dict(c.extra)["node_delta_isa"][0]), float(c.power_scale)) for c in cases]


def grid_study(out_dir, cfg: Config | None = None, progress: bool = True, resume: bool = False, **kw):
    """Run the grid sweep into ``out_dir`` (``grid.csv``, ``grid.db``) and draw its heat map; the rows (rank 0)."""
    from .designs import sweep_designs

    cfg = cfg or Config()
    cases = grid_cases(cfg, **kw)
    rows = sweep_designs(cases, out_dir, "grid", cfg, progress, resume, group=grid_sharing(cases))
    if rows is not None:  # rank 0 (or serial)
        for r, c in zip(rows, cases):
            ex = dict(c.extra)
            r["case_delta_isa_degF"] = float(ex["node_delta_isa"][0])
            r["case_battery_specific_energy"] = float(ex["battery_specific_energy"])
        plot_grid(rows, out_dir)
    return rows


def plot_grid(rows, out_dir) -> Path:
    """Draw the grid's range heat maps (h x power scale, one panel per ISA offset and specific energy)."""
    from matplotlib.colors import LogNorm

    isa = sorted({r["case_delta_isa_degF"] for r in rows})
    es = sorted({r["case_battery_specific_energy"] for r in rows})
    hs = sorted({r["case_hybridization"] for r in rows})
    ss = sorted({r["case_power_scale"] for r in rows})
    fig, axes = subplots(
        len(isa), len(es), figsize=(4.2 * len(es), 3.3 * len(isa)), squeeze=False, constrained_layout=True
    )
    vals = [r["range_nmi"] for r in rows if np.isfinite(r["range_nmi"])]
    norm = LogNorm(vmin=max(min(vals), 1.0), vmax=max(vals)) if vals else None
    im = None
    for i, dt in enumerate(isa):
        for j, e in enumerate(es):
            Z = np.full((len(ss), len(hs)), np.nan)
            for r in rows:
                if r["case_delta_isa_degF"] == dt and r["case_battery_specific_energy"] == e:
                    Z[ss.index(r["case_power_scale"]), hs.index(r["case_hybridization"])] = r["range_nmi"]
            ax = axes[i][j]
            im = ax.pcolormesh(hs, ss, Z, norm=norm, cmap="viridis", shading="nearest")
            bad = [
                (r["case_hybridization"], r["case_power_scale"])
                for r in rows
                if r["case_delta_isa_degF"] == dt
                and r["case_battery_specific_energy"] == e
                and r.get("status", "converged") != "converged"
            ]
            if bad:
                ax.plot(*zip(*bad), "wx", ms=5, mew=1.0, label="infeasible (flagged)")
                if i == 0 and j == 0:
                    ax.legend(fontsize=7, loc="upper right")
            ax.set_title(f"ISA{dt:+g} degF, {e:g} Wh/kg", fontsize=9)
            ax.set_xlabel("hybridization h (-)")
            ax.set_ylabel("power scale (-)")
    if im is not None:
        fig.colorbar(im, ax=axes, label="range, one flight (nmi)")
    fig.suptitle("Range over hybridization x power scale x mission-day ISA offset x battery specific energy")
    out = Path(out_dir) / "fig_grid_range.png"
    save_figure(fig, out)
    return out
