"""Vectorized evaluation of OpenMDAO's 2-D Akima table interpolant (``InterpND(method="akima")``).

OpenMDAO evaluates its n-D Akima scheme point by point in Python (a recursion over the table's
dimensions per point); the engine maps are looked up a few hundred times per solve, and that loop
was a quarter of a warm system solve. :class:`Akima2D` computes the *same* interpolant, with the
same arithmetic in the same order, for all points at once:

1. along the inner argument (``grids[1]``) every row of the table is a 1-D Akima spline whose cell
   polynomials ``a + b dx + c dx^2 + d dx^3`` depend on the table only: they are computed once, at
   construction (with the two extrapolation "cells" beyond the ends: the end value and end slope);
2. at a query point, the six rows around the outer cell are evaluated on their inner cell (value and
   d/dx1), and the outer Akima spline through those six values is built and evaluated (value,
   d/dx0, and d/dx1 through the six inner derivatives), with OpenMDAO's end rules (slopes
   extrapolated linearly beyond the ends, ``2 m3 - m4`` ...) and its divide-by-zero safeguard.

Cells are bracketed as OpenMDAO does (a point on a breakpoint belongs to the cell below it; beyond
either end the end cell's value and slope extrapolate). Complex inputs (complex step) follow the
same code path; the absolute values are OpenMDAO's complex-step ``abs`` (negate where the value
sorts below zero). The values agree with ``InterpND`` to round-off (tested); grids of fewer than
five points per argument are not supported (``supported`` says so; callers keep ``InterpND``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["Akima2D"]

#: OpenMDAO's divide-by-zero safeguard of the Akima weights (``InterpAkima`` option ``eps``)
EPS = 1e-30


def _cabs(x):
    """OpenMDAO's complex-step absolute value (``abs_complex``): negate the entries below zero."""
    return np.where(x < 0, -x, x)


def _slopes(v, g, idx, n):
    """Akima interval slopes m1..m5 around cell ``idx`` (arrays) of the values ``v[..., j]``,
    j = 0..5 the breakpoints idx-2 .. idx+3 (clamped; unused where they do not exist), with
    OpenMDAO's end rules."""
    gm2, gm1, g0, g1, g2, g3 = (g[np.clip(idx + k, 0, n - 1)] for k in (-2, -1, 0, 1, 2, 3))
    v1, v2, v3, v4, v5, v6 = (v[..., j] for j in range(6))
    with np.errstate(invalid="ignore", divide="ignore"):
        m3 = (v4 - v3) / (g1 - g0)
        m1 = np.where(idx >= 2, (v2 - v1) / (gm1 - gm2), 0.0)
        m2 = np.where(idx >= 1, (v3 - v2) / (g0 - gm1), 0.0)
        m4 = np.where(idx < n - 2, (v5 - v4) / (g2 - g1), 0.0)
        m5 = np.where(idx < n - 3, (v6 - v5) / (g3 - g2), 0.0)
    # end rules (OpenMDAO: if idx == 0 ... elif idx == 1 ... elif idx == n-3 ... elif idx == n-2)
    e0, e1, e3, e2 = idx == 0, idx == 1, idx == n - 3, idx == n - 2
    m2 = np.where(e0, 2 * m3 - m4, m2)
    m1 = np.where(e0, 2 * m2 - m3, np.where(e1, 2 * m2 - m3, m1))
    m4 = np.where(e2, 2 * m3 - m2, m4)
    m5 = np.where(e3 | e2, 2 * m4 - m3, m5)
    return m1, m2, m3, m4, m5


def _dslopes(dv, g, idx, n):
    """Derivatives of :func:`_slopes` for value derivatives ``dv`` (OpenMDAO's derivative end
    rules, written as it writes them)."""
    gm2, gm1, g0, g1, g2, g3 = (g[np.clip(idx + k, 0, n - 1)] for k in (-2, -1, 0, 1, 2, 3))
    d1, d2, d3, d4, d5, d6 = (dv[..., j] for j in range(6))
    with np.errstate(invalid="ignore", divide="ignore"):
        dm3 = (d4 - d3) / (g1 - g0)
        dm1 = np.where(idx >= 2, (d2 - d1) / (gm1 - gm2), 0.0)
        dm2 = np.where(idx >= 1, (d3 - d2) / (g0 - gm1), 0.0)
        dm4 = np.where(idx < n - 2, (d5 - d4) / (g2 - g1), 0.0)
        dm5 = np.where(idx < n - 3, (d6 - d5) / (g3 - g2), 0.0)
    e0, e1, e3, e2 = idx == 0, idx == 1, idx == n - 3, idx == n - 2
    dm1 = np.where(e0, 3 * dm3 - 2 * dm4, np.where(e1, 2 * dm2 - dm3, dm1))
    dm2 = np.where(e0, 2 * dm3 - dm4, dm2)
    dm5 = np.where(e3, 2 * dm4 - dm3, np.where(e2, 3 * dm3 - 2 * dm2, dm5))
    dm4 = np.where(e2, 2 * dm3 - dm2, dm4)
    return dm1, dm2, dm3, dm4, dm5


