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

__all__ = ["inputs_unchanged", "forget", "UNCHANGED_RTOL"]

_ATTR = "_qe_guess_inputs"
_MASK = "_qe_guess_mask"

#: inputs that differ by at most this relative amount (element by element) count as unchanged
UNCHANGED_RTOL = 1e-12


def _external_mask(system, inputs):
    """Boolean mask over ``inputs.asarray()`` of the inputs whose source is outside ``system``
    (computed once per system; None when the layout cannot be matched, then every input counts)."""
    mask = getattr(system, _MASK, False)
    if mask is not False:
        return mask
    mask = None
    try:
        path = system.pathname
        prefix = path + "." if path else ""
        parts = []
        for name in inputs.keys():
            src = system.get_source(prefix + name)
            ext = not (prefix and src.startswith(prefix))
            parts.append(np.full(np.size(inputs[name]), ext))
        m = np.concatenate(parts) if parts else np.zeros(0, dtype=bool)
        if m.size == inputs.asarray().size:
            mask = m
    except Exception:   # pragma: no cover - a layout we cannot read: compare every input
        mask = None
    setattr(system, _MASK, mask)
    return mask


def inputs_unchanged(system, inputs) -> bool:
    """True when every external input of ``system`` equals its value at the previous guess call, up
    to round-off (``UNCHANGED_RTOL`` relative; the outputs then hold that solve's solution). Records
    the current inputs for the next call. NaN inputs never count as unchanged."""
    if hasattr(inputs, "asarray"):
        cur = np.real(inputs.asarray())
        mask = _external_mask(system, inputs)
        cur = np.array(cur[mask] if mask is not None else cur, dtype=float, copy=True)
    else:   # a plain mapping (direct calls in tests)
        cur = np.concatenate([np.real(np.ravel(v)).astype(float) for v in inputs.values()]) if inputs else np.zeros(0)
    prev = getattr(system, _ATTR, None)
    setattr(system, _ATTR, cur)
    if prev is None or prev.shape != cur.shape:
        return False
    with np.errstate(invalid="ignore"):
        return bool(np.all(np.abs(prev - cur) <= UNCHANGED_RTOL * np.maximum(np.abs(prev), np.abs(cur))))


def forget(problem) -> None:
    """Invalidate the recorded inputs of every system (call after restoring a cold initial state)."""
    for s in problem.model.system_iter(recurse=True, include_self=True):
        if hasattr(s, _ATTR):
            delattr(s, _ATTR)
