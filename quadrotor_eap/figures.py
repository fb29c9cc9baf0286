"""Figures of the paper, drawn with matplotlib (Agg) into PNG files.

Every function takes the data it plots (rows from a study CSV, or a map) and an output folder, and
returns the path of the PNG. Axes carry units; the paper's values are overlaid where its text gives
them (``quadrotor_eap.paper``).
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .npss_map import read_map  # noqa: E402

__all__ = ["plot_hx_maps"]


def plot_hx_maps(out_dir: str | Path, map_name: str = "hx_air_pgw30.map") -> Path:
    """Paper Fig. 15: contours of both AUqVol surface maps as read from the NPSS map file."""
    m = read_map(map_name)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for ax, key, label in ((axes[0], "TB_AUqVol1", "AUqVol1 (coolant, PGW30)"),
                           (axes[1], "TB_AUqVol2", "AUqVol2 (air)")):
        t = m.tables[key]
        gT, gW = t.grid("T"), t.grid("W")
        vals = t.values if t.args == ("T", "W") else t.values.T
        WW, TT = np.meshgrid(gW, gT)
        cs = ax.contourf(WW, TT, vals, levels=14, cmap="viridis")
        ax.contour(WW, TT, vals, levels=14, colors="k", linewidths=0.3)
        fig.colorbar(cs, ax=ax, label="AUqV (Btu/(s*degR) per ft^3)")
        side = "1" if key.endswith("1") else "2"
        ax.plot(m.scalars[f"W{side}MapDes"], m.scalars[f"T{side}MapDes"], "r*", ms=12, label="map design point")
        ax.set_xlabel(f"W{side}, map mass flow (lbm/s)")
        ax.set_ylabel(f"T{side}, map temperature (scaled, -)")
        ax.set_title(label)
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle(f"Heat-exchanger surface maps ({Path(map_name).name}), paper Fig. 15")
    out = Path(out_dir) / "fig15_hx_maps.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
