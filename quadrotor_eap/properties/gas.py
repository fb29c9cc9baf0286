"""Ideal-gas thermodynamic properties of dry air and of the combustion products of Jet-A in air.

Source: P. P. Walsh and P. Fletcher, *Gas Turbine Performance*, 2nd ed., Blackwell, 2004, Chapter 3,
formulae F3.23-F3.26 (polynomials for dry air and for the products of kerosene combustion)::

    cp(T, far) = sum_{i=0..8} A_i TZ^i  +  far/(1+far) * sum_{i=0..7} B_i TZ^i     [kJ/(kg K)]
    TZ = T[K] / 1000

with A = (0.992313, 0.236688, -1.852148, 6.083152, -8.893933, 7.097112, -3.234725, 0.794571,
-0.081873) and B = (-0.718874, 8.747481, -15.863157, 17.254096, -10.233795, 3.081778, -0.361112,
-0.003919). (Coefficients cross-checked against an independent transcription, pyavia
``ImperfectGas`` ``F3.23_A_Air``/``F3.24_B``, and tested against CoolProp air within 0.5 %.)
Walsh & Fletcher state validity 200-2000 K (360-3600 degR); this module accepts 360-4000 degR
(200-2222 K) so solver iterates near the top are not rejected, but 3600-4000 degR is an
extrapolation of the polynomial: it stays smooth, yet cp of the products flattens and falls by up
to ~0.6 % there instead of rising, so results above 3600 degR are less accurate (the turboshaft
cycle stays well below). Compared with CoolProp dry air (Lemmon) cp is within 0.4 % over
400-1200 degR (tested).

Enthalpy and the entropy function are the closed-form integrals of that polynomial (the ln term
appears in ``phi``). **Reference state** (our choice, not W&F's integration constants A9/A10, B8/B9):
``h(T_ref, far) = 0`` and ``phi(T_ref, far) = 0`` for every ``far``, with ``T_ref = 518.67 degR``
(288.15 K, the ISA sea-level temperature at which W&F quote the fuel heating value). A combustor
energy balance with fuel entering at ``T_ref`` is then simply
``(1 + far) * h(T4, far) = h(T3, 0) + far * eta * LHV``.

Gas constant: Jet-A is taken as CH_1.9 burned completely (CO2 + H2O), so per unit mass of air the
mole number grows by ``far * y / (4 M_fuel)``::

    R(far) = Ru * (1/M_air + far * y / (4 M_fuel)) / (1 + far),   y = 1.9

(a very weak dependence, as in Walsh & Fletcher's own gas-constant fit: R falls by 0.02 % at far = 0.02.)

Units: T in degR, far dimensionless (fuel mass / air mass; 0 for air), cp and phi and R in
Btu/(lbm*degR), h in Btu/lbm. Every function is vectorized (numpy broadcasting) and complex-step
safe; range checks are done on real inputs only and raise :class:`PropertyRangeError` (a
``ValueError``) naming the range. Isentropic relation: ``ln(P2/P1) = (phi(T2) - phi(T1)) / R``.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "PropertyRangeError",
    "T_MIN",
    "T_MAX",
    "FAR_MAX",
    "T_REF",
    "cp",
    "dcp_dT",
    "dcp_dfar",
    "h",
    "dh_dT",
    "dh_dfar",
    "phi",
    "dphi_dT",
    "dphi_dfar",
    "h_and_cp",
    "phi_and_dphi_dT",
    "R_gas",
    "dR_dfar",
    "gamma",
    "dgamma_dT",
    "cp_gamma",
    "dgamma_dfar",
    "T_from_h",
    "T_from_phi",
]


class PropertyRangeError(ValueError):
    """A property function was called outside its valid range."""


# --- coefficients (Walsh & Fletcher F3.23 / F3.24), kJ/(kg K) with TZ = T[K]/1000 -------------
_A = np.array([0.992313, 0.236688, -1.852148, 6.083152, -8.893933, 7.097112, -3.234725, 0.794571, -0.081873])
_B = np.array([-0.718874, 8.747481, -15.863157, 17.254096, -10.233795, 3.081778, -0.361112, -0.003919])

# --- unit conversions (exact, International Table Btu) ----------------------------------------
_KJKGK_PER_BTULBMR = 4.1868  # 1 Btu/(lbm R) = 4.1868 kJ/(kg K)
_KJKG_PER_BTULBM = 2.326  # 1 Btu/lbm = 2.326 kJ/kg
_K_PER_R = 1.0 / 1.8

# --- gas constant ---------------------------------------------------------------------------
_M_AIR = 28.9647  # g/mol, dry air
_Y_FUEL = 1.9  # Jet-A as CH_1.9
_M_FUEL = 12.011 + 1.008 * _Y_FUEL  # g/mol of CH_1.9
_N_AIR = 1.0 / _M_AIR  # mol per g of air
_DN_FAR = _Y_FUEL / (4.0 * _M_FUEL)  # extra product moles per g of fuel

T_MIN = 360.0  # degR
T_MAX = 4000.0  # degR
FAR_MAX = 0.068  # about stoichiometric for CH_1.9 in air
T_REF = 518.67  # degR, h = phi = 0 here


def _out_of_range(x, lo, hi) -> bool:
    """True when a real ``x`` (scalar or array) has a value outside [lo, hi] or a non-finite one;
    complex ``x`` (a complex-step perturbation) is never range-checked. Two reductions (min, max)
    instead of five ``np.any`` passes: NaN propagates through min/max and fails the comparison."""
    if isinstance(x, float):  # Python float and numpy float64
        return not (lo <= x <= hi)
    if type(x) is np.ndarray:
        if x.dtype.kind == "c":
            return False
        if x.size == 0:
            return False
        if x.dtype.kind != "f":
            x = x.astype(float)
        if x.size <= _SMALL:  # Python comparisons: a tenth of numpy's per-call cost on small arrays
            for v in x.ravel().tolist():
                if not (lo <= v <= hi):  # NaN fails the comparison
                    return True
            return False
        return not (lo <= x.min() and x.max() <= hi)
    if np.iscomplexobj(x):
        return False
    xa = np.asarray(x, dtype=float)
    return xa.size > 0 and not (lo <= xa.min() and xa.max() <= hi)


def check_range(T=None, far=None):
    """Range checks on real inputs only (complex-step perturbations are not range-checked): a
    PropertyRangeError naming the variable when T or far is outside the tables."""
    if T is not None and _out_of_range(T, T_MIN, T_MAX):
        Ta = np.asarray(T, dtype=float)
        bad = Ta[~((Ta >= T_MIN) & (Ta <= T_MAX))]
        raise PropertyRangeError(
            f"gas properties: temperature {bad.ravel()[:3]} degR outside the valid range {T_MIN}-{T_MAX} degR"
        )
    if far is not None and _out_of_range(far, 0.0, FAR_MAX):
        fa = np.asarray(far, dtype=float)
        bad = fa[~((fa >= 0.0) & (fa <= FAR_MAX))]
        raise PropertyRangeError(
            f"gas properties: fuel-air ratio {bad.ravel()[:3]} outside the valid range 0-{FAR_MAX}"
        )


def _poly(c, x):
    """sum c_i x^i (Horner; ``c`` a tuple of floats or an array). The same operations, in the same
    order, as ``out = 0 + c[-1]; out = out * x + c_i``, in place after the first step."""
    c = _COEF.get(id(c), c)
    out = x * c[-1] + c[-2]
    if type(out) is np.ndarray:
        for ci in c[-3::-1]:
            out *= x
            out += ci
    else:
        for ci in c[-3::-1]:
            out = out * x + ci
        if type(out) is float:  # a Python float argument: numpy scalar, as before
            out = np.float64(out)
    return out


def _dpoly_c(c):
    return c[1:] * np.arange(1, len(c))


def _ipoly_c(c):
    return np.concatenate([[0.0], c / np.arange(1, len(c) + 1)])


def _ipoly_over_x_c(c):
    return np.concatenate([[0.0], c[1:] / np.arange(1, len(c))])


def _ipoly(c, x):
    """integral of sum c_i x^i dx = sum c_i/(i+1) x^(i+1)."""
    return _poly(_DERIVED[id(c)][1] if id(c) in _DERIVED else _ipoly_c(c), x)


def _ipoly_over_x(c, x):
    """integral of sum c_i x^(i-1) dx = c_0 ln x + sum_{i>=1} c_i/i x^i."""
    ci = _DERIVED[id(c)][2] if id(c) in _DERIVED else _ipoly_over_x_c(c)
    return c[0] * np.log(x) + _poly(ci, x)


# derived coefficient arrays of _A and _B, computed once (the same numbers as computed per call)
_DERIVED = {id(c): (_dpoly_c(c), _ipoly_c(c), _ipoly_over_x_c(c)) for c in (_A, _B)}
# Horner steps use Python floats (the same float64 values; cheaper to combine with arrays)
_COEF = {id(c): tuple(float(v) for v in c) for c in (_A, _B) + tuple(a for d in _DERIVED.values() for a in d)}


def _pair_coef(ca, cb):
    """Coefficients of two polynomials stacked for one Horner pass (the shorter padded with leading
    zeros at the top degree: 0 * x + c exactly equals c, so each row is bit-identical to _poly)."""
    n = max(len(ca), len(cb))
    pad = lambda c: np.concatenate([np.asarray(c, dtype=float), np.zeros(n - len(c))])  # noqa: E731
    return np.stack([pad(ca), pad(cb)], axis=1)  # shape (n, 2)


def _poly_pair(C, x):
    """``(_poly(ca, x), _poly(cb, x))`` for the stacked coefficients ``C`` (see _pair_coef) in one
    Horner pass over a (2, ...) array: half the numpy calls, the same operations per element."""
    xa = np.asarray(x)
    if xa.dtype.kind == "f" and xa.size <= _SMALL:
        return _poly_pair_small(C, xa)
    sh = (2,) + (1,) * xa.ndim
    out = C[-1].reshape(sh) * xa + C[-2].reshape(sh)
    for ci in C[-3::-1]:
        out *= xa
        out += ci.reshape(sh)
    return out[0], out[1]


#: arrays up to this size take the scalar Horner loop (numpy's per-call cost dominates there)
_SMALL = 12
_PAIR_TUPLES: dict[int, tuple[tuple[float, ...], tuple[float, ...]]] = {}


def _poly_pair_small(C, xa):
    """_poly_pair of a small real array by Python float arithmetic: the same IEEE double operations
    in the same order per element (bit-identical), without numpy's per-call overhead."""
    tc = _PAIR_TUPLES.get(id(C))
    if tc is None:
        tc = _PAIR_TUPLES[id(C)] = (tuple(float(v) for v in C[::-1, 0]), tuple(float(v) for v in C[::-1, 1]))
    ca, cb = tc
    ra, rb = [], []
    for v in xa.ravel().tolist():
        a = ca[0] * v + ca[1]
        for c in ca[2:]:
            a = a * v + c
        b = cb[0] * v + cb[1]
        for c in cb[2:]:
            b = b * v + c
        ra.append(a)
        rb.append(b)
    if xa.ndim == 0:
        return np.float64(ra[0]), np.float64(rb[0])
    return np.array(ra).reshape(xa.shape), np.array(rb).reshape(xa.shape)


