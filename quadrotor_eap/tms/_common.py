"""Shared helpers of the TMS components: unit factors, the crossflow effectiveness correlation
(paper Eq. 14), its inverse (for initial guesses) and the subsonic nozzle flow function.

Every function here is vectorized and complex-step safe; derivatives are returned alongside values
so components and group initial guesses use the same code.
"""

from __future__ import annotations

import math
import operator

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

# --- unit factors (definitions, not physical parameters) --------------------------------------
BTU_S_PER_KW = convert_units(1.0, "kW", "Btu/s")  # 0.9478 Btu/s per kW
KW_PER_PSI_FT3_S = convert_units(1.0, "psi*ft**3/s", "kW")  # (lbm/s)*psi/(lbm/ft**3) -> kW
IN3_PER_FT3 = convert_units(1.0, "ft**3", "inch**3")  # 1728
CP_FT2_PER_BTU = convert_units(1.0, "Btu/(lbm*degR)", "ft**2/(s**2*degR)")  # 25037 (g_c * J)
P_MASS_PER_PSI = convert_units(1.0, "psi", "lbm/(ft*s**2)")  # 4633 (144 g_c)
FT2_PER_IN2 = convert_units(1.0, "inch**2", "ft**2")  # 1/144

# --- Eq. 14 exponents (empirical constants of the correlation) ---------------------------------
_E1 = 0.22
_E2 = 0.78


def crossflow_effectiveness(ntu, cr):
    """Paper Eq. 14 (crossflow, both fluids unmixed, Incropera Table 11.3 approximation):
    ``eps = 1 - exp[(1/CR) NTU^0.22 (exp(-CR NTU^0.78) - 1)]``.

    Returns ``(eps, deps_dntu, deps_dcr)``. Requires NTU > 0 and CR > 0 (real parts)."""
    g = np.exp(-cr * ntu**_E2)
    E = ntu**_E1 * (g - 1.0) / cr
    ex = np.exp(E)
    eps = 1.0 - ex
    dE_dntu = _E1 * ntu ** (_E1 - 1.0) * (g - 1.0) / cr - _E2 * g
    dE_dcr = -(ntu**_E1) * (g - 1.0) / cr**2 - ntu * g / cr
    return eps, -ex * dE_dntu, -ex * dE_dcr


def crossflow_ntu(eps, cr):
    """Inverse of :func:`crossflow_effectiveness` in NTU (real scalars; for initial guesses).
    Raises ``ValueError`` if ``eps`` is not in (0, 1)."""
    from scipy.optimize import brentq

    eps, cr = float(np.real(eps)), float(np.real(cr))
    if not 0.0 < eps < 1.0:
        raise ValueError(f"crossflow_ntu: effectiveness {eps:g} must be in (0, 1)")
    hi = 1.0
    while crossflow_effectiveness(hi, cr)[0] < eps:
        hi *= 2.0
        if hi > 1e8:
            raise ValueError(f"crossflow_ntu: effectiveness {eps:g} not reachable")
    return brentq(lambda n: crossflow_effectiveness(n, cr)[0] - eps, 1e-12, hi, xtol=1e-14, rtol=1e-14)


def nozzle_flow_function(pr, gam):
    """Subsonic isentropic flow function ``f = pr^(1/g) sqrt(2g/(g-1) (1 - pr^((g-1)/g)))`` with
    ``pr = Ps/Pt``, so that ``W = Cd A Pt f / sqrt(R Tt)``. Returns ``(f, df_dpr, df_dgam)``.
    Valid for the unchoked range ``pr_crit < pr < 1`` (callers check)."""
    a = 1.0 / gam
    b = 1.0 - a
    pb = pr**b
    one = 1.0 - pb
    f = pr**a * np.sqrt(2.0 / b * one)
    lnpr = np.log(pr)
    dlnf_dpr = a / pr - 0.5 * b * pr ** (b - 1.0) / one
    db_dg = a * a  # d((g-1)/g)/dg = 1/g^2
    dlnf_dg = -db_dg * lnpr - 0.5 * db_dg / b - 0.5 * pb * lnpr * db_dg / one
    return f, f * dlnf_dpr, f * dlnf_dg


def critical_pressure_ratio(gam):
    """Ps/Pt at which a convergent nozzle chokes, ``(2/(g+1))^(g/(g-1))``."""
    return (2.0 / (gam + 1.0)) ** (gam / (gam - 1.0))


def real(x):
    """Real part (for range checks and branch selection; complex-step safe)."""
    return np.real(x)


