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

__all__ = ["inputs_unchanged", "forget", "UNCHANGED_RTOL", "NEAR_RTOL"]

_ATTR = "_qe_guess_inputs"
_MASK = "_qe_guess_mask"

#: inputs that differ by at most this relative amount (element by element) count as unchanged
UNCHANGED_RTOL = 1e-12

#: ``near`` fraction used by groups solved inside an outer Newton (the cooling loops in the coupled
#: thermal group): a smaller change of their inputs keeps the state the outer step gave them
NEAR_RTOL = 0.01


def _external_mask(system, inputs):
    """``(mask, bounds)``: boolean mask over ``inputs.asarray()`` of the inputs whose source is outside
    ``system``, and the start offsets of each of those variables in the masked array (computed once
    per system; ``(None, None)`` when the layout cannot be matched, then every input counts as one)."""
    lay = getattr(system, _MASK, False)
    if lay is not False:
        return lay
    lay = (None, None)
    try:
        path = system.pathname
        prefix = path + "." if path else ""
        parts, starts, n = [], [], 0
        for name in inputs.keys():
            src = system.get_source(prefix + name)
            ext = not (prefix and src.startswith(prefix))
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
    setattr(system, _MASK, lay)
    return lay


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