def _bracket(g, x):
    """OpenMDAO's cell of ``x`` on grid ``g`` (a point on a breakpoint belongs to the cell below;
    ``n - 1`` beyond the upper end) and the extrapolation flag (-1 below, +1 above, 0 inside);
    returns (cell index clipped to 0..n-2, flag)."""
    n = len(g)
    xr = np.real(x)
    idx = np.clip(np.searchsorted(g, xr, side="left") - 1, 0, n - 1)
    ext = np.where(idx == n - 1, 1, np.where((idx == 0) & (xr < g[0]), -1, 0))
    return np.minimum(idx, n - 2), ext


def _weights(m1, m2, m3, m4, m5):
    """Akima end-of-cell slopes b (at the cell's left breakpoint) and bp1 (right), with OpenMDAO's
    safeguard (the mean slope where both weights vanish), and the weights they are made of."""
    with np.errstate(invalid="ignore", divide="ignore"):
        w2, w31 = _cabs(m4 - m3), _cabs(m2 - m1)
        bpos = (m2 * w2 + m3 * w31) / (w2 + w31)
        j1 = (w2 + w31) > EPS
        b = np.where(j1, bpos, 0.5 * (m2 + m3))
        w32, w4 = _cabs(m5 - m4), _cabs(m3 - m2)
        bp1pos = (m3 * w32 + m4 * w4) / (w32 + w4)
        j2 = (w32 + w4) > EPS
        bp1 = np.where(j2, bp1pos, 0.5 * (m3 + m4))
    return b, bp1, (w2, w31, bpos, j1, w32, w4, bp1pos, j2)


def _outer_matrices(g):
    """Per cell ``i`` of grid ``g`` the 5 x 6 matrix giving the Akima interval slopes m1..m5 (with
    OpenMDAO's end rules) from the values at the breakpoints i-2 .. i+3 (clamped to the grid)."""
    n = len(g)
    S = np.zeros((n - 1, 5, 6))
    e = np.eye(6)
    for i in range(n - 1):
        r = np.clip(np.arange(i - 2, i + 4), 0, n - 1)

        def sl(j, r=r):  # slope between window points j-1 and j
            return (e[j] - e[j - 1]) / (g[r[j]] - g[r[j - 1]])

        z = np.zeros(6)
        m3 = sl(3)
        m1 = sl(1) if i >= 2 else z
        m2 = sl(2) if i >= 1 else z
        m4 = sl(4) if i < n - 2 else z
        m5 = sl(5) if i < n - 3 else z
        if i == 0:
            m2 = 2 * m3 - m4
            m1 = 2 * m2 - m3
        elif i == 1:
            m1 = 2 * m2 - m3
        elif i == n - 3:
            m5 = 2 * m4 - m3
        elif i == n - 2:
            m4 = 2 * m3 - m2
            m5 = 2 * m4 - m3
        S[i] = np.array([m1, m2, m3, m4, m5])
    return S