def _tz(T):
    return T * (_K_PER_R / 1000.0)


def _ff(far):
    """far/(1+far) (fuel mass fraction of the products) and its derivative."""
    return far / (1.0 + far), 1.0 / (1.0 + far) ** 2


_TZ_REF = _tz(T_REF)

# stacked (A, B) coefficients: cp, d cp / dT, h and phi (polynomial part) in one Horner pass each
_P_CP = _pair_coef(_A, _B)
_P_DCP = _pair_coef(_DERIVED[id(_A)][0], _DERIVED[id(_B)][0])
_P_H = _pair_coef(_DERIVED[id(_A)][1], _DERIVED[id(_B)][1])
_P_PHI = _pair_coef(_DERIVED[id(_A)][2], _DERIVED[id(_B)][2])


# --- cp --------------------------------------------------------------------------------------
def cp(T, far=0.0):
    """Specific heat at constant pressure, Btu/(lbm*degR)."""
    sm = _small(T, far)
    if sm is not None:
        return np.array(_cp_small(sm[0], sm[1]))
    check_range(T, far)
    pa, pb = _poly_pair(_P_CP, _tz(T))
    return (pa + _ff(far)[0] * pb) / _KJKGK_PER_BTULBMR


def dcp_dT(T, far=0.0):
    """d cp / d T, Btu/(lbm*degR^2)."""
    sm = _small(T, far)
    if sm is not None:
        xs, gs, _ts = sm
        return np.array(
            [(a + g * b) * _TZF / _KR for a, b, g in zip(_horner(_C_DCP[0], xs), _horner(_C_DCP[1], xs), gs)]
        )
    check_range(T, far)
    da, db = _poly_pair(_P_DCP, _tz(T))
    return (da + _ff(far)[0] * db) * (_K_PER_R / 1000.0) / _KJKGK_PER_BTULBMR