#: vectors up to this size are range-checked by Python comparisons (a numpy call per check costs
#: more than the comparisons on the 1-5 points of a TMS vector)
_SMALL = 16


def _reals(x):
    """The real parts of a small array as a list of Python floats; None for anything else."""
    if type(x) is np.ndarray and x.size <= _SMALL:
        return (x.real if x.dtype.kind == "c" else x).ravel().tolist()
    return None


def _any(x, cmp, bound) -> bool:
    """``np.any(cmp(real(x), bound))``: Python comparisons on a small array, numpy's otherwise (a NaN
    compares False either way)."""
    v = _reals(x)
    if v is None:
        return bool(np.any(cmp(np.real(x), bound)))
    return any(cmp(e, bound) for e in v)


def any_le(x, bound) -> bool:
    """``np.any(real(x) <= bound)``."""
    return _any(x, operator.le, bound)


def any_lt(x, bound) -> bool:
    """``np.any(real(x) < bound)``."""
    return _any(x, operator.lt, bound)


def any_gt(x, bound) -> bool:
    """``np.any(real(x) > bound)``."""
    return _any(x, operator.gt, bound)


def any_ge(x, bound) -> bool:
    """``np.any(real(x) >= bound)``."""
    return _any(x, operator.ge, bound)


def any_not_positive_finite(x) -> bool:
    """``np.any(real(x) <= 0) or not np.all(np.isfinite(real(x)))``: a value at or below 0, NaN or inf."""
    v = _reals(x)
    if v is None:
        r = np.real(x)
        return bool(np.any(r <= 0.0) or not np.all(np.isfinite(r)))
    return not all(0.0 < e < math.inf for e in v)


def add_coolant_inlet(comp, nn):
    """Declare the coolant stream entering an element (shared by every coolant-side element):
    ``W`` (lbm/s), ``T_in`` (degR), ``P_in`` (psi), vectors of ``nn``. The coolant's properties at
    the inlet (cp for Eq. 4) and its enthalpy (Eq. 7) come from the element's coolant table
    (option ``table``, see :func:`declare_coolant_table`), not from inputs, so ``dh/dT = cp`` holds
    by construction."""
    one = np.ones(nn)
    comp.add_input("W", val=one, units="lbm/s", desc="coolant mass flow")
    comp.add_input("T_in", val=550.0 * one, units="degR", desc="coolant inlet temperature")
    comp.add_input("P_in", val=30.0 * one, units="psi", desc="coolant inlet pressure")


def declare_coolant_table(comp, name="table"):
    """Declare the option naming the coolant property table (file in ``maps/`` or a path) of an
    element that evaluates coolant cp and enthalpy itself."""
    comp.options.declare(
        name,
        default="pgw30_properties.csv",
        types=str,
        desc="coolant property CSV (file in maps/ or path), see properties.coolant",
    )


def coolant_outlet(comp, tab, T_in, dh, inlet=None):
    """Paper Eq. 7 as NPSS's ``setTotal_hP`` does it: ``h_out = h(T_in) + dh`` (``dh = Q/W``,
    Btu/lbm) and ``T_out = T(h_out)`` on the coolant table ``tab``. Returns ``(T_out, cp_in,
    dcp_in/dT, cp_out, h_in)``; ``dT_out/dT_in = cp_in/cp_out`` and ``dT_out/d(dh) = 1/cp_out``.
    A failed inversion or an outlet at or below 0 degR raises ``om.AnalysisError``. ``inlet``: the
    caller's ``tab.enthalpy(T_in)`` (``(h_in, cp_in, dcp_in)``), when it has it already."""
    if any_not_positive_finite(T_in):
        raise om.AnalysisError(f"{comp.msginfo}: coolant inlet temperature {real(T_in)} degR must be finite, > 0")
    h_in, cp_in, dcp_in = tab.enthalpy(T_in) if inlet is None else inlet
    try:
        x = real(dh / cp_in)  # second-order guess: h(T_in + d) ~ h_in + cp d + cp' d^2/2
        T_out, cp_out = tab.temperature(h_in + dh, T_guess=real(T_in) + x - real(dcp_in / (2.0 * cp_in)) * x * x)
    except ValueError as err:
        raise om.AnalysisError(f"{comp.msginfo}: {err}") from None
    if any_le(T_out, 0.0) or any_le(cp_out, 0.0):
        raise om.AnalysisError(
            f"{comp.msginfo}: coolant outlet temperature {real(T_out)} degR is not physical (heat {real(dh)} Btu/lbm)"
        )
    return T_out, cp_in, dcp_in, cp_out, h_in
