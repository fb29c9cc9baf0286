"""Keep a converged solution when nothing changed: the computed initial guesses of the Newton groups
(``guess_nonlinear``) are estimates from the inputs; re-applying one when the inputs equal those of
the previous solve would throw the converged state away and cost a full Newton solve again.

Only a group's *external* inputs count (those whose source lies outside the group): the inputs
connected inside the group follow its own state, which the guess is about to set, and at the time
of the guess call they hold whatever the previous transfer left. Equality is up to round-off
(``UNCHANGED_RTOL``): an upstream Newton that re-converges to the last bit of another iterate must
not make a converged group throw its state away."""

from __future__ import annotations

import numpy as np

__all__ = ["inputs_unchanged", "external_values", "SecantPredictor", "forget", "UNCHANGED_RTOL", "NEAR_RTOL"]

_ATTR = "_qe_guess_inputs"
_MASK = "_qe_guess_mask"
_SECANT = "_qe_guess_secant"

#: inputs that differ by at most this relative amount (element by element) count as unchanged
UNCHANGED_RTOL = 1e-12

#: ``near`` fraction used by groups solved inside an outer Newton (the cooling loops in the coupled
#: thermal group): a smaller change of their inputs keeps the state the outer step gave them
NEAR_RTOL = 0.01


def _external_mask(system, inputs, exclude: tuple[str, ...] = ()):
    """``(mask, bounds)``: boolean mask over ``inputs.asarray()`` of the inputs whose source is outside
    ``system`` (less those fed by the source of an input named in ``exclude``, relative input names:
    an excluded quantity counts out wherever it is read), and the start offsets of each
    of those variables in the masked array (computed once per system and ``exclude``; ``(None, None)``
    when the layout cannot be matched, then every input counts as one)."""
    cache = getattr(system, _MASK, None)
    if cache is None:
        cache = {}
        setattr(system, _MASK, cache)
    lay = cache.get(exclude, False)
    if lay is not False:
        return lay
    lay = (None, None)
    try:
        path = system.pathname
        prefix = path + "." if path else ""
        parts, starts, n = [], [], 0
        skip = {system.get_source(prefix + name) for name in exclude}
        for name in inputs.keys():
            src = system.get_source(prefix + name)
            ext = not (prefix and src.startswith(prefix)) and src not in skip
            size = int(np.size(inputs[name]))
            parts.append(np.full(size, ext))
            if ext:
                starts.append(n)
                n += size
        m = np.concatenate(parts) if parts else np.zeros(0, dtype=bool)
        if m.size == inputs.asarray().size:
            lay = (m, np.array(starts, dtype=int))
    except Exception:  # pragma: no cover - a layout we cannot read: compare every input
        lay = (None, None)
    cache[exclude] = lay
    return lay


def external_values(system, inputs, exclude: tuple[str, ...] = ()) -> np.ndarray | None:
    """The real values of ``system``'s external inputs, less those fed by the source of an input named
    in ``exclude`` (relative input names), as one new float vector; None when the input layout cannot
    be read."""
    if not hasattr(inputs, "asarray"):
        return None
    mask, _starts = _external_mask(system, inputs, tuple(exclude))
    if mask is None:
        return None
    return np.array(np.real(inputs.asarray())[mask], dtype=float, copy=True)


def _same(a, b) -> bool:
    """Element-wise equality up to :data:`UNCHANGED_RTOL` (NaN never equal)."""
    if a is None or b is None or a.shape != b.shape:
        return False
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.abs(a - b) <= UNCHANGED_RTOL * np.maximum(np.abs(a), np.abs(b))))


def inputs_unchanged(system, inputs, near: float | None = None) -> bool:
    """True when every external input of ``system`` equals its value at the previous guess call, up
    to round-off (``UNCHANGED_RTOL`` relative, element by element; the outputs then hold that solve's
    solution). Records the current inputs for the next call. NaN inputs never count as unchanged.

    ``near`` (a fraction): instead, True when no external input variable moved by more than ``near``
    of its size (max-norm per variable, so a node crossing zero does not count as a large change).
    For a group inside an outer Newton: the outer step has already moved its state consistently, and
    re-applying a computed guess after a small change of the inputs would throw that away."""
    mask, starts = (None, None)
    if hasattr(inputs, "asarray"):
        cur = np.real(inputs.asarray())
        mask, starts = _external_mask(system, inputs)
        cur = np.array(cur[mask] if mask is not None else cur, dtype=float, copy=True)
    else:  # a plain mapping (direct calls in tests)
        vals = [np.real(np.ravel(v)).astype(float) for v in inputs.values()]
        cur = np.concatenate(vals) if vals else np.zeros(0)
        starts = np.cumsum([0] + [v.size for v in vals[:-1]]).astype(int) if vals else np.zeros(0, dtype=int)
    prev = getattr(system, _ATTR, None)
    setattr(system, _ATTR, cur)
    if prev is None or prev.shape != cur.shape:
        return False
    with np.errstate(invalid="ignore"):
        if near is None or starts is None or cur.size == 0:
            tol = UNCHANGED_RTOL if near is None else near
            return bool(np.all(np.abs(prev - cur) <= tol * np.maximum(np.abs(prev), np.abs(cur))))
        if not (np.all(np.isfinite(cur)) and np.all(np.isfinite(prev))):
            return False
        dv = np.maximum.reduceat(np.abs(prev - cur), starts)
        sv = np.maximum(np.maximum.reduceat(np.abs(prev), starts), np.maximum.reduceat(np.abs(cur), starts))
        return bool(np.all(dv <= near * sv))


