"""Engine map tables: an NPSS-syntax map file (read by :mod:`quadrotor_eap.npss_map`) turned into
smooth, complex-step-safe interpolants (OpenMDAO ``InterpND``, Akima: C1, so the off-design Newton
sees continuous derivatives). Lookups outside the table extrapolate (Akima end slopes) with one
``UserWarning`` per component naming the table and the offending coordinates (documented choice:
MODEL_NOTES sec. 1, never a silent NaN)."""

from __future__ import annotations

import warnings

import numpy as np
from openmdao.components.interp_util.interp import InterpND

from ..npss_map import NpssMap, read_map
from . import _thermo as th


def load_map(map_or_name) -> NpssMap:
    return map_or_name if isinstance(map_or_name, NpssMap) else read_map(map_or_name)


class MapTables:
    """Interpolants of the 2-D tables ``names`` of ``m``, all on the same two arguments ``args``."""

    def __init__(self, m: NpssMap, names, args, who: str):
        self.interp, self.grids = {}, None
        for n in names:
            try:
                t = m.tables[f"TB_{n}"]
            except KeyError:
                raise ValueError(f"{who}: map {m.name} has no table TB_{n}") from None
            if tuple(t.args) != tuple(args):
                raise ValueError(f"{who}: table TB_{n} arguments {t.args}, expected {tuple(args)}")
            self.grids = t.grids
            self.interp[n] = InterpND(method="akima", points=t.grids, values=t.values, extrapolate=True)
        self.args, self.who, self.warned = tuple(args), who, False

    def __call__(self, name, x0, x1):
        """Value and partials (d/dx0, d/dx1) of table ``name`` at (x0, x1) (vectors, may be complex)."""
        x0, x1 = np.broadcast_arrays(np.asarray(x0), np.asarray(x1))
        v, d = self.interp[name].interpolate(np.column_stack([x0.ravel(), x1.ravel()]), compute_derivative=True)
        return v, d[:, 0], d[:, 1]

    def check_range(self, x0, x1):
        if self.warned:
            return
        g0, g1 = self.grids
        r0, r1 = th.real(x0), th.real(x1)
        out = (r0 < g0[0]) | (r0 > g0[-1]) | (r1 < g1[0]) | (r1 > g1[-1])
        if np.any(out):
            self.warned = True
            warnings.warn(
                f"{self.who}: map lookup outside the table ({self.args[0]} {r0[out]}, table "
                f"{g0[0]:g}-{g0[-1]:g}; {self.args[1]} {r1[out]}, table {g1[0]:g}-{g1[-1]:g}); "
                "extrapolating",
                UserWarning,
                stacklevel=3,
            )
