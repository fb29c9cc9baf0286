"""Shared thermodynamic helpers for the engine elements (not a component).

Wraps :mod:`quadrotor_eap.properties.gas` (the single source of gas properties) with:

* complex-step-safe inverses ``T_from_h``/``T_from_phi``: the real Newton inverse of ``gas`` followed
  by one Newton correction evaluated with the (possibly complex) arguments, which carries a
  complex-step perturbation exactly to first order;
* :func:`isentropic_T`, the isentropic end temperature and its partials, used by the compressor,
  the turbine, the turbine map and the nozzle (one function, called from each);
* unit-conversion constants computed from OpenMDAO's unit table (no hand-typed factors).
"""

from __future__ import annotations

import numpy as np
import openmdao.api as om
from openmdao.utils.units import convert_units

from ..properties import gas

BTU_S_PER_HP = float(convert_units(1.0, "hp", "Btu/s"))  # 0.7068 Btu/s per hp
KW_PER_BTU_S = float(convert_units(1.0, "Btu/s", "kW"))  # 1.055 kW per Btu/s
FT2_S2_PER_BTU_LBM = float(convert_units(1.0, "Btu/lbm", "ft**2/s**2"))  # 25037 (g_c * J)
FT_S_PER_KN = float(convert_units(1.0, "kn", "ft/s"))  # 1.6878
S_PER_HR = float(convert_units(1.0, "h", "s"))  # 3600


def real(x):
    """Real part (for range checks and messages only)."""
    return np.real(np.asarray(x))


def guard(name, func, *args):
    """Call a gas-property function; turn a range error into an AnalysisError naming ``name``."""
    try:
        return func(*args)
    except gas.PropertyRangeError as exc:
        raise om.AnalysisError(f"{name}: {exc}") from None


def _invert(fdf, target, far, T0, name, what):
    """Real Newton inverse of a gas-property function, started from ``T0`` (a caller's estimate,
    typically within a few percent, so 2-4 iterations suffice); ``fdf(T, far)`` returns the function
    and its derivative."""
    T = np.array(np.broadcast_to(T0, np.broadcast(target, far, T0).shape), dtype=float)
    for _ in range(40):
        Tc = np.clip(T, gas.T_MIN, gas.T_MAX)
        fv, dfv = guard(name, fdf, Tc, far)
        dT = fv - target
        dT = dT / dfv
        T = Tc - dT
        if (np.abs(dT) <= 1e-12 * Tc).all():
            break
    else:
        raise om.AnalysisError(f"{name}: {what} inverse of the gas properties did not converge")
    if (T < gas.T_MIN).any() or (T > gas.T_MAX).any():
        raise om.AnalysisError(
            f"{name}: temperature {T} degR outside the gas-property range {gas.T_MIN}-{gas.T_MAX} degR"
        )
    return T


def T_from_h(hv, far, name="engine", T0=None):
    """T (degR) with h(T, far) = hv; complex-step safe (real Newton, then one correction step with
    the complex arguments, exact to first order in the perturbation). ``T0``: starting estimate."""
    hv = np.asarray(hv)
    far = np.asarray(far) + 0.0 * hv
    hr, fr = real(hv), real(far)
    if T0 is None:
        T0 = gas.T_REF + hr / 0.26
    Tr = _invert(gas.h_and_cp, hr, fr, real(T0), name, "T(h)")
    hh, cc = gas.h_and_cp(Tr, far)
    return Tr + (hv - hh) / cc


def T_from_phi(pv, far, name="engine", T0=None):
    """T (degR) with phi(T, far) = pv; complex-step safe (as :func:`T_from_h`)."""
    pv = np.asarray(pv)
    far = np.asarray(far) + 0.0 * pv
    pr, fr = real(pv), real(far)
    if T0 is None:
        T0 = gas.T_REF * np.exp(np.clip(pr / 0.26, -0.3, 2.0))
    Tr = _invert(gas.phi_and_dphi_dT, pr, fr, real(T0), name, "T(phi)")
    return Tr + (pv - gas.phi(Tr, far)) * Tr / gas.cp(Tr, far)


def isentropic_T(T_in, far, ln_pr, name="engine"):
    """Isentropic end temperature for a total-pressure ratio ``exp(ln_pr)`` = P_out/P_in.

    phi(Ts, far) = phi(T_in, far) + R(far) * ln_pr.  Returns ``Ts`` and its partials with respect to
    ``T_in``, ``ln_pr`` and ``far`` (dict keys ``'T'``, ``'lnpr'``, ``'far'``).
    """
    phi_in = guard(name, gas.phi, T_in, far)
    cp_in = gas.cp(T_in, far)
    phis = phi_in + gas.R_gas(far) * ln_pr
    Ts = T_from_phi(phis, far, name, T0=real(T_in * np.exp(gas.R_gas(far) * ln_pr / cp_in)))
    dphis_dT = gas.cp(Ts, far) / Ts
    d = {
        "T": (cp_in / T_in) / dphis_dT,
        "lnpr": gas.R_gas(far) / dphis_dT,
        "far": (gas.dphi_dfar(T_in, far) + gas.dR_dfar(far) * ln_pr - gas.dphi_dfar(Ts, far)) / dphis_dT,
    }
    return Ts, d


def declare_diag(comp, of, wrt, nn):
    """Declare diagonal (node-by-node) partials of ``of`` with respect to each name in ``wrt``."""
    ar = np.arange(nn)
    if wrt:  # one declaration for every name (OpenMDAO resolves the list; one call each cost setup time)
        comp.declare_partials(of, list(wrt), rows=ar, cols=ar)


class CachedState:
    """Mixin: ``self._state(inputs)`` evaluated once per distinct input vector, so that
    ``compute_partials`` reuses what ``compute`` just evaluated (gas-property calls dominate run
    time). The cache key is a copy of the component's whole input vector (real or complex)."""

    def _cached_state(self, inputs):
        x = inputs.asarray()
        c = getattr(self, "_state_cache", None)
        if c is not None and c[0].dtype == x.dtype and np.array_equal(c[0], x):
            return c[1]
        try:
            st = self._state(inputs)
        except gas.PropertyRangeError as exc:
            raise om.AnalysisError(f"{self.pathname}: {exc}") from None
        self._state_cache = (
            x.copy(),
            tuple(np.copy(v) if isinstance(v, np.ndarray) else v for v in st) if isinstance(st, tuple) else st,
        )
        return self._state_cache[1]