def dcp_dfar(T, far=0.0):
    """d cp / d far, Btu/(lbm*degR)."""
    check_range(T, far)
    return _ff(far)[1] * _poly(_B, _tz(T)) / _KJKGK_PER_BTULBMR + 0.0 * T


# --- enthalpy ----------------------------------------------------------------------------------
_IA_REF, _IB_REF = _ipoly(_A, _TZ_REF), _ipoly(_B, _TZ_REF)


def _h_parts(T):
    ia, ib = _poly_pair(_P_H, _tz(T))
    ha = (ia - _IA_REF) * 1000.0 / _KJKG_PER_BTULBM
    hb = (ib - _IB_REF) * 1000.0 / _KJKG_PER_BTULBM
    return ha, hb


def h(T, far=0.0):
    """Specific enthalpy, Btu/lbm, zero at T_REF = 518.67 degR for every far."""
    sm = _small(T, far)
    if sm is not None:
        return np.array(_h_small(sm[0], sm[1]))
    check_range(T, far)
    ha, hb = _h_parts(T)
    return ha + _ff(far)[0] * hb


def dh_dT(T, far=0.0):
    """d h / d T = cp, Btu/(lbm*degR)."""
    return cp(T, far)


def dh_dfar(T, far=0.0):
    """d h / d far, Btu/lbm."""
    sm = _small(T, far)
    if sm is not None:
        rb = _H_REF[1]
        return np.array(
            [k * ((b - rb) * 1000.0 / _KH) for k, b in zip(_dff_small(far, len(sm[0])), _horner(_C_H[1], sm[0]))]
        )
    check_range(T, far)
    return _ff(far)[1] * _h_parts(T)[1]