class Akima2D:
    """OpenMDAO's ``InterpND(method="akima", extrapolate=True)`` on 2-D tables, vectorized over the
    points and over several tables on the same grid.

    Parameters
    ----------
    grids : (ndarray, ndarray)   breakpoints of the outer and the inner argument (strictly increasing)
    values : ndarray             tables, shape ``(ntables, len(grids[0]), len(grids[1]))`` (or one
                                 table without the first axis)
    """

    def __init__(self, grids, values):
        g0, g1 = (np.asarray(g, dtype=float) for g in grids)
        v = np.asarray(values, dtype=float)
        if v.ndim == 2:
            v = v[None]
        if v.shape[1:] != (len(g0), len(g1)):
            raise ValueError(f"Akima2D: values shape {v.shape[1:]}, grids {len(g0)} x {len(g1)}")
        if not self.supported((g0, g1)):
            raise ValueError("Akima2D: needs at least five breakpoints per argument")
        self.g0, self.g1 = g0, g1
        n1 = len(g1)
        # inner cell polynomials of every row of every table: cells -1 (below the grid), 0..n1-2,
        # n1-1 (above), stored at column cell + 1, beside the breakpoint each cell's dx starts at
        idx = np.arange(n1 - 1)
        win = np.clip(idx[:, None] + np.arange(-2, 4)[None, :], 0, n1 - 1)  # (cells, 6)
        vw = v[:, :, win]  # (tables, rows, cells, 6)
        m1, m2, m3, m4, m5 = _slopes(vw, g1, idx, n1)
        b, bp1, _ = _weights(m1, m2, m3, m4, m5)
        h = 1.0 / (g1[idx + 1] - g1[idx])
        K = np.zeros(v.shape[:2] + (n1 + 1, 4))  # (tables, rows, cells + 2, [a b c d])
        K[:, :, 1:n1, 0], K[:, :, 1:n1, 1] = v[:, :, idx], b
        K[:, :, 1:n1, 2] = (3 * m3 - 2 * b - bp1) * h
        K[:, :, 1:n1, 3] = (b + bp1 - 2 * m3) * h * h
        K[:, :, 0, 0], K[:, :, 0, 1] = v[:, :, 0], b[:, :, 0]  # below: value and left slope of cell 0
        K[:, :, n1, 0], K[:, :, n1, 1] = v[:, :, n1 - 1], bp1[:, :, n1 - 2]  # above: the last cell's right end
        self._K = np.ascontiguousarray(K.transpose(1, 2, 0, 3))  # (rows, cells + 2, tables, 4)
        self._x1ref = np.concatenate([[g1[0]], g1[:-1], [g1[-1]]])
        self._S = _outer_matrices(g0)
        self._h0 = 1.0 / np.diff(g0)
        self._win = np.arange(-2, 4)

    @staticmethod
    def supported(grids) -> bool:
        """True for a 2-D table with at least five breakpoints per argument."""
        return len(grids) == 2 and all(len(g) >= 5 for g in grids)

    def __call__(self, x0, x1):
        """Values and partials (d/dx0, d/dx1) of every table at the points (x0, x1) (1-D arrays of
        equal length, real or complex); each of shape (points, tables)."""
        x0, x1 = np.asarray(x0), np.asarray(x1)
        g0, n0 = self.g0, len(self.g0)
        # inner: the six rows around each point's outer cell, on the point's inner cell
        i1, e1 = _bracket(self.g1, x1)
        col = np.where(e1 == -1, 0, np.where(e1 == 1, len(self.g1), i1 + 1))
        t = (x1 - self._x1ref[col])[:, None, None]
        i0, e0 = _bracket(g0, x0)
        rows = np.clip(i0[:, None] + self._win, 0, n0 - 1)  # (points, 6)
        k = self._K[rows, col[:, None]]  # (points, 6, tables, 4)
        a, b, cc, d = k[..., 0], k[..., 1], k[..., 2], k[..., 3]
        val = a + t * (b + t * (cc + t * d))  # (points, 6, tables)
        dval = b + t * (2.0 * cc + 3.0 * d * t)
        # outer Akima spline through the six inner values (slopes by the cell's end-rule matrix)
        S = self._S[i0]
        m = np.einsum("pkj,pjt->kpt", S, val)
        dm = np.einsum("pkj,pjt->kpt", S, dval)
        m1, m2, m3, m4, m5 = m
        dm1, dm2, dm3, dm4, dm5 = dm
        bo, bp1, (w2, w31, bpos, j1, w32, w4, bp1pos, j2) = _weights(m1, m2, m3, m4, m5)
        h = self._h0[i0][:, None]
        inside, above = (e0 == 0)[:, None], (e0 == 1)[:, None]
        a_o = np.where(above, val[:, 3], val[:, 2])
        b_o = np.where(above, bp1, bo)
        c_o = np.where(inside, (3 * m3 - 2 * bo - bp1) * h, 0.0)
        d_o = np.where(inside, (bo + bp1 - 2 * m3) * h * h, 0.0)
        dx = (x0 - np.where(e0 == -1, g0[0], np.where(e0 == 1, g0[i0 + 1], g0[i0])))[:, None]
        f = a_o + dx * (b_o + dx * (c_o + dx * d_o))
        df0 = b_o + dx * (2.0 * c_o + 3.0 * d_o * dx)
        # d/dx1 through the inner derivatives
        dw2 = np.where((m4 - m3) < 0, dm3 - dm4, dm4 - dm3)
        dw3 = np.where((m2 - m1) < 0, dm1 - dm2, dm2 - dm1)
        dw3b = np.where((m5 - m4) < 0, dm4 - dm5, dm5 - dm4)
        dw4 = np.where((m3 - m2) < 0, dm2 - dm3, dm3 - dm2)
        with np.errstate(invalid="ignore", divide="ignore"):
            dbpos = ((dm2 * w2 + m2 * dw2 + dm3 * w31 + m3 * dw3) - bpos * (dw2 + dw3)) / (w2 + w31)
            dbp1pos = ((dm3 * w32 + m3 * dw3b + dm4 * w4 + m4 * dw4) - bp1pos * (dw3b + dw4)) / (w32 + w4)
        db = np.where(j1, dbpos, 0.5 * (dm2 + dm3))
        dbp1 = np.where(j2, dbp1pos, 0.5 * (dm3 + dm4))
        da = np.where(above, dval[:, 3], dval[:, 2])
        dbo = np.where(above, dbp1, db)
        cd = np.where(inside, dx * ((3 * dm3 - 2 * db - dbp1) * h + dx * ((db + dbp1 - 2 * dm3) * h * h)), 0.0)
        df1 = da + dx * (dbo + cd)
        return f, df0, df1