def forget(problem_or_system) -> None:
    """Invalidate the recorded inputs of every system of a Problem's model, or of a system and its
    subsystems (call after restoring a cold initial state)."""
    root = getattr(problem_or_system, "model", problem_or_system)
    for s in root.system_iter(recurse=True, include_self=True):
        if hasattr(s, _ATTR):
            delattr(s, _ATTR)
        predictor = getattr(s, _SECANT, None)
        if predictor is not None:
            predictor.reset()


class SecantPredictor:
    """First-order continuation of a Newton group's state along one parameter per node.

    A warm Newton solve of a reused Problem starts from the last converged state. When only one
    scalar per node changed since the two previous converged solves (the engine's matched load),
    the state is extrapolated linearly through those two solutions instead,

        u = u1 + (s - s1) (u1 - u2) / (s1 - s2),

    which leaves a residual second order in the change (measured on the warm engine point: the
    residual norm at the start of the solve 8e-4 -> 1e-6 for a 1 % change of the demanded power, and
    one Newton iteration instead of two). Everything else the group reads (the "signature", its
    other external inputs) must be unchanged across the three solves, else there is no prediction.

    A node is predicted only when both the step ``s - s1`` and the history's spacing ``s1 - s2``
    lie within ``[min_step, max_step]``: below ``min_step`` an extrapolation would land inside the
    Newton tolerance with an error proportional to the step (a finite-difference step would then
    see it); above ``max_step`` the straight line is not trusted.

    The group owns one instance (attribute ``_qe_guess_secant``, which :func:`forget` resets, so a
    cold start never inherits a history) and calls :meth:`observe` at the start of every guess and
    :meth:`predict` where it sets its guess.
    """

    def __init__(self, names, min_step: float, max_step: float):
        self.names = tuple(names)
        self.min_step = float(min_step)
        self.max_step = float(max_step)
        self.reset()

    def reset(self) -> None:
        """Forget every recorded solution (a cold start)."""
        self._hist: list = []
        self._pending = None

    def observe(self, signature, outputs, param, converged: bool) -> None:
        """Record the state ``outputs`` holds now as the solution of the previous call's signature
        and ``param`` (the parameter the state was solved at), when ``converged``; else forget the
        history. ``signature`` is this call's, kept for the next observation."""
        prev, self._pending = self._pending, signature
        if prev is None or not converged:
            self._hist.clear()
            return
        entry = (
            prev,
            np.array(np.real(param), dtype=float, copy=True),
            {n: np.array(np.real(outputs[n]), dtype=float, copy=True) for n in self.names},
        )
        if self._hist and _same(self._hist[-1][0], prev) and _same(self._hist[-1][1], entry[1]):
            self._hist[-1] = entry  # the same solution again (unchanged inputs)
        else:
            self._hist.append(entry)
            del self._hist[:-2]

    def predict(self, signature, param):
        """``(mask, states)``: the nodes to predict and the extrapolated state of every name, or None
        when the history does not allow a prediction for ``signature`` at ``param``."""
        if len(self._hist) < 2:
            return None
        (sig2, s2, u2), (sig1, s1, u1) = self._hist
        if not (_same(sig2, sig1) and _same(sig1, signature)):
            return None
        s = np.real(param)
        d, step = s1 - s2, s - s1
        ok = np.abs(d) >= self.min_step
        ok &= (np.abs(d) <= self.max_step) & (np.abs(step) >= self.min_step) & (np.abs(step) <= self.max_step)
        if not np.any(ok):
            return None
        t = np.where(ok, step / np.where(ok, d, 1.0), 0.0)
        return ok, {n: u1[n] + t * (u1[n] - u2[n]) for n in self.names}