# --- entropy function ----------------------------------------------------------------------------
_IOA_REF, _IOB_REF = _ipoly_over_x(_A, _TZ_REF), _ipoly_over_x(_B, _TZ_REF)


def _phi_parts(T):
    x = _tz(T)
    qa, qb = _poly_pair(_P_PHI, x)
    lx = np.log(x)
    pa = (_A[0] * lx + qa - _IOA_REF) / _KJKGK_PER_BTULBMR
    pb = (_B[0] * lx + qb - _IOB_REF) / _KJKGK_PER_BTULBMR
    return pa, pb


def phi(T, far=0.0):
    """Entropy function phi = integral_{T_REF}^{T} cp/T dT, Btu/(lbm*degR); ln(P2/P1) = dphi/R."""
    sm = _small(T, far)
    if sm is not None:
        return np.array(_phi_small(T, sm[0], sm[1]))
    check_range(T, far)
    pa, pb = _phi_parts(T)
    return pa + _ff(far)[0] * pb


def dphi_dT(T, far=0.0):
    """d phi / d T = cp / T, Btu/(lbm*degR^2)."""
    return cp(T, far) / T


def dphi_dfar(T, far=0.0):
    """d phi / d far, Btu/(lbm*degR)."""
    sm = _small(T, far)
    if sm is not None:
        rb, lx = _PHI_REF[1], np.log(T * _TZF).tolist()
        return np.array(
            [
                k * ((_B0 * lv + b - rb) / _KR)
                for k, b, lv in zip(_dff_small(far, len(sm[0])), _horner(_C_PHI[1], sm[0]), lx)
            ]
        )
    check_range(T, far)
    return _ff(far)[1] * _phi_parts(T)[1]


# --- fused pairs (one range check; each value bit-identical to its own function) --------------
def h_and_cp(T, far=0.0):
    """``(h(T, far), cp(T, far))`` with one range check (the Newton inverse T(h) needs both)."""
    sm = _small(T, far)
    if sm is not None:
        return np.array(_h_small(sm[0], sm[1])), np.array(_cp_small(sm[0], sm[1]))
    check_range(T, far)
    ha, hb = _h_parts(T)
    pa, pb = _poly_pair(_P_CP, _tz(T))
    f = _ff(far)[0]
    return ha + f * hb, (pa + f * pb) / _KJKGK_PER_BTULBMR


def phi_and_dphi_dT(T, far=0.0):
    """``(phi(T, far), dphi_dT(T, far))`` with one range check (the Newton inverse T(phi))."""
    sm = _small(T, far)
    if sm is not None:
        return np.array(_phi_small(T, sm[0], sm[1])), np.array([c / v for c, v in zip(_cp_small(sm[0], sm[1]), sm[2])])
    check_range(T, far)
    qa, qb = _phi_parts(T)
    pa, pb = _poly_pair(_P_CP, _tz(T))
    f = _ff(far)[0]
    return qa + f * qb, (pa + f * pb) / _KJKGK_PER_BTULBMR / T


# --- small real arrays: one fused pass in Python floats ------------------------------------------
# The model calls these functions ~50,000 times per sweep on arrays of 1-5 points, where each numpy
# call costs more than the arithmetic. For a real float64 vector T of at most _SMALL points with far
# a float or a float64 vector of T's shape, the functions below evaluate the range check, the Horner
# passes and the far mixing element by element in Python floats: the same IEEE double operations in
# the same order as the array code above (bit-identical results; the logarithm stays numpy's).
# Anything else (complex, other shapes, a value out of range: the array code raises) returns None
# and the caller takes the array path.
_TZF = _K_PER_R / 1000.0
_KR = float(_KJKGK_PER_BTULBMR)
_KH = float(_KJKG_PER_BTULBM)
_C_CP = tuple(tuple(float(v) for v in _P_CP[::-1, j]) for j in (0, 1))
_C_DCP = tuple(tuple(float(v) for v in _P_DCP[::-1, j]) for j in (0, 1))
_C_H = tuple(tuple(float(v) for v in _P_H[::-1, j]) for j in (0, 1))
_C_PHI = tuple(tuple(float(v) for v in _P_PHI[::-1, j]) for j in (0, 1))
_H_REF = (float(_IA_REF), float(_IB_REF))
_PHI_REF = (float(_IOA_REF), float(_IOB_REF))
_A0, _B0 = float(_A[0]), float(_B[0])


def _small(T, far):
    """``(TZ values, far/(1+far) values, T values)`` as lists of floats (far broadcast to T's
    length) when the fused path applies and every value is in range; None otherwise."""
    if type(T) is not np.ndarray or T.ndim != 1 or T.dtype.char != "d" or T.size > _SMALL:
        return None
    ts = T.tolist()
    for v in ts:
        if not (T_MIN <= v <= T_MAX):  # NaN fails too
            return None
    if isinstance(far, float):
        if not (0.0 <= far <= FAR_MAX):
            return None
        gs = [far / (1.0 + far)] * len(ts)
    elif type(far) is np.ndarray and far.shape == T.shape and far.dtype.char == "d":
        fs = far.tolist()
        for f in fs:
            if not (0.0 <= f <= FAR_MAX):
                return None
        gs = [f / (1.0 + f) for f in fs]
    else:
        return None
    return [v * _TZF for v in ts], gs, ts


def _dff_small(far, n):
    """d(far/(1+far))/dfar = 1/(1+far)^2 for the fused path, as :func:`_ff` computes it: a Python
    power for a scalar far, numpy's square (t*t) for a vector (n values either way)."""
    if isinstance(far, float):
        return [1.0 / (1.0 + far) ** 2] * n
    return [1.0 / (t * t) for t in (1.0 + f for f in far.tolist())]


def _horner(c, xs):
    """``[sum c_i x^i for x in xs]`` for the reversed coefficient tuple ``c`` (highest degree
    first), the operations of :func:`_poly_pair_small`."""
    c0, c1, rest = c[0], c[1], c[2:]
    out = []
    for x in xs:
        a = c0 * x + c1
        for ci in rest:
            a = a * x + ci
        out.append(a)
    return out


def _cp_small(xs, gs):
    """cp at the reduced temperatures ``xs`` (TZ) with the fuel fractions ``gs`` = far/(1+far)."""
    return [(a + g * b) / _KR for a, b, g in zip(_horner(_C_CP[0], xs), _horner(_C_CP[1], xs), gs)]


def _h_small(xs, gs):
    ra, rb = _H_REF
    return [
        (a - ra) * 1000.0 / _KH + g * ((b - rb) * 1000.0 / _KH)
        for a, b, g in zip(_horner(_C_H[0], xs), _horner(_C_H[1], xs), gs)
    ]


def _phi_small(T, xs, gs):
    lx = np.log(T * _TZF).tolist()
    ra, rb = _PHI_REF
    return [
        (_A0 * lv + a - ra) / _KR + g * ((_B0 * lv + b - rb) / _KR)
        for a, b, g, lv in zip(_horner(_C_PHI[0], xs), _horner(_C_PHI[1], xs), gs, lx)
    ]


# --- gas constant and gamma ------------------------------------------------------------------------
_RU_BTU = 8.314462618 / _KJKGK_PER_BTULBMR  # Btu/(lbm R) * (g/mol): R = _RU_BTU * n[mol/g]


def R_gas(far=0.0):
    """Specific gas constant of air (far = 0) or its Jet-A combustion products, Btu/(lbm*degR)."""
    if type(far) is np.ndarray and far.ndim == 1 and far.dtype.char == "d" and far.size <= _SMALL:
        fs = far.tolist()
        if all(0.0 <= f <= FAR_MAX for f in fs):  # else the array code raises
            return np.array([_RU_BTU * (_N_AIR + f * _DN_FAR) / (1.0 + f) for f in fs])
    check_range(None, far)
    return _RU_BTU * (_N_AIR + far * _DN_FAR) / (1.0 + far)


def dR_dfar(far=0.0):
    """d R / d far, Btu/(lbm*degR)."""
    check_range(None, far)
    return _RU_BTU * (_DN_FAR - _N_AIR) / (1.0 + far) ** 2


def gamma(T, far=0.0):
    """Ratio of specific heats cp/cv = cp/(cp - R)."""
    c = cp(T, far)
    return c / (c - R_gas(far))


def dgamma_dT(T, far=0.0):
    """d gamma / d T, 1/degR."""
    c, r = cp(T, far), R_gas(far)
    return -r * dcp_dT(T, far) / (c - r) ** 2


def cp_gamma(T, far=0.0):
    """``(cp, dcp_dT, gamma, dgamma_dT)`` at ``(T, far)``, each bit-identical to its own function,
    with one evaluation of cp, dcp_dT and R (the TMS air-side elements need all four)."""
    c, dc, r = cp(T, far), dcp_dT(T, far), R_gas(far)
    return c, dc, c / (c - r), -r * dc / (c - r) ** 2


def dgamma_dfar(T, far=0.0):
    """d gamma / d far."""
    c, r = cp(T, far), R_gas(far)
    return (c * dR_dfar(far) - r * dcp_dfar(T, far)) / (c - r) ** 2


# --- inverses (real Newton, for initial guesses and tests) -----------------------------------------
def _newton(f, df, target, far, T0, what):
    target = np.asarray(target, dtype=float)
    far = np.asarray(far, dtype=float)
    check_range(None, far)
    # h and phi increase monotonically with T (cp > 0): the target must lie between the range ends
    f_lo, f_hi = f(T_MIN, far), f(T_MAX, far)
    if np.any(~np.isfinite(target)) or np.any(target < f_lo) or np.any(target > f_hi):
        raise PropertyRangeError(
            f"{what}: value {target.ravel()[:3]} corresponds to a temperature outside "
            f"the valid range {T_MIN}-{T_MAX} degR"
        )
    T = np.broadcast_to(np.asarray(T0, dtype=float), np.broadcast(target, far).shape).copy()
    for _ in range(60):
        # keep iterates inside the polynomial range while converging
        Tc = np.clip(T, T_MIN, T_MAX)
        dT = (f(Tc, far) - target) / df(Tc, far)
        T = Tc - dT
        if np.all(np.abs(dT) < 1e-10 * Tc):
            break
    else:
        raise PropertyRangeError(f"{what}: Newton inverse did not converge")
    check_range(T, far)
    return T


def T_from_h(h_val, far=0.0):
    """Temperature (degR) with h(T, far) = h_val (Btu/lbm). Real inputs only."""
    return _newton(h, cp, h_val, far, T_REF + np.asarray(h_val, dtype=float) / 0.26, "T_from_h")


def T_from_phi(phi_val, far=0.0):
    """Temperature (degR) with phi(T, far) = phi_val (Btu/(lbm*degR)). Real inputs only."""
    T0 = T_REF * np.exp(np.clip(np.asarray(phi_val, dtype=float) / 0.26, -0.3, 2.0))
    return _newton(phi, dphi_dT, phi_val, far, T0, "T_from_phi")
